#pragma once

#include "world/WorldEvent.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>

namespace feint::world {

/// A rocket: constant velocity from its launch; position(t) = origin + velocity * (t - launch).
struct Rocket {
    std::uint32_t id = 0;                ///< unique in its world, in launch order from 1
    glm::vec3 origin{0.0f};              ///< launch point (metres)
    glm::vec3 velocity{0.0f};            ///< metres per second
    double launch_time_s = 0.0;          ///< simulation time of the launch (seconds)
    double lifetime_s = 0.0;             ///< seconds it flies before it expires
    int shooter = -1;                    ///< who fired it (a shooter or launcher id; -1 none)
    std::optional<AvatarHandle> target;  ///< the avatar a launcher aimed it at, if any

    /// Where the rocket is at time t_s (it does not check the lifetime).
    glm::vec3 positionAt(double t_s) const {
        return origin + velocity * static_cast<float>(t_s - launch_time_s);
    }
    /// The time at which the rocket expires (seconds).
    double expiryTime() const { return launch_time_s + lifetime_s; }
};

}  // namespace feint::world
