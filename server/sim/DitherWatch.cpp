#include "sim/DitherWatch.h"

#include <cmath>

namespace feint::sim {
namespace {

// Motions below these do not count as going one way or the other.
constexpr float kMinStepM = 0.1f;
constexpr float kMinTurnRad = 0.35f;  // 20 degrees

bool oppositeSigns(float a, float b, float least) {
    return std::fabs(a) >= least && std::fabs(b) >= least && (a > 0.0f) != (b > 0.0f);
}

}  // namespace

DitherWatch::DitherWatch(const motion::MotionLibrary& source, int min_alternations,
                         double min_span_s)
    : m_min_alternations(min_alternations), m_min_span_s(min_span_s) {
    for (const motion::Clip& clip : source.clips()) {
        const motion::Placement& end =
            clip.ground[static_cast<std::size_t>(source.advanceFrames(clip.id))];
        m_motion.push_back({end.position.y, end.position.x, end.yaw});
    }
}

bool DitherWatch::opposite(int a, int b) const {
    if (a < 1 || b < 1 || a > static_cast<int>(m_motion.size()) ||
        b > static_cast<int>(m_motion.size())) {
        return false;
    }
    const Motion& ma = m_motion[static_cast<std::size_t>(a - 1)];
    const Motion& mb = m_motion[static_cast<std::size_t>(b - 1)];
    return oppositeSigns(ma.turn_rad, mb.turn_rad, kMinTurnRad) ||
           oppositeSigns(ma.lateral_m, mb.lateral_m, kMinStepM) ||
           oppositeSigns(ma.forward_m, mb.forward_m, kMinStepM);
}

void DitherWatch::commandChanged() {
    m_recent.clear();
    m_reported = false;
}

std::optional<std::pair<int, int>> DitherWatch::started(int source_clip, double time_s) {
    m_recent.push_back({source_clip, time_s});
    const std::size_t n = static_cast<std::size_t>(m_min_alternations);
    if (m_recent.size() > n) {
        m_recent.erase(m_recent.begin());
    }
    const int a = m_recent.front().first;
    const int b = m_recent.size() > 1 ? m_recent[1].first : 0;
    bool loop = m_recent.size() == n && opposite(a, b);
    for (std::size_t i = 0; loop && i < m_recent.size(); ++i) {
        loop = m_recent[i].first == (i % 2 == 0 ? a : b);
    }
    loop = loop && m_recent.back().second - m_recent.front().second >= m_min_span_s;
    if (!loop) {
        m_reported = false;
        return std::nullopt;
    }
    if (m_reported) {
        return std::nullopt;
    }
    m_reported = true;
    return std::make_pair(a, b);
}

}  // namespace feint::sim
