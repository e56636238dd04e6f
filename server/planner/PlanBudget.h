#pragma once

#include <chrono>
#include <cstdint>

namespace feint::planner {

/// What one avatar may spend growing its tree in one call: a number of node expansions
/// (reproducible: every asserted test and lab run) or a wall-clock slice (as in the thesis).
/// The planner asks `allowsAnother()` before each expansion, so it overruns a wall-clock budget
/// by at most the one expansion in flight.
class PlanBudget {
  public:
    using Clock = std::chrono::steady_clock;

    /// A budget of at most `expansions` node expansions.
    static PlanBudget nodes(std::int64_t expansions);
    /// A budget of `seconds` of wall-clock time from now.
    static PlanBudget wallClock(double seconds);

    /// True while another expansion fits.
    bool allowsAnother() const;
    /// Records one expansion.
    void spend() { ++m_spent; }
    std::int64_t spent() const { return m_spent; }
    bool isWallClock() const { return m_wall_clock; }

  private:
    bool m_wall_clock = false;
    std::int64_t m_limit = 0;
    std::int64_t m_spent = 0;
    Clock::time_point m_deadline{};
};

}  // namespace feint::planner
