#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace feint::planner {

class RocketIndex;

/// A live rocket as the planner predicts it: constant velocity from its launch until its
/// predicted end (its first obstacle contact, or the end of its lifetime).
struct RocketThreat {
    std::uint32_t id = 0;
    glm::vec3 origin{0.0f};    ///< position at launch (metres)
    glm::vec3 velocity{0.0f};  ///< metres per second
    double launch_time_s = 0.0;
    double end_time_s = 0.0;  ///< predicted time it explodes on an obstacle or expires

    glm::vec3 positionAt(double t_s) const {
        return origin + velocity * static_cast<float>(t_s - launch_time_s);
    }
};

/// A shooter's camera: its future shots come along its line of sight (Figure 6.19).
struct CameraThreat {
    glm::vec3 position{0.0f};
    glm::vec3 view{0.0f, 0.0f, 1.0f};  ///< view direction (any length > 0)
};

/// Everything that can hurt an avatar, as the planner sees it.
struct Threats {
    std::vector<RocketThreat> rockets;
    std::vector<CameraThreat> cameras;
    /// Nonzero: these threats and no others in the process carry it (sim::Simulation numbers
    /// every tick's), so a tree asked twice about them works out what changed once.
    std::uint64_t serial = 0;
    /// The same rockets with a grid over where they fly (sim::Simulation sets it), for trees to
    /// look only at the rockets near them and to keep without a copy each; none: a tree that
    /// needs one indexes `rockets` itself (planner::rocketIndexOf).
    std::shared_ptr<const RocketIndex> index;

    bool empty() const { return rockets.empty() && cameras.empty(); }
};

}  // namespace feint::planner
