// feint-bench-planner: throughput and memory of the feasible motion tree planner. Node
// expansions per second on one core (arena with 15 live rockets, and the maze under a command),
// bytes per node, the time of a commit and of a re-score of a 10,000-node tree, and the dodge
// experiment (Figure 6.25 A) swept over node budgets: hit rate beside planning CPU per avatar
// per second of simulated motion. Prints figures; asserts nothing about time.

#include "motion/MotionLibraryFile.h"
#include "planner/MotionTree.h"
#include "sim/Simulation.h"
#include "world/ClipVolumes.h"
#include "world/RocketLauncher.h"
#include "world/Scene.h"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace feint;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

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
};

// Grows fresh trees of `per_tree` expansions until about a second has passed.
Throughput measureGrowth(const planner::PlannerContext& context,
                         const planner::PlannerSettings& settings, const planner::Threats& threats,
                         std::optional<glm::vec2> command, std::int64_t per_tree) {
    planner::MotionTree tree(context, settings);
    std::int64_t expansions = 0;
    std::int64_t nodes = 0;
    double spent = 0.0;
    while (spent < 1.0) {
        tree.reset({13, 0.0, motion::Placement{}}, 100.0f);
        tree.setCommand(command);
        tree.setThreats(threats);
        planner::PlanBudget budget = planner::PlanBudget::nodes(per_tree);
        const Clock::time_point t0 = Clock::now();
        const std::int64_t done = tree.grow(budget);
        spent += secondsSince(t0);
        expansions += done;
        nodes += static_cast<std::int64_t>(tree.nodeCount());
        if (done == 0) {
            break;
        }
    }
    return {
        static_cast<double>(expansions) / spent,
        static_cast<double>(nodes) / static_cast<double>(std::max<std::int64_t>(1, expansions))};
}

struct DodgeFigures {
    int hits = 0;
    int ended = 0;
    double plan_s = 0.0;
    double simulated_s = 0.0;
};

DodgeFigures dodge(const world::Scene& scene, const motion::MotionLibrary& library,
                   const world::ClipVolumes& volumes, std::int64_t nodes_per_tick,
                   planner::Strategy strategy, std::uint32_t seed, double duration_s) {
    sim::SimulationSettings settings;
    settings.budget.nodes_per_tick = nodes_per_tick;
    settings.planner.dodge_strategy = strategy;
    settings.count_collisions = false;
    sim::Simulation simulation(scene, library, volumes, settings);
    const world::AvatarHandle avatar = *simulation.addAvatar(scene.spawnPoints().front().placement);
    world::RocketLauncherSettings launcher;
    launcher.pitch_deg = 0.0;
    launcher.dist_m = 30.0;
    launcher.speed_mps = 20.0;
    launcher.max_alive = 5;
    launcher.seed = seed;
    simulation.addLauncher(launcher, avatar);
    DodgeFigures f;
    while (simulation.world().time() < duration_s) {
        simulation.tick();
        f.plan_s += simulation.lastProfile().plan_s;
        for (const world::WorldEvent& e : simulation.events()) {
            if (e.kind == world::WorldEventKind::RocketHit) {
                ++f.hits;
                ++f.ended;
            } else if (e.kind == world::WorldEventKind::RocketExploded ||
                       e.kind == world::WorldEventKind::RocketExpired) {
                ++f.ended;
            }
        }
    }
    f.simulated_s = simulation.world().time();
    return f;
}

}  // namespace

int main() {
    const motion::MotionLibrary library =
        motion::loadMotionLibrary(std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json");
    const world::ClipVolumes volumes(library);
    const world::Scene arena = loadScene("arena");
    const world::Scene maze = loadScene("maze");
    const world::Scene field = loadScene("open_field");

    std::printf("feint-bench-planner (one core)\n");
    std::printf("bytes per node: %zu (TreeNode) + %zu per frontier entry while it waits\n",
                sizeof(planner::TreeNode), sizeof(float) * 2 + sizeof(std::int32_t) * 2);

    // Throughput without the planning horizon, so the frontier never runs dry.
    planner::PlannerSettings open;
    open.horizon_s = 0.0f;
    const planner::Threats rockets = fifteenRockets();
    {
        const planner::PlannerContext ctx{&library, &volumes, &arena};
        const Throughput t = measureGrowth(ctx, open, rockets, std::nullopt, 2000);
        std::printf("arena, 15 live rockets: %.0f expansions/s (%.2f nodes per expansion)\n",
                    t.expansions_per_s, t.nodes_per_expansion);
    }
    {
        const planner::PlannerContext ctx{&library, &volumes, &maze};
        const Throughput t =
            measureGrowth(ctx, open, planner::Threats{}, glm::vec2(0.0f, 1.0f), 2000);
        std::printf("maze, command forward:  %.0f expansions/s (%.2f nodes per expansion)\n",
                    t.expansions_per_s, t.nodes_per_expansion);
    }

    // Commit and re-score of a 10,000-node tree.
    {
        const planner::PlannerContext ctx{&library, &volumes, &arena};
        planner::MotionTree tree(ctx, open);
        double commit_s = 0.0;
        double rescore_s = 0.0;
        const int rounds = 20;
        std::size_t size = 0;
        for (int i = 0; i < rounds; ++i) {
            tree.reset({13, 0.0, motion::Placement{}}, 100.0f);
            tree.setThreats(rockets);
            planner::PlanBudget budget = planner::PlanBudget::nodes(1 << 20);
            while (tree.nodeCount() < 10000) {
                planner::PlanBudget one = planner::PlanBudget::nodes(1);
                if (tree.grow(one) == 0) {
                    break;
                }
            }
            size += tree.nodeCount();
            Clock::time_point t0 = Clock::now();
            tree.setHealth(90.0f - static_cast<float>(i));  // a re-score of the whole tree
            rescore_s += secondsSince(t0);
            t0 = Clock::now();
            tree.commit();
            commit_s += secondsSince(t0);
            (void)budget;
        }
        std::printf("tree of %zu nodes: re-score %.1f us, commit %.1f us\n", size / rounds,
                    rescore_s / rounds * 1e6, commit_s / rounds * 1e6);
    }

    // The dodge experiment over budgets: hit rate beside planning CPU.
    std::printf("dodge (pitch 0, dist 30, r 20, max 5), seeds 1-3, 60 s each, 60 Hz:\n");
    std::printf("  nodes/tick  strategy       hit rate   plan us per avatar-second\n");
    for (const std::int64_t nodes : {1, 5, 20, 150}) {
        for (const planner::Strategy s :
             {planner::Strategy::GoalDepth, planner::Strategy::BreadthFirst}) {
            DodgeFigures total;
            for (std::uint32_t seed = 1; seed <= 3; ++seed) {
                const DodgeFigures f = dodge(field, library, volumes, nodes, s, seed, 60.0);
                total.hits += f.hits;
                total.ended += f.ended;
                total.plan_s += f.plan_s;
                total.simulated_s += f.simulated_s;
            }
            std::printf("  %10lld  %-13s  %4d/%-4d %5.1f%%   %8.0f\n",
                        static_cast<long long>(nodes), planner::strategyName(s).c_str(), total.hits,
                        total.ended, 100.0 * total.hits / std::max(1, total.ended),
                        total.plan_s / total.simulated_s * 1e6);
        }
    }
    return 0;
}
