#include "core/RandomRockets.h"

#include <cmath>

namespace feint::core {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

}  // namespace

LaunchDirection drawLaunchDirection(std::mt19937& rng, const std::optional<double>& pitch_deg) {
    LaunchDirection d;
    d.yaw_deg = static_cast<double>(rng() % 18u) * 20.0;
    d.pitch_deg = pitch_deg ? *pitch_deg : static_cast<double>(rng() % 18u) * 20.0;
    return d;
}

glm::vec3 launchOffset(const LaunchDirection& direction) {
    const double yaw = direction.yaw_deg * kDegToRad;
    const double pitch = direction.pitch_deg * kDegToRad;
    return {static_cast<float>(std::cos(pitch) * std::sin(yaw)),
            static_cast<float>(std::fabs(std::sin(pitch))),
            static_cast<float>(std::cos(pitch) * std::cos(yaw))};
}

}  // namespace feint::core
