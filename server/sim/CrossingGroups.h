#pragma once

#include "sim/CrossingSettings.h"
#include "sim/Simulation.h"
#include "world/RocketLauncher.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <vector>

namespace feint::sim {

/// Two groups of avatars walking head-on through each other, again and again: a dense crossing
/// for avatars that see each other (PlannerSettings::avoid_avatars). The groups stand `abreast`
/// wide and size / abreast deep, spacing_m apart, their fronts gap_m apart along the scene's
/// forward, facing each other. Every avatar shuttles: it walks towards the other group's far
/// end and, once past it by kTurnM, turns back (Command::Forward or Back) for its own group's
/// far end, and so on. Each end reached is one crossing.
class CrossingGroups {
  public:
    using Settings = CrossingSettings;
    /// How far past the far row an avatar walks before it turns back (metres).
    static constexpr float kTurnM = 3.0f;

    /// Places both groups around `origin` (the first group's front, middle), given their first
    /// commands. Throws std::runtime_error when the world has no room for them.
    CrossingGroups(Simulation& sim, const Settings& settings, const glm::vec2& origin,
                   const glm::vec2& forward);
    /// Places both groups in the middle of `scene` facing along its forward (the first group's
    /// front half the gap before the centre of the scene's bounds), as the lab's crossing
    /// experiment and a crossing room do.
    CrossingGroups(Simulation& sim, const Settings& settings, const world::Scene& scene);

    /// Gives each avatar a launcher of its own: avatar k's (in avatars() order) is `settings`
    /// seeded seed * 1000 + k, its rockets carrying shooter -2 - k, so that its max_alive is its
    /// own. `settings.seed` is the run's seed.
    void addLaunchers(Simulation& sim, const world::RocketLauncherSettings& settings) const;

    /// Turns back every avatar past its end: call after each tick.
    void afterTick(Simulation& sim);

    const std::vector<world::AvatarHandle>& avatars() const { return m_avatars; }
    /// Ends reached, all avatars.
    std::int64_t crossings() const { return m_crossings; }

  private:
    struct Walker {
        float low = 0.0f;     ///< the end behind it at the start (along forward)
        float high = 0.0f;    ///< the end ahead of it at the start
        bool outward = true;  ///< walking towards `high`
        bool forward = true;  ///< its outward command is Forward (else Back)
    };
    glm::vec2 m_origin;
    glm::vec2 m_forward;
    std::vector<world::AvatarHandle> m_avatars;
    std::vector<Walker> m_walkers;
    std::int64_t m_crossings = 0;
};

}  // namespace feint::sim
