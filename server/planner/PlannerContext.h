#pragma once

namespace feint::motion {
class MotionGraph;
class MotionLibrary;
}  // namespace feint::motion
namespace feint::world {
class Scene;
class ClipVolumes;
}  // namespace feint::world

namespace feint::planner {

/// What every tree of a room plans against, read-only while trees grow: the motion library,
/// its precomputed collision volumes and the scene.
struct PlannerContext {
    const motion::MotionLibrary* library = nullptr;
    const world::ClipVolumes* volumes = nullptr;
    const world::Scene* scene = nullptr;
    /// The graph whose pieces `library` holds, if any: its transitions found inside clips are
    /// branched on only near the root (PlannerSettings::exits_horizon_s).
    const motion::MotionGraph* graph = nullptr;
};

}  // namespace feint::planner
