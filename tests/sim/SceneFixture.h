#pragma once

// The shipped motion library and a shipped scene, loaded once per test in one line.

#include "TestPaths.h"

#include "motion/MotionLibraryFile.h"
#include "sim/Simulation.h"
#include "world/ClipVolumes.h"
#include "world/Scene.h"

#include <memory>
#include <sstream>
#include <string>

namespace feint::test {

inline const motion::MotionLibrary& defaultLibrary() {
    static const motion::MotionLibrary library =
        motion::loadMotionLibrary(std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json");
    return library;
}

inline const world::ClipVolumes& defaultVolumes() {
    static const world::ClipVolumes volumes(defaultLibrary());
    return volumes;
}

/// The clips an avatar committed, in order, for a failure message.
inline std::string clipsUsed(const sim::AvatarStats& stats) {
    std::ostringstream out;
    for (int c : stats.clip_sequence) {
        out << c << ' ';
    }
    return out.str();
}

struct SceneRun {
    world::Scene scene;
    sim::Simulation sim;

    SceneRun(const std::string& scene_name, const sim::SimulationSettings& settings)
        : scene(world::Scene::load(std::string(FEINT_SCENARIOS_DIR) + "/scenes/" + scene_name +
                                   ".json")),
          sim(scene, defaultLibrary(), defaultVolumes(), settings) {}
};

}  // namespace feint::test
