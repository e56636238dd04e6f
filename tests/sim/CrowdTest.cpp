// A crowd spawned at once, playing the same clips in step: where the tree work of its commits
// goes, counted (node budgets: deterministic).

#include "SceneFixture.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

using namespace feint;

namespace {

struct CrowdRun {
    test::SceneRun run;
    std::vector<world::AvatarHandle> avatars;

    CrowdRun(int side, const sim::SimulationSettings& settings, bool own_caps = false)
        : run("open_field", settings) {
        const motion::Placement spawn = run.scene.spawnPoints().front().placement;
        for (int x = 0; x < side; ++x) {
            for (int z = 0; z < side; ++z) {
                motion::Placement p = spawn;
                p.position += glm::vec2(x - side / 2, z - side / 2) * 3.0f;
                const world::AvatarHandle h = *run.sim.addAvatar(p);
                avatars.push_back(h);
                world::RocketLauncherSettings launcher;
                launcher.pitch_deg = 0.0;
                launcher.dist_m = 30.0;
                launcher.speed_mps = 20.0;
                launcher.max_alive = 1;
                launcher.min_interval_s = 3.0;
                launcher.seed = static_cast<std::uint32_t>(1000 + avatars.size());
                if (own_caps) {
                    launcher.shooter = -2 - static_cast<int>(avatars.size());  // a cap each
                }
                run.sim.addLauncher(launcher, h);
            }
        }
    }
};

sim::SimulationSettings crowdSettings() {
    sim::SimulationSettings s;
    s.count_collisions = false;
    s.budget.nodes_per_tick = 2;
    s.world.max_avatars = 512;
    s.world.max_rockets = 1024;
    return s;
}

}  // namespace

TEST_CASE(
    "Crowd: commits are chosen on the plan phase's side, spread, and no tree grows past its "
    "budget's size") {
    const sim::SimulationSettings settings = crowdSettings();
    CrowdRun crowd(16, settings);  // 256 avatars, all standing from t = 0
    const std::size_t n = crowd.avatars.size();
    const std::size_t spread = (n + settings.budget.commit_lead_ticks) /
                               static_cast<std::size_t>(settings.budget.commit_lead_ticks + 1);
    std::int64_t commits = 0;
    std::int64_t most_prepared = 0;
    std::int64_t most_commits = 0;
    std::int64_t most_analysed = 0;
    for (int t = 0; t < 600; ++t) {
        crowd.run.sim.tick();
        const sim::TickProfile& p = crowd.run.sim.lastProfile();
        // The world phase applies what the plan phase chose: no tree node is visited there.
        CHECK(p.late_commits == 0);
        CHECK(p.tick_thread_nodes == 0);
        commits += p.commits;
        most_commits = std::max(most_commits, p.commits);
        most_prepared = std::max(most_prepared, p.prepared_commits);
        most_analysed = std::max(most_analysed, p.analysed_nodes);
    }
    INFO("commits " << commits << ", most in a tick " << most_commits << ", most prepared "
                    << most_prepared << ", most nodes analysed " << most_analysed);
    // In step: the whole crowd falls due in one tick, and is chosen over the ticks before it
    // (its even share of the window, give or take the few that fell out of step when they
    // dodged and whose clips the window could not see coming); without the spreading, 256.
    CHECK(most_commits == static_cast<std::int64_t>(n));
    CHECK(most_prepared <=
          static_cast<std::int64_t>(spread) + settings.budget.min_commits_per_tick);
    // Each tree's memory follows its budget: 2 expansions a tick for tree_seconds.
    double successors = 0.0;
    std::size_t most_successors = 0;
    for (const motion::Clip& clip : test::defaultLibrary().clips()) {
        successors += static_cast<double>(clip.next.size());
        most_successors = std::max(most_successors, clip.next.size());
    }
    successors /= static_cast<double>(test::defaultLibrary().clips().size());
    std::size_t largest = 0;
    for (const world::AvatarHandle h : crowd.avatars) {
        largest = std::max(largest, crowd.run.sim.tree(h)->pool().highWater());
    }
    INFO("largest tree pool " << largest);
    const double limit = std::max(static_cast<double>(settings.budget.min_tree_nodes),
                                  2.0 * 60.0 * settings.budget.tree_seconds * successors);
    CHECK(static_cast<double>(largest) <= limit + static_cast<double>(most_successors));
    // The commit analysis visits a tree's nodes once: its work in a tick is bounded by the
    // trees it chose for.
    CHECK(most_analysed <= most_prepared * static_cast<std::int64_t>(largest));
}

TEST_CASE("Crowd: the threats' work of a tick is bounded, and every tree gets its turn") {
    sim::SimulationSettings settings = crowdSettings();
    settings.budget.threat_nodes_per_tick = 4000;
    std::vector<int> clips[2];
    for (int threads = 0; threads < 2; ++threads) {
        settings.planner_threads = static_cast<std::size_t>(threads);
        CrowdRun crowd(10, settings, true);  // 100 avatars, each under its own rockets
        std::int64_t deferred = 0;
        for (int t = 0; t < 600; ++t) {
            crowd.run.sim.tick();
            const sim::TickProfile& p = crowd.run.sim.lastProfile();
            // Within the bound, or one tree whose work alone is larger, or the share of the
            // waiting trees that goes whatever the bound (one in threat_max_wait_ticks).
            const std::int64_t waiting = p.threat_trees + p.threats_deferred;
            const std::int64_t share = (waiting + settings.budget.threat_max_wait_ticks - 1) /
                                       settings.budget.threat_max_wait_ticks;
            CHECK((p.threat_nodes <= 4000.0 || p.threat_trees <= std::max<std::int64_t>(1, share)));
            CHECK(p.late_commits == 0);
            deferred += p.threats_deferred;
        }
        CHECK(deferred > 0);  // the bound was met and did bind
        for (const world::AvatarHandle h : crowd.avatars) {
            const sim::AvatarStats* stats = crowd.run.sim.stats(h);
            clips[threads].insert(clips[threads].end(), stats->clip_sequence.begin(),
                                  stats->clip_sequence.end());
            // Nobody starves: every avatar kept choosing its clips.
            CHECK(stats->commits >= 5);
        }
    }
    // The bound decides by node counts: the same clips with or without workers.
    CHECK(clips[0] == clips[1]);
}

TEST_CASE(
    "Crowd: with next to no allowance the waiting trees still go, a share a tick, and "
    "grow what they accrued while they waited") {
    const auto run = [](std::int64_t threat_nodes_per_tick) {
        sim::SimulationSettings settings = crowdSettings();
        settings.budget.threat_nodes_per_tick = threat_nodes_per_tick;
        CrowdRun crowd(10, settings, true);  // 100 avatars, each under its own rockets
        std::int64_t expansions = 0;
        std::int64_t most_deferred = 0;
        for (int t = 0; t < 600; ++t) {
            crowd.run.sim.tick();
            const sim::TickProfile& p = crowd.run.sim.lastProfile();
            const std::int64_t waiting = p.threat_trees + p.threats_deferred;
            CHECK(p.threat_trees * settings.budget.threat_max_wait_ticks >= waiting);
            most_deferred = std::max(most_deferred, p.threats_deferred);
            expansions += p.expansions;
        }
        for (const world::AvatarHandle h : crowd.avatars) {
            CHECK(crowd.run.sim.stats(h)->commits >= 5);
        }
        return std::make_pair(expansions, most_deferred);
    };
    const auto [bounded, deferred] = run(1);  // one tree a tick, were it the only rule
    const auto [unbounded, none_deferred] = run(0);
    CHECK(deferred > 0);  // the allowance did bind
    CHECK(none_deferred == 0);
    // Waiting delayed the trees' growth; it did not take it away.
    CHECK(bounded * 100 >= unbounded * 95);
}

TEST_CASE("Crowd: the trees together hold at most tree_nodes_total nodes, whatever the budget") {
    sim::SimulationSettings settings = crowdSettings();
    settings.budget.nodes_per_tick = 40;  // wants 40 * 60 * 0.5 * 5.8 = 7000 nodes a tree
    settings.budget.tree_nodes_total = 100 * 700;
    CrowdRun crowd(10, settings);  // 100 avatars: 700 nodes each
    for (int t = 0; t < 240; ++t) {
        crowd.run.sim.tick();
    }
    std::size_t total = 0;
    std::size_t largest = 0;
    for (const world::AvatarHandle h : crowd.avatars) {
        const planner::NodePool& pool = crowd.run.sim.tree(h)->pool();
        CHECK(pool.limit() == 700);
        total += pool.highWater();
        largest = std::max(largest, pool.highWater());
    }
    INFO("largest tree pool " << largest);
    CHECK(largest > 600);  // the trees filled up to their share
    CHECK(total <= static_cast<std::size_t>(settings.budget.tree_nodes_total));
}

TEST_CASE("Crowd: a run that does not record the clips' sequence keeps none, and counts the same") {
    // A room runs for as long as the server does: the sequence would grow by one an avatar a
    // commit. The counts stay.
    sim::SimulationSettings settings = crowdSettings();
    CrowdRun recorded(2, settings);
    settings.record_clip_sequence = false;
    CrowdRun unrecorded(2, settings);
    for (int t = 0; t < 300; ++t) {
        recorded.run.sim.tick();
        unrecorded.run.sim.tick();
    }
    for (std::size_t i = 0; i < recorded.avatars.size(); ++i) {
        const sim::AvatarStats* a = recorded.run.sim.stats(recorded.avatars[i]);
        const sim::AvatarStats* b = unrecorded.run.sim.stats(unrecorded.avatars[i]);
        REQUIRE(a != nullptr);
        REQUIRE(b != nullptr);
        CHECK(a->commits > 0);
        CHECK(a->clip_sequence.size() > 0);
        CHECK(b->clip_sequence.empty());
        CHECK(b->commits == a->commits);
        CHECK(b->clips_used == a->clips_used);
    }
}
