#include "sim/CommitSchedule.h"

#include <algorithm>
#include <cmath>

namespace feint::sim {

CommitSchedule::CommitSchedule(int lead_ticks, int min_per_tick)
    : m_lead_ticks(std::max(0, lead_ticks)), m_min_per_tick(std::max(1, min_per_tick)) {}

std::vector<std::size_t> CommitSchedule::chooseNow(std::vector<CommitCandidate> candidates,
                                                   double must_by, double dt) const {
    const double window_end = must_by + m_lead_ticks * dt;
    candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                    [&](const CommitCandidate& c) { return c.due_s > window_end; }),
                     candidates.end());
    std::sort(candidates.begin(), candidates.end(),
              [](const CommitCandidate& a, const CommitCandidate& b) {
                  return a.due_s < b.due_s || (a.due_s == b.due_s && a.agent < b.agent);
              });
    // The k-th plan phase from now (k = 0 now) can choose those due by must_by + k dt. Choosing
    // `even` now, the most that any prefix of the window needs per tick, lets every later tick
    // choose as many: a burst spreads evenly over the ticks before it falls due.
    std::size_t mandatory = 0;
    std::size_t even = 0;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const double ticks_late = (candidates[i].due_s - must_by) / dt;
        const std::size_t k =
            ticks_late <= 0.0 ? 0 : static_cast<std::size_t>(std::ceil(ticks_late - 1e-9));
        const std::size_t by_then = i + 1;
        if (k == 0) {
            mandatory = by_then;
        }
        even = std::max(even, (by_then + k) / (k + 1));
    }
    // Few at a time: each when it is due.
    const std::size_t need =
        even <= static_cast<std::size_t>(m_min_per_tick) ? mandatory : std::max(mandatory, even);
    std::vector<std::size_t> now;
    now.reserve(need);
    for (std::size_t i = 0; i < need; ++i) {
        now.push_back(candidates[i].agent);
    }
    return now;
}

}  // namespace feint::sim
