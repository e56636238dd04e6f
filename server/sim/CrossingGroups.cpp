#include "sim/CrossingGroups.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <stdexcept>

namespace feint::sim {

CrossingGroups::CrossingGroups(Simulation& sim, const Settings& settings, const glm::vec2& origin,
                               const glm::vec2& forward)
    : m_origin(origin), m_forward(glm::normalize(forward)) {
    const int abreast = std::max(1, settings.abreast);
    const int deep = (settings.size + abreast - 1) / abreast;
    const float depth_m = settings.spacing_m * static_cast<float>(deep - 1);
    // The first group's rows stand at -depth_m..0 along forward, the second's at gap..gap+depth.
    const float first_low = -depth_m - kTurnM;
    const float second_high = settings.gap_m + depth_m + kTurnM;
    const glm::vec2 side{m_forward.y, -m_forward.x};
    const float yaw = std::atan2(m_forward.x, m_forward.y);
    for (int group = 0; group < 2; ++group) {
        for (int k = 0; k < settings.size; ++k) {
            const int column = k % abreast;
            const int row = k / abreast;
            const float across =
                settings.spacing_m * (static_cast<float>(column) - 0.5f * (abreast - 1));
            const float along = group == 0 ? -settings.spacing_m * static_cast<float>(row)
                                           : settings.gap_m + settings.spacing_m * row;
            motion::Placement p;
            p.position = m_origin + along * m_forward + across * side;
            p.yaw = motion::wrapAngle(group == 0 ? yaw : yaw + 3.14159265f);
            const std::optional<world::AvatarHandle> h = sim.addAvatar(p);
            if (!h) {
                throw std::runtime_error("the world has no room for the crossing groups");
            }
            Walker w;
            w.forward = group == 0;
            w.low = group == 0 ? first_low : second_high;
            w.high = group == 0 ? second_high : first_low;
            sim.setCommand(*h, w.forward ? world::Command::Forward : world::Command::Back);
            m_avatars.push_back(*h);
            m_walkers.push_back(w);
        }
    }
}

CrossingGroups::CrossingGroups(Simulation& sim, const Settings& settings, const world::Scene& scene)
    : CrossingGroups(sim, settings,
                     0.5f * (scene.bounds().min + scene.bounds().max) -
                         0.5f * settings.gap_m * scene.forward(),
                     scene.forward()) {}

void CrossingGroups::addLaunchers(Simulation& sim,
                                  const world::RocketLauncherSettings& settings) const {
    std::uint32_t k = 0;
    for (const world::AvatarHandle a : m_avatars) {
        world::RocketLauncherSettings l = settings;
        l.seed = settings.seed * 1000u + k;
        l.shooter = -2 - static_cast<int>(k++);  // max_alive of its own
        sim.addLauncher(l, a);
    }
}

void CrossingGroups::afterTick(Simulation& sim) {
    for (std::size_t i = 0; i < m_avatars.size(); ++i) {
        Walker& w = m_walkers[i];
        const std::optional<motion::Placement> p = sim.placementOf(m_avatars[i]);
        if (!p) {
            continue;
        }
        const float along = glm::dot(p->position - m_origin, m_forward);
        const float target = w.outward ? w.high : w.low;
        const float from = w.outward ? w.low : w.high;
        // Past the end it walks to (on the far side of it from where it came).
        const bool past = (target - from) > 0.0f ? along >= target : along <= target;
        if (!past) {
            continue;
        }
        ++m_crossings;
        w.outward = !w.outward;
        const bool forward = w.outward == w.forward;
        sim.setCommand(m_avatars[i], forward ? world::Command::Forward : world::Command::Back);
    }
}

}  // namespace feint::sim
