#pragma once

#include <glm/vec3.hpp>

#include <string>

namespace feint::world {

/// A named viewpoint for a shooter: where the camera stands and what it looks at (metres).
struct CameraSpot {
    std::string name;
    glm::vec3 position{0.0f};
    glm::vec3 look_at{0.0f, 0.0f, 1.0f};
};

}  // namespace feint::world
