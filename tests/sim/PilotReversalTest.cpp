// A pilot's reversal in the open field, as the browser's pilot test drives it through the real
// server: hold left until the avatar has gone 1.5 m to the left, then right until it has gone
// 1.5 m back to the right, each within 15 s. Node budgets: the result is deterministic.

#include "SceneFixture.h"

#include <catch2/catch.hpp>

using namespace feint;

namespace {

// Ticks with the command until the avatar has gone `metres` along `direction` from where it
// stood when the command was given, or `timeout_s` of simulated time passed; returns how far it
// got along the direction.
float holdUntil(test::SceneRun& run, world::AvatarHandle avatar, world::Command command,
                const glm::vec2& direction, float metres, double timeout_s) {
    const glm::vec2 start = run.sim.placementOf(avatar)->position;
    run.sim.setCommand(avatar, command);
    const double deadline = run.sim.world().time() + timeout_s;
    float along = 0.0f;
    while (run.sim.world().time() < deadline && along < metres) {
        run.sim.tick();
        along = glm::dot(run.sim.placementOf(avatar)->position - start, direction);
    }
    return along;
}

}  // namespace

TEST_CASE("Pilot: holding left then right takes the avatar 1.5 m each way within 15 s") {
    sim::SimulationSettings settings;
    settings.budget.nodes_per_tick = 120;  // the pilot's room (open_field_dodge)
    test::SceneRun run("open_field", settings);
    const world::AvatarHandle avatar =
        *run.sim.addAvatar(run.scene.spawnPoints().front().placement);
    for (int i = 0; i < 60; ++i) {  // a second of standing, as a pilot who just joined
        run.sim.tick();
    }
    const glm::vec2 forward = run.scene.forward();
    const glm::vec2 left{forward.y, -forward.x};
    const float gone_left = holdUntil(run, avatar, world::Command::Left, left, 1.5f, 15.0);
    const float gone_right = holdUntil(run, avatar, world::Command::Right, -left, 1.5f, 15.0);
    INFO("clips: " << test::clipsUsed(*run.sim.stats(avatar)));
    CHECK(gone_left >= 1.5f);
    CHECK(gone_right >= 1.5f);
    CHECK(run.sim.stats(avatar)->collision_ticks == 0);
}
