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

StepPlan::StepPlan(float swing_height_m, float clearance_m)
    : m_height(swing_height_m),
      m_rise(clearance_m > 0.0f && swing_height_m > 0.0f
                 ? std::min(kMostRise,
                            std::asin(std::min(1.0, static_cast<double>(clearance_m) /
                                                        static_cast<double>(swing_height_m))) /
                                kPi)
                 : 0.0) {}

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
            const float e = static_cast<float>(smoothstep((s - m_rise) / (1.0 - 2.0 * m_rise)));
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
