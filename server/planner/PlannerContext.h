#pragma once

namespace feint::motion {
class MotionGraph;
class MotionLibrary;
class StopPaths;
}  // namespace feint::motion
namespace feint::world {
class AvatarForecast;
class AvatarGrid;
class ClipVolumes;
class Scene;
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
    /// Where the avatars stand this tick and where their committed motion takes them over the
    /// avoidance horizon, in the same order (PlannerSettings::avoid_avatars): the other
    /// avatars are obstacles to a tree's nodes. Read-only while trees grow.
    const world::AvatarGrid* avatars = nullptr;
    const world::AvatarForecast* forecast = nullptr;
    /// Every piece's quickest way to rest (PlannerSettings::avoid_avatars_reserve).
    const motion::StopPaths* stops = nullptr;
};

}  // namespace feint::planner
