#pragma once

#include "world/Command.h"

#include <glm/vec2.hpp>

#include <string>
#include <vector>

namespace feint::world {

/// One timed command of a route: from t_s on, the command holds until the next one.
struct TimedCommand {
    double t_s = 0.0;  ///< seconds since the start of the run
    Command command = Command::Forward;
};

/// A fixed way through a scene, as waypoints to steer through in order and/or as a timed
/// command sequence (the thesis' maze runs replay one of these).
struct Route {
    std::string name;
    std::vector<glm::vec2> waypoints;    ///< (x, z) in metres, in order
    std::vector<TimedCommand> commands;  ///< sorted by t_s

    /// The command in force at time t_s (the last one whose t_s <= t), Forward before the first.
    Command commandAt(double t_s) const;
};

}  // namespace feint::world
