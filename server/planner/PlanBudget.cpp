#include "planner/PlanBudget.h"

namespace feint::planner {

PlanBudget PlanBudget::nodes(std::int64_t expansions) {
    PlanBudget b;
    b.m_limit = expansions;
    return b;
}

PlanBudget PlanBudget::wallClock(double seconds) {
    PlanBudget b;
    b.m_wall_clock = true;
    b.m_deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(seconds));
    return b;
}

bool PlanBudget::allowsAnother() const {
    if (m_wall_clock) {
        return Clock::now() < m_deadline;
    }
    return m_spent < m_limit;
}

}  // namespace feint::planner
