#include "sim/AdaptiveBudget.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace feint::sim;

namespace {

constexpr double kPeriod = 1.0 / 60.0;

/// A machine on which planning costs `fixed` seconds a tick, plus per expansion and per visit.
struct Machine {
    double fixed = 0.5e-3;
    double per_expansion = 3e-6;
    double per_visit = 0.2e-6;
    double planSeconds(double expansions, double visits) const {
        return fixed + per_expansion * expansions + per_visit * visits;
    }
};

}  // namespace

TEST_CASE("AdaptiveBudget: converges to the share of the tick from the measured cost, steadily") {
    AdaptiveBudget budget(kPeriod, 0.35);
    const Machine m;
    const std::int64_t full = 60000;
    std::vector<double> scales;
    for (int t = 0; t < 600; ++t) {
        // Commits come and go: every 30th tick brings many visits.
        const double commit_visits = t % 30 == 0 ? 15000.0 : 2000.0;
        const double scale = budget.scale(full, commit_visits);
        const double expansions = std::floor(scale * full);
        const double plan = m.planSeconds(expansions, commit_visits);
        budget.observe(plan, static_cast<std::int64_t>(expansions),
                       static_cast<std::int64_t>(commit_visits),
                       static_cast<std::int64_t>(commit_visits), 0.5e-3);
        if (t >= 500) {
            scales.push_back(scale);
            // The commits come out of the tick's growth: the plan phase fits its share, burst
            // or not.
            CHECK(plan <= 0.35 * kPeriod * 1.05);
        }
    }
    // On ordinary ticks, the budget a model of this machine gives, and no swinging.
    const double expected =
        (0.35 * kPeriod - 0.5e-3 - m.fixed - m.per_visit * 2000.0) / m.per_expansion / full;
    double lo = 1.0;
    double hi = 0.0;
    for (std::size_t i = 0; i < scales.size(); ++i) {
        if ((500 + i) % 30 != 0) {
            lo = std::min(lo, scales[i]);
            hi = std::max(hi, scales[i]);
        }
    }
    CHECK(lo == Approx(expected).epsilon(0.05));
    CHECK(hi == Approx(expected).epsilon(0.05));
}

TEST_CASE("AdaptiveBudget: a tick the machine took from us moves the budget little") {
    AdaptiveBudget budget(kPeriod, 0.35);
    const Machine m;
    const std::int64_t full = 60000;
    double before = 0.0;
    for (int t = 0; t < 400; ++t) {
        const double scale = budget.scale(full, 1000.0);
        const double expansions = std::floor(scale * full);
        double plan = m.planSeconds(expansions, 1000.0);
        if (t == 300) {
            before = scale;
            plan += 0.25;  // a quarter of a second elsewhere
        }
        budget.observe(plan, static_cast<std::int64_t>(expansions), 1000, 1000, 0.5e-3);
        if (t == 301) {
            CHECK(scale == Approx(before).epsilon(0.1));
        }
    }
}

TEST_CASE("AdaptiveBudget: before a few ticks are measured, a small budget") {
    AdaptiveBudget budget(kPeriod, 0.35);
    CHECK(budget.scale(100000, 0.0) == Approx(0.01));
    CHECK(budget.scale(500, 0.0) == 1.0);
}
