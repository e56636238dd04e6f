#pragma once

#include "world/Box.h"
#include "world/BoxGrid.h"
#include "world/CameraSpot.h"
#include "world/FieldBounds.h"
#include "world/Goal.h"
#include "world/MovingObject.h"
#include "world/Route.h"
#include "world/SceneError.h"
#include "world/SpawnPoint.h"

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>
#include <vector>

namespace feint::world {

/// Where a segment first meets a scene: the entry fraction along it and what it met.
struct SceneContact {
    float fraction = 0.0f;    ///< in [0, 1] along p0 -> p1
    bool moving = false;      ///< a moving object's box (else a static box)
    int index = 0;            ///< static box index, or moving object index
    std::string_view object;  ///< the object's name
    std::string_view part;    ///< the part's name
};

/// A scene: static obstacle boxes (behind a broadphase), moving obstacles evaluated at any
/// time, spawn points, goals, routes, camera spots and the field's bounds. Immutable once
/// loaded; shared read-only by worlds and planners (every query is safe from many threads).
class Scene {
  public:
    /// Reads a scene file (scenarios/scenes/NAME.json); throws SceneError whose message starts
    /// with the path and names the object and the field at fault. Nothing loads half.
    static Scene load(const std::string& path);
    /// The JSON document of a scene file, not yet validated (load is parse of it); throws
    /// SceneError naming the path, and the line of a number out of range.
    static nlohmann::json readDocument(const std::string& path);
    /// Validates a parsed document against the scene schema, then semantically (finite numbers
    /// within +-10 km, positive extents, known object kinds, unique names); `origin` starts
    /// every error message.
    static Scene parse(const nlohmann::json& document, const std::string& origin);

    /// The scene's name (as in its file).
    const std::string& name() const { return m_name; }
    /// What the scene is for.
    const std::string& description() const { return m_description; }
    /// Every static box, object by object in file order (broadphase indices).
    const std::vector<Box>& staticBoxes() const { return m_static; }
    /// The moving obstacles in file order.
    const std::vector<MovingObject>& movingObjects() const { return m_moving; }
    /// Where avatars may start (at least one).
    const std::vector<SpawnPoint>& spawnPoints() const { return m_spawns; }
    /// Named target areas.
    const std::vector<Goal>& goals() const { return m_goals; }
    /// Fixed routes (waypoints and/or timed commands).
    const std::vector<Route>& routes() const { return m_routes; }
    /// Viewpoints for shooters.
    const std::vector<CameraSpot>& cameraSpots() const { return m_cameras; }
    /// The field; its edges act as walls for the avatar.
    const FieldBounds& bounds() const { return m_bounds; }
    /// World direction (x, z) of the forward command, unit length.
    glm::vec2 forward() const { return m_forward; }
    /// The grid over staticBoxes().
    const BoxGrid& broadphase() const { return m_grid; }

    /// The spawn point of a name, or nullptr.
    const SpawnPoint* spawnPoint(const std::string& name) const;
    /// The goal of a name, or nullptr.
    const Goal* goal(const std::string& name) const;
    /// The route of a name, or nullptr.
    const Route* route(const std::string& name) const;

    /// True when the box overlaps any static box (touching counts), via the broadphase.
    bool overlapsStatic(const motion::Aabb& box) const { return m_grid.overlapsAny(box); }
    /// True when the box overlaps any moving object's box at time t_s.
    bool overlapsMoving(const motion::Aabb& box, double t_s) const;
    /// True when the box overlaps the swept bound of any moving object (at some time).
    bool mayOverlapMoving(const motion::Aabb& box) const;
    /// First contact of the segment p0 -> p1 with any static box or any moving box as placed
    /// at time t_s; the smallest fraction wins, a static box on a tie.
    std::optional<SceneContact> firstContact(const glm::vec3& p0, const glm::vec3& p1,
                                             double t_s) const;

  private:
    std::string m_name;
    std::string m_description;
    std::vector<Box> m_static;
    std::vector<MovingObject> m_moving;
    std::vector<SpawnPoint> m_spawns;
    std::vector<Goal> m_goals;
    std::vector<Route> m_routes;
    std::vector<CameraSpot> m_cameras;
    FieldBounds m_bounds;
    glm::vec2 m_forward{0.0f, 1.0f};
    BoxGrid m_grid;
};

}  // namespace feint::world
