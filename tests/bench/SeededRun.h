#pragma once

#include "CpuTime.h"

#include "motion/MotionLibrary.h"
#include "planner/PlanBudget.h"
#include "planner/PlannerContext.h"
#include "planner/PlannerSettings.h"
#include "planner/Threats.h"
#include "world/ClipVolumes.h"
#include "world/RocketLauncher.h"
#include "world/Scene.h"
#include "world/World.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace feint::bench {

/// One avatar in a scene with seeded inputs: an optional command, an optional random-rocket
/// launcher (Figure 6.23), a node budget per tick and a duration.
struct SeededScene {
    std::string label;
    const world::Scene* scene = nullptr;
    motion::Placement spawn;
    int first_clip = 13;  ///< stand
    std::optional<glm::vec2> command;
    /// Later changes of the command: from each time (seconds) on, that direction (or none).
    std::vector<std::pair<double, std::optional<glm::vec2>>> command_changes;
    std::optional<world::RocketLauncherSettings> launcher;
    double duration_s = 10.0;
    std::int64_t nodes_per_tick = 100;
    double tick_hz = 60.0;
    planner::PlannerSettings settings;
};

/// One call a run made to its planner, in order (the inputs of the replay).
struct PlannerCall {
    enum class Kind { Command, Health, Threats, Grow, Commit };
    Kind kind = Kind::Grow;
    std::optional<glm::vec2> command;  ///< Command
    float health = 0.0f;               ///< Health
    std::size_t threats = 0;           ///< Threats: index into SeededOutcome::threats
    std::int64_t nodes = 0;            ///< Grow: the node budget
};

/// What a planner did over a seeded run.
struct SeededOutcome {
    std::vector<int> clips;  ///< every committed clip, in order
    int hits = 0;
    int rockets_ended = 0;
    std::int64_t expansions = 0;
    double simulated_s = 0.0;
    motion::MotionSegment first;            ///< what the avatar played at the start
    float first_health = 0.0f;              ///< and its health then
    std::vector<PlannerCall> calls;         ///< every call to the planner after reset
    std::vector<planner::Threats> threats;  ///< the threats of the Threats calls
};

/// Runs a seeded scene with a planner of type Planner (planner::MotionTree or
/// ReferencePlanner), tick by tick in the order of sim::Simulation: the launcher fires, the
/// world steps, hits lower the planner's health, due clips are committed, then the planner
/// learns the threats and grows within the tick's node budget. Every call to the planner is
/// recorded, so that replayCpuSeconds can time the planner alone.
template <typename Planner>
SeededOutcome runSeeded(const SeededScene& s, const motion::MotionLibrary& library,
                        const world::ClipVolumes& volumes) {
    world::World w(*s.scene, library, volumes);
    const world::AvatarHandle avatar = *w.spawnAvatar(s.spawn, s.first_clip);
    std::optional<world::RocketLauncher> launcher;
    if (s.launcher) {
        launcher.emplace(*s.launcher);
    }
    SeededOutcome out;
    out.first = w.avatar(avatar)->segments.back();
    out.first_health = static_cast<float>(w.avatar(avatar)->health);
    Planner planner(planner::PlannerContext{&library, &volumes, s.scene}, s.settings);
    planner.reset(out.first, out.first_health);
    const auto command = [&](std::optional<glm::vec2> direction) {
        PlannerCall call;
        call.kind = PlannerCall::Kind::Command;
        call.command = direction;
        out.calls.push_back(call);
        planner.setCommand(direction);
    };
    command(s.command);
    std::map<std::uint32_t, double> end_s;  // predicted end of each live rocket
    const double dt = 1.0 / s.tick_hz;
    std::size_t next_change = 0;
    while (w.time() < s.duration_s) {
        if (next_change < s.command_changes.size() &&
            w.time() >= s.command_changes[next_change].first) {
            command(s.command_changes[next_change].second);
            ++next_change;
        }
        if (launcher) {
            launcher->update(w, avatar);
        }
        w.step(dt);
        for (const world::WorldEvent& e : w.drainEvents()) {
            if (e.kind == world::WorldEventKind::RocketHit) {
                ++out.hits;
                PlannerCall call;
                call.kind = PlannerCall::Kind::Health;
                call.health = static_cast<float>(e.health_after);
                out.calls.push_back(call);
                planner.setHealth(call.health);
            }
            if (e.kind == world::WorldEventKind::RocketHit ||
                e.kind == world::WorldEventKind::RocketExploded ||
                e.kind == world::WorldEventKind::RocketExpired) {
                ++out.rockets_ended;
                end_s.erase(e.rocket_id);
            }
        }
        for (;;) {
            const std::optional<double> due = w.nextSegmentTime(avatar);
            if (!due || *due > w.time() + dt) {
                break;
            }
            PlannerCall call;
            call.kind = PlannerCall::Kind::Commit;
            out.calls.push_back(call);
            const motion::MotionSegment next = planner.commit();
            if (w.appendSegment(avatar, next.clip) != world::AppendResult::Appended) {
                break;
            }
            out.clips.push_back(next.clip);
        }
        w.drainEvents();
        planner::Threats threats;
        for (const world::RocketHandle h : w.rockets()) {
            const world::Rocket& r = *w.rocket(h);
            auto it = end_s.find(r.id);
            if (it == end_s.end()) {
                const std::optional<world::SceneContact> contact =
                    s.scene->firstContact(r.origin, r.positionAt(r.expiryTime()), r.launch_time_s);
                it = end_s
                         .emplace(r.id, contact ? r.launch_time_s + contact->fraction * r.lifetime_s
                                                : r.expiryTime())
                         .first;
            }
            threats.rockets.push_back({r.id, r.origin, r.velocity, r.launch_time_s, it->second});
        }
        PlannerCall call;
        call.kind = PlannerCall::Kind::Threats;
        call.threats = out.threats.size();
        out.calls.push_back(call);
        out.threats.push_back(std::move(threats));
        planner.setThreats(out.threats.back());
        call.kind = PlannerCall::Kind::Grow;
        call.nodes = s.nodes_per_tick;
        out.calls.push_back(call);
        planner::PlanBudget budget = planner::PlanBudget::nodes(call.nodes);
        out.expansions += planner.grow(budget);
    }
    out.simulated_s = w.time();
    return out;
}

/// A planner making the calls of a recorded run again.
struct Replay {
    double cpu_s = 0.0;  ///< this thread's CPU for the calls (not the planner's construction)
    bool same = true;    ///< every commit chose the run's clip
    std::size_t first_difference = 0;  ///< the first commit that did not (when !same)
};

/// A fresh planner (of any type) makes the calls of a run again: the world, the launcher and
/// the threats are not part of it, so its CPU time is the planner's alone. The world only
/// reacts to the clips committed, so a planner that commits the run's clips at every call would
/// have made the same run: replaying one planner's run with another compares the two.
template <typename Planner>
Replay replay(const SeededScene& s, const SeededOutcome& run, const motion::MotionLibrary& library,
              const world::ClipVolumes& volumes) {
    Planner planner(planner::PlannerContext{&library, &volumes, s.scene}, s.settings);
    std::size_t commits = 0;
    Replay out;
    const double t0 = threadCpuSeconds();
    planner.reset(run.first, run.first_health);
    for (const PlannerCall& call : run.calls) {
        switch (call.kind) {
            case PlannerCall::Kind::Command:
                planner.setCommand(call.command);
                break;
            case PlannerCall::Kind::Health:
                planner.setHealth(call.health);
                break;
            case PlannerCall::Kind::Threats:
                planner.setThreats(run.threats[call.threats]);
                break;
            case PlannerCall::Kind::Grow: {
                planner::PlanBudget budget = planner::PlanBudget::nodes(call.nodes);
                planner.grow(budget);
                break;
            }
            case PlannerCall::Kind::Commit: {
                const int clip = planner.commit().clip;
                if (out.same && (commits >= run.clips.size() || clip != run.clips[commits])) {
                    out.same = false;
                    out.first_difference = commits;
                }
                ++commits;
                break;
            }
        }
        if (!out.same) {
            break;  // the runs part here: what follows would see other inputs
        }
    }
    out.cpu_s = threadCpuSeconds() - t0;
    return out;
}

}  // namespace feint::bench
