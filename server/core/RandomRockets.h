#pragma once

#include <glm/vec3.hpp>

#include <optional>
#include <random>

namespace feint::core {

/// Where one of the thesis' random rockets (Figure 6.23) comes from, seen from its aim point.
/// The world's launcher and the bot's model both draw and place their rockets with these, so
/// that one definition of the figure serves the server and its clients.
struct LaunchDirection {
    double yaw_deg = 0.0;    ///< k * 20 degrees, k in 0..17 (0 faces +Z, positive turns left)
    double pitch_deg = 0.0;  ///< the elevation of the launch point (degrees)
};

/// Draws a direction: yaw = (rng() % 18) * 20 degrees, then the pitch, fixed (`pitch_deg`) or,
/// when none, drawn the same way.
LaunchDirection drawLaunchDirection(std::mt19937& rng, const std::optional<double>& pitch_deg);

/// The unit vector from the aim point towards the launch point, the height folded above the
/// horizon: (cos p sin y, |sin p|, cos p cos y). A rocket starts `dist` along it and flies back.
glm::vec3 launchOffset(const LaunchDirection& direction);

}  // namespace feint::core
