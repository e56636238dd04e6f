#include "bot/RandomRocketModel.h"

#include "core/RandomRockets.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace feint::bot {

RandomRocketModel::RandomRocketModel(RandomRocketSettings settings)
    : m_settings(settings), m_rng(settings.seed) {}

RocketShot RandomRocketModel::draw(const glm::vec3& target_m) {
    const core::LaunchDirection d = core::drawLaunchDirection(m_rng, m_settings.pitch_deg);
    return shotFor(target_m, d.yaw_deg, d.pitch_deg);
}

RocketShot RandomRocketModel::shotFor(const glm::vec3& target_m, double yaw_deg,
                                      double pitch_deg) const {
    // From the aim point towards the launch point; the height folded above the horizon.
    const glm::vec3 out = core::launchOffset({yaw_deg, pitch_deg});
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
