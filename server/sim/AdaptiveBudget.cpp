#include "sim/AdaptiveBudget.h"

#include <algorithm>
#include <limits>

namespace feint::sim {

AdaptiveBudget::AdaptiveBudget(double period_s, double plan_share)
    : m_period_s(period_s), m_plan_share(plan_share) {}

void AdaptiveBudget::observe(double plan_s, std::int64_t expansions, std::int64_t visits,
                             std::int64_t commit_visits, double other_s) {
    constexpr double alpha = 1.0 / kMemoryTicks;
    constexpr double lambda = 1.0 - 1.0 / kMemoryTicks;
    m_other_visits +=
        alpha *
        (static_cast<double>(std::max<std::int64_t>(0, visits - commit_visits)) - m_other_visits);
    m_other_s += alpha * (other_s - m_other_s);
    const std::array<double, 3> x{1.0, static_cast<double>(expansions) / kScale,
                                  static_cast<double>(visits) / kScale};
    double predicted = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
        predicted += m_theta[i] * x[i];
    }
    double y = plan_s;
    if (m_ticks >= kWarmupTicks && predicted > 0.0) {
        y = std::min(y, 4.0 * predicted);  // a tick the machine took from us is not our cost
    }
    // Recursive least squares with forgetting: k = P x / (lambda + x'P x), P symmetric.
    std::array<double, 3> px{};
    for (std::size_t r = 0; r < 3; ++r) {
        for (std::size_t c = 0; c < 3; ++c) {
            px[r] += m_p[r * 3 + c] * x[c];
        }
    }
    double denominator = lambda;
    for (std::size_t i = 0; i < 3; ++i) {
        denominator += x[i] * px[i];
    }
    const double error = y - predicted;
    for (std::size_t i = 0; i < 3; ++i) {
        m_theta[i] = std::max(i == 0 ? 0.0 : 1e-9, m_theta[i] + px[i] / denominator * error);
    }
    // P = (P - k x'P) / lambda, with k = px / denominator and x'P = px'.
    for (std::size_t r = 0; r < 3; ++r) {
        for (std::size_t c = 0; c < 3; ++c) {
            m_p[r * 3 + c] = (m_p[r * 3 + c] - px[r] * px[c] / denominator) / lambda;
        }
    }
    ++m_ticks;
}

double AdaptiveBudget::threatAllowance(double commit_visits) const {
    if (m_ticks < kWarmupTicks) {
        return std::numeric_limits<double>::infinity();
    }
    const double time_s = 0.5 * (m_plan_share * m_period_s - m_other_s - fixedSeconds()) -
                          commit_visits * secondsPerVisit();
    return std::max(0.0, time_s / secondsPerVisit());
}

double AdaptiveBudget::scale(std::int64_t full_expansions, double commit_visits) const {
    if (full_expansions <= 0) {
        return 1.0;
    }
    if (m_ticks < kWarmupTicks) {
        return std::min(1.0, kWarmupExpansions / static_cast<double>(full_expansions));
    }
    const double time_s = m_plan_share * m_period_s - m_other_s - fixedSeconds() -
                          (commit_visits + m_other_visits) * secondsPerVisit();
    const double expansions = time_s / secondsPerExpansion();
    return std::clamp(expansions / static_cast<double>(full_expansions), 0.0, 1.0);
}

}  // namespace feint::sim
