#pragma once

#include "motion/Aabb.h"
#include "motion/ForwardKinematics.h"

#include <nlohmann/json_fwd.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace feint::bot {

/// A scene document that the bot cannot use; the message names the origin, object and field.
class SceneError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// One obstacle box of a scene (metres), with the object it belongs to.
struct ObstacleBox {
    std::string object;  ///< the scene object's name
    motion::Aabb box;    ///< where it stands (static objects only)
};

/// The static obstacles of a scene, read from the scene JSON the server serves, for the pilot's
/// own collision check: an avatar collides when a part's box overlaps an obstacle box by more
/// than a small depth. Moving objects (rotating, sliding) are left out (and counted).
class SceneObstacles {
  public:
    /// Validates a scene document against the scene schema, then its boxes (min < max);
    /// throws SceneError naming `origin`, the object and the field.
    static SceneObstacles fromJson(const nlohmann::json& document, const std::string& origin);
    /// A set of given boxes (for tests).
    explicit SceneObstacles(std::vector<ObstacleBox> boxes, int moving_objects = 0)
        : m_boxes(std::move(boxes)), m_moving_objects(moving_objects) {}

    /// Index of the first box that one of the part boxes overlaps by more than `depth_m` on
    /// every axis; -1 when none.
    int firstOverlap(const motion::PartBoxes& parts, float depth_m = 0.01f) const;
    /// The static boxes.
    const std::vector<ObstacleBox>& boxes() const { return m_boxes; }
    /// Objects left out because they move.
    int movingObjects() const { return m_moving_objects; }

  private:
    std::vector<ObstacleBox> m_boxes;
    int m_moving_objects = 0;
};

}  // namespace feint::bot
