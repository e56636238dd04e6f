#pragma once

#include "motion/BodyPart.h"
#include "world/World.h"

#include <cstdint>
#include <optional>
#include <random>

namespace feint::world {

/// Settings of the scripted shooter that stands in for the thesis' human in 6.3.2 (the lab's
/// fig6_21, and a room that re-runs one of its runs).
struct ShooterSettings {
    double distance_m = 20.0;   ///< horizontal distance it fires from (metres)
    double speed_mps = 25.0;    ///< rocket speed (thesis 6.3.2: 25 m/s)
    double reload_s = 0.5;      ///< pause after its rocket ended before the next shot (seconds)
    double eye_height_m = 1.6;  ///< height of the launch point above the ground (metres)
    motion::BodyPart aim_part = motion::BodyPart::Chest;  ///< aimed at, where it is now
    std::uint32_t seed = 1;  ///< seeds the std::mt19937 that picks where it stands
    int shooter_id = 1;      ///< the shooter id its rockets carry
};

/// A scripted person with a rocket launcher: one rocket in the air at a time; when its rocket
/// has ended and the reload passed, it stands `distance_m` from the avatar on a side with a
/// clear line of fire (one of 18 headings, k * 20 degrees, tried from a random k on) and fires
/// at the avatar's aim part where it is now (no lead: a person aims at what they see).
class Shooter {
  public:
    explicit Shooter(ShooterSettings settings);

    /// Fires when allowed; the rocket launched, if any.
    std::optional<RocketHandle> update(World& world, AvatarHandle target);
    /// Rockets fired so far.
    int fired() const { return m_fired; }
    /// Shots skipped because no heading had a clear line of fire.
    int blocked() const { return m_blocked; }

  private:
    ShooterSettings m_settings;
    std::mt19937 m_rng;
    double m_ready_s = 0.0;  // earliest time of the next shot
    bool m_in_flight = false;
    int m_fired = 0;
    int m_blocked = 0;
};

}  // namespace feint::world
