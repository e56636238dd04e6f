#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace feint::motion::synth {

/// Pi, in single precision.
inline constexpr float kPi = 3.14159265358979323846f;

/// Degrees to radians.
constexpr float radians(float degrees) {
    return degrees * kPi / 180.0f;
}

/// 0 below 0, 1 above 1, and a C1 ease (3s^2 - 2s^3) in between.
inline double smoothstep(double s) {
    s = std::clamp(s, 0.0, 1.0);
    return s * s * (3.0 - 2.0 * s);
}

/// The ease from 0 at frame `from` to 1 at frame `to` (smoothstep of the fraction).
inline double ease(double frame, double from, double to) {
    return smoothstep((frame - from) / (to - from));
}

/// A bump: 0 outside [from, to], sin^2 shaped inside, peaking at 1 in the middle.
inline double bump(double frame, double from, double to) {
    if (frame <= from || frame >= to) {
        return 0.0;
    }
    const double s = std::sin(kPi * (frame - from) / (to - from));
    return s * s;
}

/// One keyframed channel: values at frames, interpolated by a Catmull-Rom spline (C1), held
/// constant before the first and after the last key.
class Track {
  public:
    /// Keys as (frame, value) pairs, in increasing frame order.
    Track(std::initializer_list<std::pair<double, double>> keys) : m_keys(keys) {}

    /// The channel's value at a (fractional) frame.
    double operator()(double frame) const {
        if (m_keys.empty()) {
            return 0.0;
        }
        if (frame <= m_keys.front().first) {
            return m_keys.front().second;
        }
        if (frame >= m_keys.back().first) {
            return m_keys.back().second;
        }
        std::size_t i = 0;
        while (m_keys[i + 1].first < frame) {
            ++i;
        }
        const auto& k1 = m_keys[i];
        const auto& k2 = m_keys[i + 1];
        const double h = k2.first - k1.first;
        const double s = (frame - k1.first) / h;
        // Tangents (per frame) from the neighbours; zero at the first and last key so that
        // the motion eases in and out.
        auto tangent = [this](std::size_t k) {
            if (k == 0 || k + 1 >= m_keys.size()) {
                return 0.0;
            }
            return (m_keys[k + 1].second - m_keys[k - 1].second) /
                   (m_keys[k + 1].first - m_keys[k - 1].first);
        };
        const double m1 = tangent(i) * h;
        const double m2 = tangent(i + 1) * h;
        const double s2 = s * s;
        const double s3 = s2 * s;
        return (2 * s3 - 3 * s2 + 1) * k1.second + (s3 - 2 * s2 + s) * m1 +
               (-2 * s3 + 3 * s2) * k2.second + (s3 - s2) * m2;
    }

  private:
    std::vector<std::pair<double, double>> m_keys;
};

}  // namespace feint::motion::synth
