// MotionTree against the thesis' plain planner (ReferencePlanner): the broadphase, the early
// rejects and the node pool must not change a single committed clip. Seeded scenes, node
// budgets; either planner being wrong fails these.

#include "TestPaths.h"

#include "ReferencePlanner.h"
#include "SeededRun.h"

#include "motion/MotionLibraryFile.h"
#include "planner/MotionTree.h"

#include <catch2/catch.hpp>

#include <string>

using namespace feint;

namespace {

struct Library {
    motion::MotionLibrary library =
        motion::loadMotionLibrary(std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json");
    world::ClipVolumes volumes{library};
};

const Library& sharedLibrary() {
    static const Library library;
    return library;
}

world::Scene loadScene(const std::string& name) {
    return world::Scene::load(std::string(FEINT_SCENARIOS_DIR) + "/scenes/" + name + ".json");
}

bench::SeededScene seeded(const world::Scene& scene, double duration_s, std::int64_t nodes) {
    bench::SeededScene s;
    s.scene = &scene;
    s.spawn = scene.spawnPoints().front().placement;
    s.duration_s = duration_s;
    s.nodes_per_tick = nodes;
    s.settings.filter_threats_by_reach = false;  // the reference looks at every rocket
    return s;
}

world::RocketLauncherSettings rockets(std::uint32_t seed, int max_alive) {
    world::RocketLauncherSettings l;
    l.pitch_deg = 0.0;
    l.dist_m = 30.0;
    l.speed_mps = 20.0;
    l.max_alive = max_alive;
    l.seed = seed;
    return l;
}

void requireSameCommits(const bench::SeededScene& s, std::size_t min_commits = 10) {
    const Library& lib = sharedLibrary();
    const bench::SeededOutcome ours =
        bench::runSeeded<planner::MotionTree>(s, lib.library, lib.volumes);
    const bench::SeededOutcome ref =
        bench::runSeeded<bench::ReferencePlanner>(s, lib.library, lib.volumes);
    REQUIRE(ours.clips.size() >= min_commits);
    CHECK(ours.clips == ref.clips);
    CHECK(ours.hits == ref.hits);
    CHECK(ours.expansions == ref.expansions);
}

}  // namespace

TEST_CASE("Reference planner: the same clips as MotionTree dodging random rockets") {
    const world::Scene field = loadScene("open_field");
    for (const std::int64_t nodes : {3, 40}) {
        bench::SeededScene s = seeded(field, 20.0, nodes);
        s.launcher = rockets(nodes == 3 ? 1u : 2u, 5);
        INFO("nodes per tick " << nodes);
        requireSameCommits(s);
    }
}

TEST_CASE("Reference planner: the same clips as MotionTree under fire among obstacles") {
    const world::Scene arena = loadScene("arena");
    bench::SeededScene s = seeded(arena, 15.0, 30);
    s.command = arena.forward();
    s.launcher = rockets(4, 7);
    requireSameCommits(s);
}

TEST_CASE("Reference planner: the same clips as MotionTree following changing commands") {
    const world::Scene maze = loadScene("maze");
    bench::SeededScene s = seeded(maze, 16.0, 40);
    s.command = glm::vec2(0.0f, 1.0f);
    s.command_changes.push_back({8.0, glm::vec2(-1.0f, 0.0f)});
    requireSameCommits(s);
}

TEST_CASE("Reference planner: the same clips as MotionTree past the table") {
    const world::Scene scene = loadScene("table_chair");
    bench::SeededScene s = seeded(scene, 15.0, 60);
    s.command = scene.forward();
    requireSameCommits(s);
}

TEST_CASE("Reference planner: the same clips as MotionTree at the revolving door") {
    // Moving boxes: the reference places every wing at every frame for every part.
    const world::Scene scene = loadScene("revolving_door");
    bench::SeededScene s = seeded(scene, 6.0, 25);
    s.command = scene.forward();
    requireSameCommits(s, 5);
}
