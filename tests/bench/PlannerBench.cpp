// feint-bench-planner: throughput and memory of the feasible motion tree planner. Node
// expansions per second on one core (arena with 15 live rockets, and the maze under a command),
// bytes per node, the time of a commit and of a re-score of a 10,000-node tree, and the dodge
// experiment (Figure 6.25 A) swept over node budgets: hit rate beside planning CPU per avatar
// per second of simulated motion. In the same process it runs ReferencePlanner (the thesis'
// plain method) on the same inputs, prints our throughput as a ratio to it, and checks that
// both commit the same clips on seeded scenes under node budgets. Times are this thread's CPU
// time, so a loaded machine slows the figures less than it would the wall clock; planning CPU
// of a run is timed by replaying its recorded planner calls without the world (SeededRun.h).
// The fingerprints of the sim tests' committed clips show that an optimisation changed none.
// Prints figures; asserts nothing about time.
//
//   feint-bench-planner [throughput] [tree] [match] [fingerprints] [dodge]   (none: all)
//   feint-bench-planner throughput noref [arena|maze]   (our planner only, for a profiler)
//   feint-bench-planner replay NODES_PER_TICK   (one dodge run's planner calls, for a profiler)

#include "TestPaths.h"

#include "CpuTime.h"
#include "ReferencePlanner.h"
#include "SeededRun.h"

#include "motion/MotionLibraryFile.h"
#include "planner/MotionTree.h"
#include "sim/Simulation.h"
#include "world/ClipVolumes.h"
#include "world/Command.h"
#include "world/RocketLauncher.h"
#include "world/Scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace feint;
using bench::threadCpuSeconds;

world::Scene loadScene(const std::string& name) {
    return world::Scene::load(std::string(FEINT_SCENARIOS_DIR) + "/scenes/" + name + ".json");
}

// 15 rockets flying at the origin from evenly spread yaws, launched over the last second.
planner::Threats fifteenRockets() {
    planner::Threats t;
    for (int i = 0; i < 15; ++i) {
        const float yaw = static_cast<float>(i) * 0.4189f;  // 24 degrees apart
        const glm::vec3 dir{std::sin(yaw), 0.0f, std::cos(yaw)};
        planner::RocketThreat r;
        r.id = static_cast<std::uint32_t>(i + 1);
        r.origin = glm::vec3(0.0f, 1.3f, 0.0f) + dir * 25.0f;
        r.velocity = -dir * 20.0f;
        r.launch_time_s = -0.07 * i;
        r.end_time_s = r.launch_time_s + 3.0;
        t.rockets.push_back(r);
    }
    return t;
}

struct Throughput {
    double expansions_per_s = 0.0;
    double nodes_per_expansion = 0.0;
    std::vector<int> commits;  // the clip each fresh tree commits
};

// Grows fresh trees of `per_tree` expansions until `cpu_s` of this thread's CPU has passed (at
// least `min_trees` trees); each tree then commits, and the clip it chose is kept.
template <typename Planner>
Throughput measureGrowth(const planner::PlannerContext& context,
                         const planner::PlannerSettings& settings, const planner::Threats& threats,
                         std::optional<glm::vec2> command, std::int64_t per_tree, double cpu_s,
                         int min_trees) {
    Planner tree(context, settings);
    std::int64_t expansions = 0;
    std::int64_t nodes = 0;
    double spent = 0.0;
    Throughput out;
    while (spent < cpu_s || static_cast<int>(out.commits.size()) < min_trees) {
        tree.reset({13, 0.0, motion::Placement{}}, 100.0f);
        tree.setCommand(command);
        tree.setThreats(threats);
        planner::PlanBudget budget = planner::PlanBudget::nodes(per_tree);
        const double t0 = threadCpuSeconds();
        const std::int64_t done = tree.grow(budget);
        spent += threadCpuSeconds() - t0;
        expansions += done;
        nodes += static_cast<std::int64_t>(tree.nodeCount());
        out.commits.push_back(tree.commit().clip);
        if (done == 0) {
            break;
        }
    }
    out.expansions_per_s = static_cast<double>(expansions) / spent;
    out.nodes_per_expansion =
        static_cast<double>(nodes) / static_cast<double>(std::max<std::int64_t>(1, expansions));
    return out;
}

bool samePrefix(const std::vector<int>& a, const std::vector<int>& b) {
    const std::size_t n = std::min(a.size(), b.size());
    return std::equal(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(n), b.begin());
}

void throughputSection(const motion::MotionLibrary& library, const world::ClipVolumes& volumes,
                       const world::Scene& arena, const world::Scene& maze, bool reference,
                       const char* only) {
    // Without the planning horizon, so the frontier never runs dry.
    planner::PlannerSettings open;
    open.horizon_s = 0.0f;
    open.command_horizon_s = 0.0f;
    struct Case {
        const char* name;
        const world::Scene* scene;
        planner::Threats threats;
        std::optional<glm::vec2> command;
    };
    const Case cases[] = {{"arena, 15 live rockets", &arena, fifteenRockets(), std::nullopt},
                          {"maze, command forward ", &maze, {}, glm::vec2(0.0f, 1.0f)}};
    std::printf(
        "throughput: fresh trees of 2,000 expansions, full per-frame collision, CPU time\n");
    for (const Case& c : cases) {
        if (only != nullptr && std::strncmp(c.name, only, std::strlen(only)) != 0) {
            continue;
        }
        const planner::PlannerContext ctx{&library, &volumes, c.scene};
        const Throughput ours =
            measureGrowth<planner::MotionTree>(ctx, open, c.threats, c.command, 2000, 1.0, 1);
        if (!reference) {
            std::printf("  %s: %9.0f expansions/s (%.2f nodes per expansion)\n", c.name,
                        ours.expansions_per_s, ours.nodes_per_expansion);
            continue;
        }
        const Throughput ref =
            measureGrowth<bench::ReferencePlanner>(ctx, open, c.threats, c.command, 2000, 1.0, 1);
        std::printf(
            "  %s: %9.0f expansions/s (%.2f nodes per expansion); reference %7.0f/s;"
            " ratio %.1fx; commits %s\n",
            c.name, ours.expansions_per_s, ours.nodes_per_expansion, ref.expansions_per_s,
            ours.expansions_per_s / ref.expansions_per_s,
            samePrefix(ours.commits, ref.commits) ? "match" : "MISMATCH");
    }
}

void treeSection(const motion::MotionLibrary& library, const world::ClipVolumes& volumes,
                 const world::Scene& arena) {
    planner::PlannerSettings open;
    open.horizon_s = 0.0f;
    const planner::PlannerContext ctx{&library, &volumes, &arena};
    planner::MotionTree tree(ctx, open);
    const planner::Threats rockets = fifteenRockets();
    double commit_s = 0.0;
    double rescore_s = 0.0;
    const int rounds = 40;
    std::size_t size = 0;
    for (int i = 0; i < rounds; ++i) {
        tree.reset({13, 0.0, motion::Placement{}}, 100.0f);
        tree.setThreats(rockets);
        while (tree.nodeCount() < 10000) {
            planner::PlanBudget one = planner::PlanBudget::nodes(1);
            if (tree.grow(one) == 0) {
                break;
            }
        }
        size += tree.nodeCount();
        double t0 = threadCpuSeconds();
        tree.setHealth(90.0f - static_cast<float>(i));  // a re-score of the whole tree
        rescore_s += threadCpuSeconds() - t0;
        t0 = threadCpuSeconds();
        tree.commit();
        commit_s += threadCpuSeconds() - t0;
    }
    std::printf("tree of %zu nodes (arena, 15 rockets): re-score %.1f us, commit %.1f us\n",
                size / rounds, rescore_s / rounds * 1e6, commit_s / rounds * 1e6);
}

std::uint64_t fingerprint(const std::vector<int>& clips) {
    std::uint64_t h = 14695981039346656037ull;
    for (int c : clips) {
        h = (h ^ static_cast<std::uint64_t>(c)) * 1099511628211ull;
    }
    return h;
}

world::RocketLauncherSettings randomRockets(std::uint32_t seed, int max_alive) {
    world::RocketLauncherSettings l;  // Figure 6.25 A: pitch 0, dist 30, r 20
    l.pitch_deg = 0.0;
    l.dist_m = 30.0;
    l.speed_mps = 20.0;
    l.max_alive = max_alive;
    l.seed = seed;
    return l;
}

void matchSection(const motion::MotionLibrary& library, const world::ClipVolumes& volumes,
                  const world::Scene& arena, const world::Scene& maze, const world::Scene& field) {
    const world::Scene chair = loadScene("table_chair");
    const world::Scene gap = loadScene("narrow_gap");
    const world::Scene door = loadScene("revolving_door");
    std::vector<bench::SeededScene> scenes;
    auto add = [&](const char* label, const world::Scene& scene, double duration_s,
                   std::int64_t nodes) -> bench::SeededScene& {
        bench::SeededScene s;
        s.label = label;
        s.scene = &scene;
        s.spawn = scene.spawnPoints().front().placement;
        s.duration_s = duration_s;
        s.nodes_per_tick = nodes;
        s.settings.filter_threats_by_reach = false;  // the reference looks at every rocket
        scenes.push_back(s);
        return scenes.back();
    };
    add("open field, rockets seed 1, 5/tick", field, 40.0, 5).launcher = randomRockets(1, 5);
    add("open field, rockets seed 2, 60/tick", field, 40.0, 60).launcher = randomRockets(2, 5);
    add("open field, rockets seed 3, 150/tick", field, 30.0, 150).launcher = randomRockets(3, 15);
    {
        bench::SeededScene& s = add("arena, forward, rockets seed 4, 40/tick", arena, 30.0, 40);
        s.command = arena.forward();
        s.launcher = randomRockets(4, 7);
    }
    {
        bench::SeededScene& s = add("maze, forward then right, 60/tick", maze, 30.0, 60);
        s.command = glm::vec2(0.0f, 1.0f);
        s.command_changes.push_back({12.0, glm::vec2(-1.0f, 0.0f)});
        s.command_changes.push_back({24.0, std::nullopt});
    }
    add("table and chair, forward, 60/tick", chair, 25.0, 60).command = chair.forward();
    add("narrow gap, forward, 60/tick", gap, 25.0, 60).command = gap.forward();
    add("revolving door, forward, 60/tick", door, 25.0, 60).command = door.forward();

    std::printf(
        "same seeded inputs, node budgets: MotionTree against the reference (the"
        " reference replays our run's planner calls; planner CPU of the replays)\n");
    int mismatches = 0;
    double ours_cpu = 0.0;
    double ref_cpu = 0.0;
    for (const bench::SeededScene& s : scenes) {
        const bench::SeededOutcome run = bench::runSeeded<planner::MotionTree>(s, library, volumes);
        const bench::Replay ours = bench::replay<planner::MotionTree>(s, run, library, volumes);
        const bench::Replay ref = bench::replay<bench::ReferencePlanner>(s, run, library, volumes);
        mismatches += ours.same && ref.same ? 0 : 1;
        ours_cpu += ours.cpu_s;
        ref_cpu += ref.cpu_s;
        std::printf("  %-42s %4zu commits %3d hits  %016llx  %s", s.label.c_str(), run.clips.size(),
                    run.hits, static_cast<unsigned long long>(fingerprint(run.clips)),
                    ours.same && ref.same ? "match" : "MISMATCH");
        if (!ref.same) {
            std::printf(" (first difference at commit %zu)", ref.first_difference);
        }
        std::printf("  planner CPU %.1fx less\n", ref.cpu_s / ours.cpu_s);
    }
    std::printf("  %s; planner CPU over all scenes: ours %.3f s, reference %.3f s (%.1fx)\n",
                mismatches == 0 ? "all match" : "SOME MISMATCH", ours_cpu, ref_cpu,
                ref_cpu / ours_cpu);

    // The driver above against the simulation itself, and the default (reach-filtered) tree.
    {
        bench::SeededScene s = scenes.front();
        s.settings = planner::PlannerSettings{};
        const bench::SeededOutcome driven =
            bench::runSeeded<planner::MotionTree>(s, library, volumes);
        sim::SimulationSettings settings;
        settings.budget.nodes_per_tick = s.nodes_per_tick;
        settings.count_collisions = false;
        sim::Simulation simulation(field, library, volumes, settings);
        const world::AvatarHandle avatar = *simulation.addAvatar(s.spawn);
        simulation.addLauncher(*s.launcher, avatar);
        while (simulation.world().time() < s.duration_s) {
            simulation.tick();
        }
        const std::vector<int>& simulated = simulation.stats(avatar)->clip_sequence;
        const bench::SeededOutcome ref =
            bench::runSeeded<bench::ReferencePlanner>(scenes.front(), library, volumes);
        std::printf("  %s, default settings: sim::Simulation %s, reference %s\n", s.label.c_str(),
                    simulated == driven.clips ? "match" : "MISMATCH",
                    ref.clips == driven.clips ? "match" : "MISMATCH");
    }
}

// Committed clips of the sim tests' runs (default settings, sim::Simulation), as fingerprints:
// an optimisation must leave every one of them as it was.
void fingerprintSection(const motion::MotionLibrary& library, const world::ClipVolumes& volumes,
                        const world::Scene& field) {
    std::printf("fingerprints of committed clips (sim::Simulation, default settings)\n");
    auto dodgeRun = [&](std::uint32_t seed, double duration_s, std::int64_t nodes) {
        sim::SimulationSettings settings;
        settings.budget.nodes_per_tick = nodes;
        settings.count_collisions = false;
        sim::Simulation simulation(field, library, volumes, settings);
        const world::AvatarHandle avatar =
            *simulation.addAvatar(field.spawnPoints().front().placement);
        simulation.addLauncher(randomRockets(seed, 5), avatar);
        simulation.runUntil(duration_s);
        const std::vector<int>& clips = simulation.stats(avatar)->clip_sequence;
        std::printf("  dodge seed %u, %.0f s, %lld/tick: %4zu commits, %016llx\n", seed, duration_s,
                    static_cast<long long>(nodes), clips.size(),
                    static_cast<unsigned long long>(fingerprint(clips)));
    };
    dodgeRun(9, 30.0, 100);
    dodgeRun(1, 120.0, 150);
    for (const char* name : {"table_chair", "narrow_gap", "office_desk", "revolving_door"}) {
        const world::Scene scene = loadScene(name);
        sim::SimulationSettings settings;
        settings.budget.nodes_per_tick = 60;
        sim::Simulation simulation(scene, library, volumes, settings);
        const world::AvatarHandle avatar =
            *simulation.addAvatar(scene.spawnPoints().front().placement);
        simulation.setCommand(avatar, world::Command::Forward);
        simulation.runUntil(30.0);
        const std::vector<int>& clips = simulation.stats(avatar)->clip_sequence;
        std::printf("  %s forward, 30 s, 60/tick: %4zu commits, %016llx, %lld collision ticks\n",
                    name, clips.size(), static_cast<unsigned long long>(fingerprint(clips)),
                    static_cast<long long>(simulation.stats(avatar)->collision_ticks));
    }
}

void dodgeSection(const motion::MotionLibrary& library, const world::ClipVolumes& volumes,
                  const world::Scene& field) {
    std::printf(
        "dodge (pitch 0, dist 30, r 20, max 5), seeds 1-3, 120 s each, 60 Hz; the thesis"
        " got 5.62%% (Figure 6.25 A, 12.5 ms)\n");
    std::printf(
        "  nodes/tick  strategy       hits/ended  rate   planner CPU us per"
        " avatar-second  expansions per avatar-second\n");
    for (const std::int64_t nodes : {1, 2, 5, 10, 20, 50, 150}) {
        for (const planner::Strategy strategy :
             {planner::Strategy::GoalDepth, planner::Strategy::BreadthFirst}) {
            if (strategy == planner::Strategy::BreadthFirst && nodes != 5 && nodes != 150) {
                continue;
            }
            int hits = 0;
            int ended = 0;
            double cpu_s = 0.0;
            double simulated_s = 0.0;
            std::int64_t expansions = 0;
            for (std::uint32_t seed = 1; seed <= 3; ++seed) {
                bench::SeededScene s;
                s.scene = &field;
                s.spawn = field.spawnPoints().front().placement;
                s.duration_s = 120.0;
                s.nodes_per_tick = nodes;
                s.launcher = randomRockets(seed, 5);
                s.settings.dodge_strategy = strategy;
                const bench::SeededOutcome o =
                    bench::runSeeded<planner::MotionTree>(s, library, volumes);
                // The least of three replays: the planner's own CPU, least disturbed by others.
                double least = 1e30;
                for (int r = 0; r < 3; ++r) {
                    least = std::min(
                        least, bench::replay<planner::MotionTree>(s, o, library, volumes).cpu_s);
                }
                hits += o.hits;
                ended += o.rockets_ended;
                cpu_s += least;
                simulated_s += o.simulated_s;
                expansions += o.expansions;
            }
            std::printf("  %10lld  %-13s  %4d/%-4d  %5.1f%%  %10.0f  %10.0f\n",
                        static_cast<long long>(nodes), planner::strategyName(strategy).c_str(),
                        hits, ended, 100.0 * hits / std::max(1, ended), cpu_s / simulated_s * 1e6,
                        static_cast<double>(expansions) / simulated_s);
        }
    }
}

// One dodge run (seed 1, 120 s) and one replay of its planner calls: a fixed amount of planner
// work, for a profiler or an instruction counter.
void replaySection(const motion::MotionLibrary& library, const world::ClipVolumes& volumes,
                   const world::Scene& field, std::int64_t nodes) {
    bench::SeededScene s;
    s.scene = &field;
    s.spawn = field.spawnPoints().front().placement;
    s.duration_s = 120.0;
    s.nodes_per_tick = nodes;
    s.launcher = randomRockets(1, 5);
    const bench::SeededOutcome o = bench::runSeeded<planner::MotionTree>(s, library, volumes);
    const bench::Replay r = bench::replay<planner::MotionTree>(s, o, library, volumes);
    std::printf("replay of dodge seed 1, 120 s, %lld/tick: %zu calls, %.0f us per avatar-second\n",
                static_cast<long long>(nodes), o.calls.size(), r.cpu_s / o.simulated_s * 1e6);
}

bool given(int argc, char** argv, const char* word) {
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], word) == 0) {
            return true;
        }
    }
    return false;
}

bool wanted(int argc, char** argv, const char* section) {
    return argc <= 1 || given(argc, argv, section);
}

}  // namespace

int main(int argc, char** argv) {
    const motion::MotionLibrary library =
        motion::loadMotionLibrary(std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json");
    const world::ClipVolumes volumes(library);
    const world::Scene arena = loadScene("arena");
    const world::Scene maze = loadScene("maze");
    const world::Scene field = loadScene("open_field");

    std::printf("feint-bench-planner (one core, thread CPU time)\n");
    std::printf(
        "bytes per node: %zu (TreeNode, a pool slot) + %zu per frontier entry while it"
        " waits; traversal and analysis scratch is per thread, not per tree\n",
        sizeof(planner::TreeNode), sizeof(planner::FrontierEntry));
    if (wanted(argc, argv, "throughput")) {
        const char* only = given(argc, argv, "arena")  ? "arena"
                           : given(argc, argv, "maze") ? "maze"
                                                       : nullptr;
        throughputSection(library, volumes, arena, maze, !given(argc, argv, "noref"), only);
    }
    if (wanted(argc, argv, "tree")) {
        treeSection(library, volumes, arena);
    }
    if (wanted(argc, argv, "match")) {
        matchSection(library, volumes, arena, maze, field);
    }
    if (wanted(argc, argv, "fingerprints")) {
        fingerprintSection(library, volumes, field);
    }
    if (argc == 3 && std::strcmp(argv[1], "replay") == 0) {
        replaySection(library, volumes, field, std::atoll(argv[2]));
    }
    if (wanted(argc, argv, "dodge")) {
        dodgeSection(library, volumes, field);
    }
    return 0;
}
