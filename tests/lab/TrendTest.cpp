// The thesis' trends, asserted on the --quick runs of the real program (node budgets: each run
// is deterministic for its seed). Only trends the current planner shows are asserted here;
// scenarios/experiments/RESULTS.md lists those it does not show (goal+aging above goal only in
// fig6_15, fig6_26's strategies), with numbers.

#include "LabRunFixture.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <initializer_list>
#include <map>
#include <string>

namespace {

struct Rate {
    long long hits = 0;
    long long n = 0;
    double lo = 0.0;
    double hi = 0.0;
    double rate() const { return n > 0 ? static_cast<double>(hits) / static_cast<double>(n) : 0.0; }
};

// Hit rate of the rows where `field` == value (pooled over the other parameters).
template <typename T>
Rate pooled(const nlohmann::json& result, const std::string& field, const T& value) {
    Rate r;
    int rows = 0;
    for (const auto& row : result["rows"]) {
        if (row.at(field).get<T>() == value) {
            r.hits += row["hit_rate"]["hits"].get<long long>();
            r.n += row["hit_rate"]["n"].get<long long>();
            r.lo = row["hit_rate"]["ci95"][0].get<double>();
            r.hi = row["hit_rate"]["ci95"][1].get<double>();
            ++rows;
        }
    }
    REQUIRE(rows > 0);
    return r;
}

// Hit rate of the one row matching two fields.
template <typename A, typename B>
Rate at(const nlohmann::json& result, const std::string& fa, const A& a, const std::string& fb,
        const B& b) {
    for (const auto& row : result["rows"]) {
        if (row.at(fa).get<A>() == a && row.at(fb).get<B>() == b) {
            Rate r;
            r.hits = row["hit_rate"]["hits"].get<long long>();
            r.n = row["hit_rate"]["n"].get<long long>();
            r.lo = row["hit_rate"]["ci95"][0].get<double>();
            r.hi = row["hit_rate"]["ci95"][1].get<double>();
            return r;
        }
    }
    FAIL("no row " << fa << "=" << a << ", " << fb << "=" << b);
    return {};
}

std::string rates(const nlohmann::json& result, const std::string& field) {
    std::string s;
    for (const auto& row : result["rows"]) {
        s += row.at(field).dump() + ": " + row["hit_rate"]["hits"].dump() + "/" +
             row["hit_rate"]["n"].dump() + "  ";
    }
    return s;
}

}  // namespace

namespace {

// Mean nodes kept at a commit, in the one row of a strategy and a thinking time.
double remaining(const nlohmann::json& result, const std::string& strategy, int ms) {
    for (const auto& row : result["rows"]) {
        if (row.at("strategy") == strategy && row.at("ms_per_frame") == ms) {
            REQUIRE(row["remaining_nodes"]["n"].get<long long>() >= 10);
            return row["remaining_nodes"]["mean"].get<double>();
        }
    }
    FAIL("no row " << strategy << " at " << ms << " ms");
    return 0.0;
}

}  // namespace

TEST_CASE(
    "Lab trend 6.15: goal-directed trees keep more nodes than breadth-first, more with time") {
    const nlohmann::json r = feint::test::runQuick("fig6_15");
    INFO(r["rows"].dump());
    for (const int ms : {10, 15, 20, 25, 30}) {
        // Type1 and Type2 clearly above Type3 at every thinking time (the thesis' ratios of
        // Type1 to Type3 are 1.4 to 2.0; the quick run's are 1.2 to 1.6).
        CHECK(remaining(r, "goal_aging", ms) > 1.15 * remaining(r, "breadth_first", ms));
        CHECK(remaining(r, "goal_only", ms) > 1.5 * remaining(r, "breadth_first", ms));
    }
    // Growing with the thinking time, at 30 ms at least twice what 10 ms keeps. Not goal only:
    // with no aging and no horizon its tree is one greedy dive along the path that makes the
    // most way (its keys grow with the way made), as deep as the pool allows, so its size
    // follows where the dive went more than the budget; there only 30 ms > 10 ms is asked.
    for (const std::string strategy : {"goal_aging", "breadth_first"}) {
        double previous = 0.0;
        for (const int ms : {10, 15, 20, 25, 30}) {
            CHECK(remaining(r, strategy, ms) > previous);
            previous = remaining(r, strategy, ms);
        }
        CHECK(remaining(r, strategy, 30) > 2.0 * remaining(r, strategy, 10));
    }
    CHECK(remaining(r, "goal_only", 30) > remaining(r, "goal_only", 10));
}

TEST_CASE("Lab trend 6.25 A: the hit rate rises with the number of rockets alive") {
    const nlohmann::json r = feint::test::runQuick("fig6_25a");
    INFO(rates(r, "max_alive"));
    const Rate five = pooled(r, "max_alive", 5);
    CHECK(five.rate() < pooled(r, "max_alive", 10).rate());
    CHECK(five.rate() < pooled(r, "max_alive", 15).rate());
    CHECK(five.rate() < pooled(r, "max_alive", 20).rate());
}

TEST_CASE("Lab trend 6.25 B: the hit rate rises with rocket speed") {
    const nlohmann::json r = feint::test::runQuick("fig6_25b");
    INFO(rates(r, "speed_mps"));
    double previous = -1.0;
    for (const int speed : {15, 20, 30, 35, 40}) {
        const double rate = pooled(r, "speed_mps", speed).rate();
        CHECK(rate > previous);
        previous = rate;
    }
}

TEST_CASE("Lab trend 6.25 C: the hit rate falls with pitch") {
    const nlohmann::json r = feint::test::runQuick("fig6_25c");
    INFO(rates(r, "pitch_deg"));
    const auto rate = [&](int pitch) { return pooled(r, "pitch_deg", pitch).rate(); };
    // Level rockets (pitch 0, panel A's point) are clearly the hardest; from 30 degrees up
    // Feint's avatar dodges nearly all, so the steep end can only be no worse than 30-45.
    CHECK(rate(0) > 0.03);
    CHECK(rate(0) > 2.0 * (rate(30) + rate(45)) / 2.0);
    CHECK(rate(0) > 3.0 * (rate(75) + rate(80)) / 2.0);
    CHECK((rate(30) + rate(45)) / 2.0 >= (rate(75) + rate(80)) / 2.0);
}

TEST_CASE("Lab trend 6.25 D: the hit rate falls with launch distance") {
    const nlohmann::json r = feint::test::runQuick("fig6_25d");
    INFO(rates(r, "dist_m"));
    double previous = 2.0;
    for (const int dist : {10, 15, 20, 25}) {
        const double rate = pooled(r, "dist_m", dist).rate();
        CHECK(rate < previous);
        previous = rate;
    }
    CHECK(pooled(r, "dist_m", 5).rate() >= pooled(r, "dist_m", 10).rate());
}

TEST_CASE("Lab, both graphs: from 10 m the exits graph dodges what the thesis' graph cannot") {
    // A rocket from 10 m at 20 m/s arrives in half a second: an avatar that can leave the clip
    // it plays within 0.2 s gets out of the way; one that waits for the clip's end is hit.
    const nlohmann::json thesis = feint::test::runQuick("fig6_25d");
    const nlohmann::json exits = feint::test::runQuick("fig6_25d", 2, "", "exits");
    CHECK(exits["motion_graph"] == "exits");
    INFO("thesis " << rates(thesis, "dist_m") << "\nexits " << rates(exits, "dist_m"));
    const Rate t10 = pooled(thesis, "dist_m", 10);
    const Rate e10 = pooled(exits, "dist_m", 10);
    CHECK(e10.n >= 100);
    CHECK(e10.hi < t10.lo);
}

TEST_CASE("Lab: the response experiment measures reversals and quarter turns on both graphs") {
    for (const std::string graph : {"thesis", "exits"}) {
        const nlohmann::json r = feint::test::runQuick("response", 2, "", graph);
        INFO(graph << ": " << r["rows"].dump());
        for (const auto& row : r["rows"]) {
            CHECK(row["reversal_ms"]["n"].get<int>() >= 3);
            CHECK(row["turn_ms"]["n"].get<int>() >= 3);
            // Nothing answers before it is asked, and nothing waited for the timeout (10 s).
            CHECK(row["reversal_ms"]["max"].get<double>() < 10000.0);
            CHECK(row["turn_ms"]["max"].get<double>() < 10000.0);
            CHECK(row["response_p50_ms"].get<double>() > 0.0);
        }
    }
}

TEST_CASE("Lab: in the crossing groups, with reservations no avatar is ever inside another") {
    for (const std::string name : {"crossing", "crossing_fire"}) {
        const nlohmann::json r = feint::test::runQuick(name);
        INFO(name << ": " << r["rows"].dump());
        REQUIRE(r["rows"].size() == 6);
        for (const auto& row : r["rows"]) {
            const std::string avoidance = row["avoidance"].get<std::string>();
            if (avoidance == "reservations") {
                CHECK(row["overlap_ticks"].get<long long>() == 0);
            } else {
                CHECK(row["overlap_ticks"].get<long long>() > 0);
            }
            if (name == "crossing") {
                // Without fire, they do cross (40 avatars: one walk's end each at least).
                CHECK(row["crossings"].get<long long>() >= 36);
            } else {
                CHECK(row["rockets_launched"].get<long long>() >= 700);  // 40 launchers
            }
        }
    }
}

TEST_CASE("Lab trend 6.27 (a): looking only at the root's children is clearly worst") {
    const nlohmann::json r = feint::test::runQuick("fig6_27a");
    INFO(rates(r, "analysis"));
    const Rate path = pooled(r, "analysis", std::string("best_path"));
    const Rate subtree = pooled(r, "analysis", std::string("best_subtree"));
    const Rate root = pooled(r, "analysis", std::string("root_children"));
    CHECK(root.rate() > path.rate());
    CHECK(root.rate() > subtree.rate());
    // At the slowest rockets the intervals do not even touch.
    const Rate path10 = at(r, "analysis", std::string("best_path"), "speed_mps", 10);
    const Rate root10 = at(r, "analysis", std::string("root_children"), "speed_mps", 10);
    CHECK(root10.lo > path10.hi);
}

TEST_CASE("Lab trend 6.27 (b): depth 3 is close to unlimited depth, depth 1 is worse") {
    const nlohmann::json r = feint::test::runQuick("fig6_27b");
    INFO(rates(r, "max_depth"));
    const Rate unlimited = pooled(r, "max_depth", 0);
    CHECK(std::abs(pooled(r, "max_depth", 3).rate() - unlimited.rate()) <= 0.03);
    // Depth matters where there is time to use it: at 30-40 m/s a rocket arrives within a
    // second, before any clip change, and every depth gives the same rows.
    for (const int speed : {10, 20}) {
        CHECK(at(r, "max_depth", 1, "speed_mps", speed).rate() >
              at(r, "max_depth", 0, "speed_mps", speed).rate() + 0.03);
    }
}

TEST_CASE("Lab trend 6.21: a shooter hits more from near than from far") {
    const nlohmann::json r = feint::test::runQuick("fig6_21");
    INFO(rates(r, "fire_distance_m"));
    Rate near;
    Rate far;
    for (const int d : {5, 10, 15}) {
        const Rate x = pooled(r, "fire_distance_m", d);
        near.hits += x.hits;
        near.n += x.n;
    }
    for (const int d : {30, 35, 40}) {
        const Rate x = pooled(r, "fire_distance_m", d);
        far.hits += x.hits;
        far.n += x.n;
    }
    CHECK(near.rate() > far.rate() + 0.2);
}

TEST_CASE("Lab: the rows do not depend on --jobs") {
    const nlohmann::json one = feint::test::runQuick("fig6_25a", 1, "-jobs");
    const nlohmann::json two = feint::test::runQuick("fig6_25a", 2, "-jobs");
    CHECK(one["jobs"] == 1);
    CHECK(two["jobs"] == 2);
    CHECK(one["rows"] == two["rows"]);
}

TEST_CASE("Lab, scene variants: the warps graph passes where the thesis' graph cannot") {
    // The four scenes moved, mirrored and strewn with crates (ten variants each, the same
    // ones for both graphs). C's gap leaves about 5 cm either side of the body side-on: the
    // thesis' steps of 0.4-0.8 m rarely line up with it once it has moved; warped steps can.
    const nlohmann::json thesis = feint::test::runQuick("scene_variants");
    const nlohmann::json warps = feint::test::runQuick("scene_variants", 2, "", "warps");
    CHECK(warps["motion_graph"] == "warps");
    const auto passed = [](const nlohmann::json& r, const std::string& scene) {
        for (const auto& row : r["rows"]) {
            if (row["scene"] == scene) {
                CHECK(row["runs"] == 10);
                CHECK(row["collisions"] == 0);
                return row["passed_runs"].get<int>();
            }
        }
        FAIL("no row " << scene);
        return 0;
    };
    INFO("thesis " << thesis["rows"].dump() << "\nwarps " << warps["rows"].dump());
    int thesis_total = 0;
    int warps_total = 0;
    for (const std::string scene : {"table_chair", "revolving_door", "narrow_gap", "office_desk"}) {
        thesis_total += passed(thesis, scene);
        warps_total += passed(warps, scene);
    }
    CHECK(warps_total >= thesis_total);
    CHECK(passed(warps, "narrow_gap") > passed(thesis, "narrow_gap"));
    CHECK(passed(warps, "table_chair") == 10);
}

namespace {

// Hit rate of the one row of a strategy at a budget (expansions a second).
Rate strategyAt(const nlohmann::json& result, const std::string& strategy, int nodes_per_s) {
    return at(result, "strategy", strategy, "nodes_per_s", nodes_per_s);
}

// Hit rate pooled over the rows at the given budgets and firing distances.
Rate budgetAndDistance(const nlohmann::json& result, std::initializer_list<int> budgets,
                       std::initializer_list<int> distances) {
    Rate pooled_rate;
    for (const int b : budgets) {
        for (const int d : distances) {
            const Rate x = at(result, "nodes_per_s", b, "fire_distance_m", d);
            pooled_rate.hits += x.hits;
            pooled_rate.n += x.n;
        }
    }
    return pooled_rate;
}

constexpr int kScarceBudgets[] = {1, 2, 3, 6, 12, 24, 60};

}  // namespace

TEST_CASE("Lab trend 6.26, scarce budgets: judged at the leaves, breadth-first is hit most") {
    // Where breadth-first and goal+depth differ (their 95% intervals apart), breadth-first is
    // hit most of the four, and goal+depth no more than the other goal-directed two (within
    // their 95% intervals: the three grow nearly the same trees, and a point is about 150
    // rockets, so a few rockets either way are noise). They differ only while the budget is
    // scarce.
    const nlohmann::json r = feint::test::runQuick("fig6_26_scarce_leaves");
    INFO(r["rows"].dump());
    int differ = 0;
    for (const int b : kScarceBudgets) {
        const Rate depth = strategyAt(r, "goal_depth", b);
        const Rate breadth = strategyAt(r, "breadth_first", b);
        if (breadth.lo <= depth.hi) {
            continue;
        }
        ++differ;
        INFO("at " << b << " expansions a second");
        for (const std::string other : {"goal_only", "goal_depth_aging"}) {
            const Rate o = strategyAt(r, other, b);
            CHECK(breadth.rate() > o.rate());
            CHECK(depth.rate() <= o.hi);
        }
    }
    CHECK(differ >= 2);
    // With budget to spare every order holds the same tree.
    CHECK(strategyAt(r, "breadth_first", 60).rate() == strategyAt(r, "goal_depth", 60).rate());
}

TEST_CASE("Lab trend 6.26, scarce budgets: at the common horizon the strategies tie") {
    // Judged at the common horizon a shallow leaf no longer looks safe, so even at one
    // expansion a second the orders dodge alike: their 95% intervals meet (a point is about
    // 150 rockets of which 8-20 hit, so a point's interval is 8-10 points wide), where at the
    // leaves breadth-first is hit far more, and breadth-first is hit less than it is there.
    const nlohmann::json r = feint::test::runQuick("fig6_26_scarce_common");
    const nlohmann::json leaves = feint::test::runQuick("fig6_26_scarce_leaves");
    INFO(r["rows"].dump());
    for (const int b : kScarceBudgets) {
        const Rate depth = strategyAt(r, "goal_depth", b);
        for (const std::string other : {"goal_only", "goal_depth_aging", "breadth_first"}) {
            const Rate o = strategyAt(r, other, b);
            INFO(other << " at " << b << " expansions a second");
            CHECK(o.lo <= depth.hi);
            CHECK(depth.lo <= o.hi);
        }
        const Rate leaves_depth = strategyAt(leaves, "goal_depth", b);
        const Rate leaves_breadth = strategyAt(leaves, "breadth_first", b);
        if (leaves_breadth.lo > leaves_depth.hi) {
            INFO("breadth-first at " << b << " expansions a second, leaves against common");
            CHECK(strategyAt(r, "breadth_first", b).rate() < leaves_breadth.rate());
        }
    }
}

TEST_CASE("Lab trend 6.21, scarce budgets: more budget lowers the hit rate from 15 m out") {
    // From 15-25 m and more so from 30-40 m, 1-3 expansions a second are hit far more often
    // than 12-60. From 5-10 m a 25 m/s rocket arrives in 0.2-0.4 s, before the clip playing
    // ends: every budget is hit alike (the thesis saw budget help from 5 m on).
    for (const std::string panel : {"fig6_21_scarce_leaves", "fig6_21_scarce_common"}) {
        const nlohmann::json r = feint::test::runQuick(panel);
        INFO(panel << ": " << r["rows"].dump());
        const Rate scarce_mid = budgetAndDistance(r, {1, 2, 3}, {15, 20, 25});
        const Rate ample_mid = budgetAndDistance(r, {12, 24, 60}, {15, 20, 25});
        CHECK(scarce_mid.rate() > ample_mid.rate() + 0.1);
        const Rate scarce_far = budgetAndDistance(r, {1, 2, 3}, {30, 35, 40});
        const Rate ample_far = budgetAndDistance(r, {12, 24, 60}, {30, 35, 40});
        CHECK(scarce_far.rate() > ample_far.rate() + 0.4);
        const Rate scarce_near = budgetAndDistance(r, {1, 2, 3}, {5, 10});
        const Rate ample_near = budgetAndDistance(r, {12, 24, 60}, {5, 10});
        CHECK(std::abs(scarce_near.rate() - ample_near.rate()) <= 0.05);
    }
}

TEST_CASE("Lab, Figure 6.25 D both ways: the thesis' tie-break dodges from near") {
    // From 5 and 10 m every rocket in the air hits every path alike, so a tie decides: the
    // shorter clip (Feint's default) is Stand, and a standing avatar is where each rocket was
    // aimed; the path's avoid rate (the thesis) keeps it moving, and about a third miss.
    const nlohmann::json r = feint::test::runQuick("fig6_25d_ties");
    INFO(r["rows"].dump());
    const std::string tie = "planner.prefer_short_clips_when_dodging";
    for (const int dist : {5, 10}) {
        const Rate shorter = at(r, tie, true, "dist_m", dist);
        const Rate avoid = at(r, tie, false, "dist_m", dist);
        CHECK(shorter.rate() >= 0.95);
        CHECK(avoid.hi < shorter.lo);
        CHECK(avoid.rate() <= 0.85);
    }
}
