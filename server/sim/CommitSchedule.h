#pragma once

#include <cstddef>
#include <vector>

namespace feint::sim {

/// An avatar whose next clip is still to be chosen, and when it falls due (seconds: the time
/// by which the world must have it).
struct CommitCandidate {
    std::size_t agent = 0;
    double due_s = 0.0;
};

/// When avatars choose their next clip. A choice must be made in the plan phase before the
/// world phase that appends it (`must_by`: the end of the next world step); it may be made up to
/// `lead_ticks` plan phases earlier. While no tick of the window would have to choose more than
/// `min_per_tick`, each chooses exactly those due; beyond that, a tick chooses (earliest due
/// first) the most that any part of the window needs per tick if spread evenly over the ticks
/// before it falls due, so that no later tick has to choose more.
///
/// So avatars that fall due together (a crowd spawned at once, playing the same clips) choose
/// over several ticks instead of in one, and a tick's commit work stays near the crowd's mean;
/// an avatar alone, or a crowd whose clips end at different times, chooses exactly when due.
class CommitSchedule {
  public:
    CommitSchedule(int lead_ticks, int min_per_tick);

    /// The agents (of `candidates`) that choose now, earliest due first.
    std::vector<std::size_t> chooseNow(std::vector<CommitCandidate> candidates, double must_by,
                                       double dt) const;

    int leadTicks() const { return m_lead_ticks; }

  private:
    int m_lead_ticks;
    int m_min_per_tick;
};

}  // namespace feint::sim
