#include "sim/CommitSchedule.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <random>
#include <vector>

using namespace feint::sim;

namespace {

constexpr double kDt = 1.0 / 60.0;

/// Runs the schedule tick by tick over candidates that stay until chosen; returns, per agent,
/// the tick it chose in, and the most chosen in any tick.
struct Run {
    std::map<std::size_t, int> chosen_at;
    std::size_t most_in_a_tick = 0;
};

Run run(const CommitSchedule& schedule, const std::vector<CommitCandidate>& all, int ticks) {
    Run r;
    for (int t = 0; t < ticks; ++t) {
        std::vector<CommitCandidate> open;
        for (const CommitCandidate& c : all) {
            if (r.chosen_at.count(c.agent) == 0) {
                open.push_back(c);
            }
        }
        const double must_by = (t + 2) * kDt;
        const std::vector<std::size_t> now = schedule.chooseNow(open, must_by, kDt);
        r.most_in_a_tick = std::max(r.most_in_a_tick, now.size());
        for (const std::size_t a : now) {
            r.chosen_at[a] = t;
        }
    }
    return r;
}

/// The last tick in which a candidate may choose: its must_by still reaches its due time.
int lastTick(const CommitCandidate& c) {
    return static_cast<int>(std::ceil(c.due_s / kDt - 1e-9)) - 2;
}

}  // namespace

TEST_CASE("CommitSchedule: a few at a time, each chooses in the last tick before it is due") {
    const CommitSchedule schedule(15, 8);
    std::vector<CommitCandidate> all;
    for (std::size_t i = 0; i < 40; ++i) {
        all.push_back({i, (10 + 5 * static_cast<double>(i % 8)) * kDt + 0.5 * kDt});
    }
    const Run r = run(schedule, all, 80);
    REQUIRE(r.chosen_at.size() == all.size());
    for (const CommitCandidate& c : all) {
        CHECK(r.chosen_at.at(c.agent) == lastTick(c));
    }
}

TEST_CASE("CommitSchedule: a crowd due together spreads evenly over the ticks before, none late") {
    const CommitSchedule schedule(15, 8);
    std::vector<CommitCandidate> all;
    for (std::size_t i = 0; i < 1000; ++i) {
        all.push_back({i, 40.5 * kDt});
    }
    const Run r = run(schedule, all, 60);
    REQUIRE(r.chosen_at.size() == all.size());
    // 1000 over the 16 ticks of the window: 63 a tick at most.
    CHECK(r.most_in_a_tick == 63);
    for (const CommitCandidate& c : all) {
        const int t = r.chosen_at.at(c.agent);
        CHECK(t <= lastTick(c));
        CHECK(t >= lastTick(c) - 15);
    }
}

TEST_CASE("CommitSchedule: random dues are never chosen late nor before the window (seeded)") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> due(0.0, 2.0);
    for (int trial = 0; trial < 20; ++trial) {
        const int lead = static_cast<int>(rng() % 20);
        const CommitSchedule schedule(lead, 1 + static_cast<int>(rng() % 10));
        std::vector<CommitCandidate> all;
        const std::size_t n = 1 + rng() % 500;
        for (std::size_t i = 0; i < n; ++i) {
            all.push_back({i, 3.0 * kDt + due(rng)});
        }
        const Run r = run(schedule, all, 200);
        REQUIRE(r.chosen_at.size() == n);
        for (const CommitCandidate& c : all) {
            const int t = r.chosen_at.at(c.agent);
            CHECK(t <= lastTick(c));
            CHECK(t >= lastTick(c) - lead);
        }
    }
}
