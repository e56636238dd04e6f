#pragma once

#include "lab/ExperimentSpec.h"
#include "lab/RunTally.h"
#include "motion/MotionGraph.h"
#include "world/ClipVolumes.h"
#include "world/MotionLogRecorder.h"
#include "world/Scene.h"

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

/// Runs one point of an experiment once, headless (a sim::Simulation, no network), for
/// `duration_s` simulated seconds (scenes and maze stop earlier once passed), seeded.
/// Deterministic for node budgets. With a recorder, it observes the world after every tick (the
/// avatar's committed motion, for a motion log).
RunTally runPoint(const ExperimentSpec& spec, const ExperimentPoint& point, const LabData& data,
                  std::uint32_t seed, double duration_s,
                  world::MotionLogRecorder* recorder = nullptr);

}  // namespace feint::lab
