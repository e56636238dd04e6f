#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <random>

namespace feint::bot {

/// Settings of the random-rocket model of the thesis' Figure 6.23.
struct RandomRocketSettings {
    /// Elevation of the launch point seen from the aim point (degrees); none: drawn like the
    /// yaw, k * 20 degrees with k in 0..17, folded above the horizon (|sin| as its height).
    std::optional<double> pitch_deg = 0.0;
    double dist_m = 30.0;     ///< launch distance from the aim point (metres)
    double speed_mps = 20.0;  ///< rocket speed r (metres per second)
    std::uint32_t seed = 1;   ///< seeds the std::mt19937
};

/// One drawn launch: where the rocket starts and which way it flies.
struct RocketShot {
    glm::vec3 origin_m{0.0f};  ///< launch point (metres)
    float yaw_rad = 0.0f;      ///< flight heading (radians; 0 faces +Z, positive turns left)
    float pitch_rad = 0.0f;    ///< flight elevation (radians; positive climbs)
    double yaw_deg = 0.0;      ///< the drawn direction from the aim point (degrees)
    double pitch_deg = 0.0;    ///< the drawn elevation from the aim point (degrees)
};

/// Draws launch directions as Figure 6.23 does: yaw = (rand() % 18) x 20 degrees, and puts the
/// launch point `dist_m` from the predicted aim point in that direction, flying back at it.
class RandomRocketModel {
  public:
    /// A model with its own seeded generator.
    explicit RandomRocketModel(RandomRocketSettings settings);

    /// Flight time from launch to the aim point (seconds): dist / speed.
    double flightSeconds() const { return m_settings.dist_m / m_settings.speed_mps; }
    /// Draws the next direction and aims at `target_m`, the aim point at the arrival time.
    RocketShot draw(const glm::vec3& target_m);
    /// The shot for given directions (degrees) at `target_m`: deterministic, for tests.
    RocketShot shotFor(const glm::vec3& target_m, double yaw_deg, double pitch_deg) const;

    /// The settings it was made with.
    const RandomRocketSettings& settings() const { return m_settings; }

  private:
    RandomRocketSettings m_settings;
    std::mt19937 m_rng;
};

/// Heading and elevation (radians) of a direction, as the protocol's fire message reads them:
/// direction = (cos p sin y, sin p, cos p cos y).
void yawPitchOf(const glm::vec3& direction, float& yaw_rad, float& pitch_rad);

}  // namespace feint::bot
