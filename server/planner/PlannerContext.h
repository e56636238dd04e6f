#pragma once

namespace feint::motion {
class MotionLibrary;
}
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
};

}  // namespace feint::planner
