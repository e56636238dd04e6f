#include "bot/RandomRocketModel.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace feint::bot {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

}  // namespace

RandomRocketModel::RandomRocketModel(RandomRocketSettings settings)
    : m_settings(settings), m_rng(settings.seed) {}

RocketShot RandomRocketModel::draw(const glm::vec3& target_m) {
    const double yaw_deg = static_cast<double>(m_rng() % 18u) * 20.0;
    const double pitch_deg =
        m_settings.pitch_deg ? *m_settings.pitch_deg : static_cast<double>(m_rng() % 18u) * 20.0;
    return shotFor(target_m, yaw_deg, pitch_deg);
}

RocketShot RandomRocketModel::shotFor(const glm::vec3& target_m, double yaw_deg,
                                      double pitch_deg) const {
    const double yaw = yaw_deg * kDegToRad;
    const double pitch = pitch_deg * kDegToRad;
    // From the aim point towards the launch point; the height folded above the horizon.
    const glm::vec3 out{static_cast<float>(std::cos(pitch) * std::sin(yaw)),
                        static_cast<float>(std::fabs(std::sin(pitch))),
                        static_cast<float>(std::cos(pitch) * std::cos(yaw))};
    RocketShot shot;
    shot.origin_m = target_m + out * static_cast<float>(m_settings.dist_m);
    shot.yaw_deg = yaw_deg;
    shot.pitch_deg = pitch_deg;
    yawPitchOf(-out, shot.yaw_rad, shot.pitch_rad);
    return shot;
}

void yawPitchOf(const glm::vec3& direction, float& yaw_rad, float& pitch_rad) {
    const float len = glm::length(direction);
    if (!(len > 0.0f)) {
        yaw_rad = 0.0f;
        pitch_rad = 0.0f;
        return;
    }
    const glm::vec3 d = direction / len;
    yaw_rad = std::atan2(d.x, d.z);
    pitch_rad = std::asin(std::clamp(d.y, -1.0f, 1.0f));
}

}  // namespace feint::bot
