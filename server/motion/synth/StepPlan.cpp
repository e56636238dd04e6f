#include "motion/synth/StepPlan.h"

#include "motion/Placement.h"
#include "motion/synth/Curves.h"

#include <algorithm>
#include <cmath>

namespace feint::motion::synth {
namespace {

// A swing moves across the ground over at least a fifth of its frames, however high it must
// rise first.
constexpr double kMostRise = 0.4;

}  // namespace

LimbSample StepPlan::at(double frame) const {
    LimbSample out;
    if (m_plants.empty()) {
        return out;
    }
    auto planted = [](const Plant& p) {
        LimbSample s;
        s.position = p.position;
        s.yaw = p.yaw;
        return s;
    };
    if (frame <= m_plants.front().lift) {
        return planted(m_plants.front());
    }
    for (std::size_t i = 0; i + 1 < m_plants.size(); ++i) {
        const Plant& a = m_plants[i];
        const Plant& b = m_plants[i + 1];
        if (frame <= a.lift) {
            return planted(a);
        }
        if (frame < b.land) {
            const double s = (frame - a.lift) / (b.land - a.lift);
            // The share of the swing spent rising to the clearance (and coming down from it).
            const double rise =
                m_clearance > 0.0f && m_height > 0.0f
                    ? std::min(kMostRise, std::asin(std::min(
                                              1.0, static_cast<double>(m_clearance / m_height))) /
                                              kPi)
                    : 0.0;
            const float e = static_cast<float>(smoothstep((s - rise) / (1.0 - 2.0 * rise)));
            out.position = a.position + (b.position - a.position) * e;
            out.yaw = a.yaw + wrapAngle(b.yaw - a.yaw) * e;
            out.height = m_height * static_cast<float>(std::sin(kPi * s));
            out.swing = static_cast<float>(s);
            out.planted = false;
            return out;
        }
    }
    return planted(m_plants.back());
}

}  // namespace feint::motion::synth
