#include "motion/synth/RootPath.h"

#include <algorithm>
#include <cmath>

namespace feint::motion::synth {
namespace {

glm::vec2 direction(double yaw) {
    // Yaw 0 faces +Z; (x, z) = (sin, cos).
    return {static_cast<float>(std::sin(yaw)), static_cast<float>(std::cos(yaw))};
}

constexpr int kSubsteps = 16;

}  // namespace

RootPath::RootPath(Curve speed, Curve yaw, Curve travel, double from, double to)
    : m_speed(std::move(speed)),
      m_yaw(std::move(yaw)),
      m_travel(std::move(travel)),
      m_from(from),
      m_step(1.0 / kSubsteps) {
    const int count = static_cast<int>(std::lround((to - from) * kSubsteps)) + 1;
    m_samples.resize(static_cast<std::size_t>(count));
    // Midpoint rule in double precision, then shift so that frame 0 is at the origin.
    double x = 0.0;
    double z = 0.0;
    std::vector<double> xs(m_samples.size());
    std::vector<double> zs(m_samples.size());
    for (int i = 1; i < count; ++i) {
        const double mid = from + (i - 0.5) * m_step;
        const double heading = m_yaw(mid) + m_travel(mid);
        const double ds = m_speed(mid) * m_step;
        x += std::sin(heading) * ds;
        z += std::cos(heading) * ds;
        xs[static_cast<std::size_t>(i)] = x;
        zs[static_cast<std::size_t>(i)] = z;
    }
    const double zero = -from * kSubsteps;
    const std::size_t i0 = static_cast<std::size_t>(std::floor(zero));
    const double t = zero - static_cast<double>(i0);
    const std::size_t i1 = std::min(i0 + 1, m_samples.size() - 1);
    const double x0 = xs[i0] + (xs[i1] - xs[i0]) * t;
    const double z0 = zs[i0] + (zs[i1] - zs[i0]) * t;
    for (std::size_t i = 0; i < m_samples.size(); ++i) {
        m_samples[i] = {static_cast<float>(xs[i] - x0), static_cast<float>(zs[i] - z0)};
    }
}

RootPath RootPath::still() {
    auto zero = [](double) { return 0.0; };
    return RootPath(zero, zero, zero, -1.0, 1.0);
}

glm::vec2 RootPath::position(double frame) const {
    const double last = m_from + static_cast<double>(m_samples.size() - 1) * m_step;
    const double f = std::clamp(frame, m_from, last);
    const double u = (f - m_from) / m_step;
    const std::size_t i = std::min(static_cast<std::size_t>(std::floor(u)), m_samples.size() - 1);
    const std::size_t j = std::min(i + 1, m_samples.size() - 1);
    const float t = static_cast<float>(u - static_cast<double>(i));
    glm::vec2 p = m_samples[i] + (m_samples[j] - m_samples[i]) * t;
    if (frame != f) {
        // Straight on beyond the integrated range.
        const double heading = m_yaw(f) + m_travel(f);
        p += direction(heading) * static_cast<float>(m_speed(f) * (frame - f));
    }
    return p;
}

float RootPath::yaw(double frame) const {
    return static_cast<float>(m_yaw(frame));
}

glm::vec2 RootPath::offset(double frame, float forward_m, float left_m) const {
    const double y = m_yaw(frame);
    const glm::vec2 fwd = direction(y);
    const glm::vec2 left{static_cast<float>(std::cos(y)), static_cast<float>(-std::sin(y))};
    return position(frame) + fwd * forward_m + left * left_m;
}

}  // namespace feint::motion::synth
