#pragma once

#include "motion/BodyPart.h"
#include "world/World.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

namespace feint::world {

/// Settings of the random-rocket launcher of the thesis' Figure 6.23.
struct RocketLauncherSettings {
    double dist_m = 30.0;     ///< launch distance from the aim point (metres)
    double speed_mps = 20.0;  ///< rocket speed r (metres per second)
    /// No launch while this many rockets of its shooter fly: launchers that share a shooter
    /// (a room's) share the cap.
    int max_alive = 7;
    /// No launch while this many of this launcher's own rockets fly; 0: no cap of its own.
    int max_alive_each = 0;
    double min_interval_s = 0.1;  ///< at least this long between launches (seconds)
    /// Fixed elevation of the launch point seen from the aim point (degrees), as in the
    /// experiments; when empty, drawn like the yaw: k * 20 degrees, k in 0..17, with angles
    /// past the horizon folded back above it (the direction keeps |sin| as its height).
    std::optional<double> pitch_deg = 0.0;
    double lifetime_s = 0.0;  ///< 0: twice the flight time to the aim point
    motion::BodyPart aim_part = motion::BodyPart::Chest;  ///< where rockets are aimed
    /// false (the thesis' Figure 6.23): aim at the part where the avatar is at launch, so a
    /// rocket hits an avatar that does not move; true: lead it, aiming where the part will be on
    /// arrival if the avatar keeps playing its committed motion, so a rocket hits unless the
    /// avatar changes what it planned (a much harder shooter).
    bool lead = false;
    std::uint32_t seed = 1;  ///< seeds the std::mt19937
    /// The first launch waits a part of min_interval_s drawn from the seed (from world time
    /// 0), so that launchers made together do not fire together ever after.
    bool stagger = false;
    int shooter = -2;  ///< the shooter id its rockets carry
};

/// Where a launcher's rocket starts and how it flies.
struct RocketAim {
    glm::vec3 origin{0.0f};    ///< launch point (metres)
    glm::vec3 velocity{0.0f};  ///< metres per second
    glm::vec3 target{0.0f};    ///< the predicted aim point at arrival (metres)
    double arrival_time_s = 0.0;
};

/// The random-rocket launcher (Figure 6.23): draws a yaw of (k % 18) * 20 degrees (k from a
/// seeded std::mt19937), and aims at the avatar's part where the avatar will be on arrival if
/// it keeps playing its committed motion, so a rocket hits unless the avatar reacts.
class RocketLauncher {
  public:
    explicit RocketLauncher(RocketLauncherSettings settings);

    /// Launches at the avatar when allowed (fewer than max_alive of its shooter's rockets and
    /// fewer than max_alive_each of its own fly, and the interval has passed); the handle of
    /// the rocket launched, if any.
    std::optional<RocketHandle> update(World& world, AvatarHandle target);
    /// The aim for given yaw and pitch steps (k * 20 degrees each) at the world's time.
    std::optional<RocketAim> aim(const World& world, AvatarHandle target, double yaw_deg,
                                 double pitch_deg) const;

    /// The settings it was made with.
    const RocketLauncherSettings& settings() const { return m_settings; }
    /// Rockets launched so far.
    int launched() const { return m_launched; }

  private:
    RocketLauncherSettings m_settings;
    std::mt19937 m_rng;
    double m_last_launch_s = -1e30;
    int m_launched = 0;
    std::vector<RocketHandle> m_own;  ///< its rockets launched and, when last looked, flying
};

}  // namespace feint::world
