#include "lab/PointRunner.h"

#include "sim/CrossingGroups.h"
#include "sim/PilotProbe.h"
#include "sim/RouteFollower.h"
#include "sim/Simulation.h"
#include "world/SceneVariant.h"
#include "world/Shooter.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <functional>
#include <optional>
#include <stdexcept>

namespace feint::lab {
namespace {

sim::SimulationSettings settingsFor(const ExperimentSpec& spec, const ExperimentPoint& p) {
    sim::SimulationSettings s;
    s.tick_hz = spec.budget.tick_hz;
    s.world.initial_health = kLabHealth;
    s.planner_threads = 0;
    s.planner = planner::plannerSettingsFromJson(p.planner, s.planner);
    if (p.nodes_per_s) {
        s.budget.nodes_per_second = *p.nodes_per_s;
    } else if (spec.budget.wall_clock) {
        s.budget.wall_clock_s = spec.budget.msPerTick(p.ms_per_frame) / 1000.0;
    } else {
        s.budget.nodes_per_tick = spec.budget.nodesPerTick(p.ms_per_frame);
    }
    const bool commands = followsCommand(spec.kind);
    if (p.strategy) {
        if (commands) {
            s.planner.command_strategy = *p.strategy;
        } else {
            s.planner.dodge_strategy = *p.strategy;
        }
    }
    s.planner.analysis = p.analysis;
    s.planner.max_depth = p.max_depth;
    s.count_collisions = commands;
    return s;
}

const world::Scene& sceneOf(const LabData& data, const std::string& name) {
    const auto it = data.scenes.find(name);
    if (it == data.scenes.end()) {
        throw std::invalid_argument("scene '" + name + "' was not loaded");
    }
    return it->second;
}

// The far edge of every obstacle along the scene's forward axis (metres along forward).
float farEdge(const world::Scene& scene) {
    const glm::vec2 f = scene.forward();
    float edge = -1e9f;
    const auto extend = [&](const motion::Aabb& b) {
        for (const float x : {b.min.x, b.max.x}) {
            for (const float z : {b.min.z, b.max.z}) {
                edge = std::max(edge, glm::dot(glm::vec2(x, z), f));
            }
        }
    };
    for (const world::Box& b : scene.staticBoxes()) {
        extend(b.box);
    }
    for (const world::MovingObject& m : scene.movingObjects()) {
        extend(m.sweptBound());
    }
    return edge;
}

// Counts the tick's events and the avatar's commits into the tally.
void tallyTick(sim::Simulation& sim, world::AvatarHandle avatar, std::int64_t& seen_commits,
               RunTally& t) {
    for (const world::WorldEvent& e : sim.events()) {
        switch (e.kind) {
            case world::WorldEventKind::RocketLaunched:
                ++t.launched;
                break;
            case world::WorldEventKind::RocketHit:
                ++t.hits;
                break;
            case world::WorldEventKind::RocketExploded:
                ++t.exploded;
                break;
            case world::WorldEventKind::RocketExpired:
                ++t.expired;
                break;
            case world::WorldEventKind::SegmentAppended:
            case world::WorldEventKind::MotionRestarted:
                break;
        }
    }
    const planner::MotionTree* tree = sim.tree(avatar);
    if (tree != nullptr && tree->counters().commits > seen_commits) {
        seen_commits = tree->counters().commits;
        t.remaining.add(static_cast<double>(tree->counters().last_remaining));
    }
    t.plan_s += sim.lastProfile().plan_s;
}

void finish(sim::Simulation& sim, world::AvatarHandle avatar, RunTally& t) {
    const sim::AvatarStats* stats = sim.stats(avatar);
    if (stats != nullptr) {
        t.commits = stats->commits;
        t.collision_ticks = stats->collision_ticks;
        t.clips_used = stats->clips_used;
        t.warped_clips = stats->warped_clips;
    }
    t.expansions = sim.expansions();
    t.sim_s = sim.world().time();
    t.ticks = sim.ticks();
    t.world_hash = sim.world().hash();
}

// crossing: the two groups in the middle of the scene, shuttling for the run; with rockets,
// each avatar has a launcher of its own, seeded apart.
void runCrossing(sim::Simulation& sim, const world::Scene& scene, const ExperimentPoint& p,
                 std::uint32_t seed, double duration_s, world::MotionLogRecorder* recorder,
                 RunTally& t) {
    sim::CrossingGroups::Settings g;
    g.size = p.group_size;
    g.abreast = p.abreast;
    g.spacing_m = static_cast<float>(p.spacing_m);
    g.gap_m = static_cast<float>(p.gap_m);
    // As a crossing room places them (net::Room, RoomScenario::script_crossing).
    sim::CrossingGroups groups(sim, g, scene);
    if (p.rockets) {
        groups.addLaunchers(sim, launcherFor(p, seed));  // avatar k's seeded seed * 1000 + k
    }
    if (recorder != nullptr) {
        recorder->observe(sim.world());
    }
    t.runs = 1;
    const world::AvatarHandle first = groups.avatars().front();
    std::int64_t seen_commits = 0;
    while (sim.world().time() < duration_s) {
        sim.tick();
        if (recorder != nullptr) {
            recorder->observe(sim.world());
        }
        groups.afterTick(sim);
        tallyTick(sim, first, seen_commits, t);
        t.overlap_ticks += sim.lastProfile().overlap_ticks;
    }
    t.crossings = groups.crossings();
    t.avatar_s = sim.world().time() * static_cast<double>(groups.avatars().size());
    finish(sim, first, t);
}

}  // namespace

world::RocketLauncherSettings launcherFor(const ExperimentPoint& p, std::uint32_t seed) {
    world::RocketLauncherSettings l;
    l.pitch_deg = p.pitch_deg;
    l.dist_m = p.dist_m;
    l.speed_mps = p.speed_mps;
    l.max_alive = p.max_alive;
    l.min_interval_s = p.min_interval_s;
    l.lead = p.lead;
    l.seed = seed;
    return l;
}

world::ShooterSettings shooterFor(const ExperimentPoint& p, std::uint32_t seed) {
    world::ShooterSettings s;
    s.distance_m = p.fire_distance_m;
    s.speed_mps = p.shot_speed_mps;
    s.reload_s = p.reload_s;
    s.seed = seed;
    return s;
}

RunTally runPoint(const ExperimentSpec& spec, const ExperimentPoint& p, const LabData& data,
                  std::uint32_t seed, double duration_s, world::MotionLogRecorder* recorder) {
    std::optional<world::Scene> variant;
    if (p.vary_scene) {
        const auto doc = data.scene_documents.find(p.scene);
        if (doc == data.scene_documents.end()) {
            throw std::invalid_argument("scene '" + p.scene + "' was not loaded");
        }
        variant.emplace(
            world::Scene::parse(world::sceneVariant(doc->second, seed),
                                p.scene + " (variant of seed " + std::to_string(seed) + ")"));
    }
    const world::Scene& scene = variant ? *variant : sceneOf(data, p.scene);
    if (scene.spawnPoints().empty()) {
        throw std::invalid_argument("scene '" + p.scene + "' has no spawn point");
    }
    sim::Simulation sim(scene, data.graph, data.volumes, settingsFor(spec, p));
    if (spec.kind == ExperimentKind::Crossing) {
        RunTally t;
        runCrossing(sim, scene, p, seed, duration_s, recorder, t);
        return t;
    }
    // One tick, seen by the recorder if any; `inputs` runs in the tick's input phase.
    const auto tick = [&sim, recorder](const std::function<void()>& inputs = {}) {
        sim.tick(inputs);
        if (recorder != nullptr) {
            recorder->observe(sim.world());
        }
    };
    const std::optional<world::AvatarHandle> spawned =
        sim.addAvatar(scene.spawnPoints().front().placement);
    if (!spawned) {
        throw std::runtime_error("the world has no room for the avatar");
    }
    const world::AvatarHandle avatar = *spawned;
    if (recorder != nullptr) {
        recorder->observe(sim.world());
    }
    RunTally t;
    t.runs = 1;
    std::int64_t seen_commits = 0;

    switch (spec.kind) {
        case ExperimentKind::Scenes: {
            sim.setCommand(avatar, world::Command::Forward);
            const float edge = farEdge(scene);
            double beyond = 0.0;
            while (sim.world().time() < duration_s) {
                tick();
                tallyTick(sim, avatar, seen_commits, t);
                beyond = glm::dot(sim.placementOf(avatar)->position, scene.forward()) - edge;
                if (beyond >= 3.0) {
                    ++t.passed;
                    t.time_to_pass_s.add(sim.world().time());
                    break;
                }
            }
            t.beyond_m.add(beyond);
            break;
        }
        case ExperimentKind::Maze: {
            const world::Route* route = scene.route(p.route);
            if (route == nullptr || scene.goals().empty()) {
                throw std::invalid_argument("scene '" + p.scene + "' has no route '" + p.route +
                                            "' or no goal");
            }
            sim::RouteFollower follower(*route, scene.forward());
            const world::Goal& goal = scene.goals().front();
            std::optional<world::Command> last;
            while (sim.world().time() < duration_s) {
                const std::optional<world::Command> command =
                    follower.update(sim.placementOf(avatar)->position);
                if (command != last) {
                    sim.setCommand(avatar, command);
                    last = command;
                }
                tick();
                tallyTick(sim, avatar, seen_commits, t);
                if (goal.reachedBy(sim.placementOf(avatar)->position)) {
                    ++t.passed;
                    t.time_to_pass_s.add(sim.world().time());
                    break;
                }
            }
            break;
        }
        case ExperimentKind::RandomRockets: {
            sim.addLauncher(launcherFor(p, seed), avatar);
            while (sim.world().time() < duration_s) {
                tick();
                tallyTick(sim, avatar, seen_commits, t);
            }
            break;
        }
        case ExperimentKind::Shooter: {
            world::Shooter shooter(shooterFor(p, seed));
            while (sim.world().time() < duration_s) {
                // The shooter acts in the input phase, before the world steps, like a client.
                tick([&]() { shooter.update(sim.world(), avatar); });
                tallyTick(sim, avatar, seen_commits, t);
            }
            t.blocked_shots = shooter.blocked();
            break;
        }
        case ExperimentKind::Crossing:
            break;  // runCrossing
        case ExperimentKind::Response: {
            sim::PilotProbe::Settings s;
            s.seed = seed;
            const glm::vec2 centre = 0.5f * (scene.bounds().min + scene.bounds().max);
            sim::PilotProbe probe(s, data.graph, scene.forward(), centre);
            while (sim.world().time() < duration_s) {
                probe.beforeTick(sim, avatar);
                tick();
                probe.afterTick(sim, avatar);
                tallyTick(sim, avatar, seen_commits, t);
            }
            t.reversal_s = probe.reversals();
            t.turn_s = probe.turns();
            break;
        }
    }
    finish(sim, avatar, t);
    return t;
}

}  // namespace feint::lab
