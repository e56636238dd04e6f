#pragma once

#include "lab/ExperimentSpec.h"
#include "lab/RunTally.h"
#include "motion/MotionGraph.h"
#include "world/ClipVolumes.h"
#include "world/MotionLogRecorder.h"
#include "world/RocketLauncher.h"
#include "world/Scene.h"
#include "world/Shooter.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>

namespace feint::lab {

/// What every run reads and nobody changes: the motion library, its volumes and the scenes.
struct LabData {
    const motion::MotionGraph& graph;   ///< what the avatars play (source() is the library)
    const world::ClipVolumes& volumes;  ///< of the graph's library
    std::map<std::string, world::Scene> scenes;             ///< by name
    std::map<std::string, nlohmann::json> scene_documents;  ///< the same, as read
};

/// The lab avatar's health: large enough that no run ends the avatar (a hit takes 10); the
/// planner's M_blood looks at health differences only. Within float precision (the tree stores
/// floats).
constexpr double kLabHealth = 100000.0;

/// Whether the strategy under test is the command strategy (a scene's forward, the maze's
/// route) rather than the dodge strategy.
inline bool followsCommand(ExperimentKind kind) {
    return kind == ExperimentKind::Scenes || kind == ExperimentKind::Maze ||
           kind == ExperimentKind::Crossing;
}

/// The random-rocket launcher of a point, seeded (random_rockets).
world::RocketLauncherSettings launcherFor(const ExperimentPoint& point, std::uint32_t seed);
/// The scripted shooter of a point, seeded (shooter).
world::ShooterSettings shooterFor(const ExperimentPoint& point, std::uint32_t seed);

/// Runs one point of an experiment once, headless (a sim::Simulation, no network), for
/// `duration_s` simulated seconds (scenes and maze stop earlier once passed), seeded.
/// Deterministic for node budgets. With a recorder, it observes the world after every tick (the
/// avatar's committed motion, for a motion log).
RunTally runPoint(const ExperimentSpec& spec, const ExperimentPoint& point, const LabData& data,
                  std::uint32_t seed, double duration_s,
                  world::MotionLogRecorder* recorder = nullptr);

}  // namespace feint::lab
