#include "planner/Frontier.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

using namespace feint::planner;

TEST_CASE("Frontier: entries leave by priority, then oldest first, pushed or built (seeded)") {
    std::mt19937 rng(5u);
    // Few distinct priorities, so that ties are common.
    std::uniform_int_distribution<int> level(0, 6);
    for (int round = 0; round < 50; ++round) {
        Frontier frontier;
        std::vector<FrontierEntry> all;
        std::uint32_t sequence = 0;
        const bool build = round % 2 == 0;
        for (int i = 0; i < 200 + round * 10; ++i) {
            const FrontierEntry e{0.25f * static_cast<float>(level(rng)), sequence++,
                                  static_cast<NodeIndex>(i), 0};
            all.push_back(e);
            if (build) {
                frontier.append(e);
            } else {
                frontier.push(e);
            }
        }
        if (build) {
            frontier.build();
        }
        std::sort(all.begin(), all.end(), &Frontier::before);
        for (const FrontierEntry& expected : all) {
            REQUIRE_FALSE(frontier.empty());
            CHECK(frontier.top().sequence == expected.sequence);
            frontier.pop();
        }
        CHECK(frontier.empty());
    }
}
