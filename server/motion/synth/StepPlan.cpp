#include "motion/synth/StepPlan.h"

#include "motion/Placement.h"
#include "motion/synth/Curves.h"

#include <cmath>

namespace feint::motion::synth {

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
            const float e = static_cast<float>(smoothstep(s));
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
