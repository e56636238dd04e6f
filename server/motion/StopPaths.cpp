#include "motion/StopPaths.h"

#include <cmath>
#include <functional>
#include <queue>
#include <utility>

namespace feint::motion {
namespace {

/// A clip that is its own successor and moves its root less than this plays on in place.
constexpr float kInPlaceM = 0.01f;
constexpr float kInPlaceRad = 3.14159265f / 180.0f;

}  // namespace

StopPaths::StopPaths(const MotionLibrary& library) {
    const std::size_t n = library.clips().size();
    m_rests.assign(n, 0);
    m_next.assign(n, 0);
    m_seconds.assign(n, -1.0);
    // Who leads into each clip: the graph reversed, for a search back from the resting clips.
    std::vector<std::vector<int>> into(n);
    for (const Clip& clip : library.clips()) {
        for (const int s : clip.next) {
            into[static_cast<std::size_t>(s - 1)].push_back(clip.id);
        }
    }
    using Entry = std::pair<double, int>;  // seconds to rest, clip
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    for (const Clip& clip : library.clips()) {
        const Placement& step = library.successorPlacement(clip.id);
        bool self = false;
        for (const int s : clip.next) {
            self = self || s == clip.id;
        }
        if (self && std::hypot(step.position.x, step.position.y) < kInPlaceM &&
            std::abs(step.yaw) < kInPlaceRad) {
            const std::size_t i = static_cast<std::size_t>(clip.id - 1);
            m_rests[i] = 1;
            m_next[i] = clip.id;
            m_seconds[i] = 0.0;
            open.push({0.0, clip.id});
        }
    }
    // Dijkstra from the resting clips along the reversed edges: a clip's way is the successor
    // with the least seconds, plus the clip's own; of equal ways found before it is settled,
    // the lower successor id's. The same library always gives the same ways.
    std::vector<std::uint8_t> settled(n, 0);
    while (!open.empty()) {
        const auto [seconds, clip] = open.top();
        open.pop();
        const std::size_t c = static_cast<std::size_t>(clip - 1);
        if (settled[c] != 0 || seconds > m_seconds[c]) {
            continue;
        }
        settled[c] = 1;
        for (const int p : into[c]) {
            const std::size_t i = static_cast<std::size_t>(p - 1);
            if (settled[i] != 0) {
                continue;
            }
            const double via = library.advanceSeconds(p) + seconds;
            const bool better = m_seconds[i] < 0.0 || via < m_seconds[i] ||
                                (via == m_seconds[i] && clip < m_next[i]);
            if (better) {
                m_seconds[i] = via;
                m_next[i] = clip;
                open.push({via, p});
            }
        }
    }
}

}  // namespace feint::motion
