#include "planner/PriorityTerms.h"
#include "planner/RocketSegments.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

using namespace feint::planner;

TEST_CASE("RocketSegments: the least avoid rate is rocketAvoidRate's, bit for bit (seeded)") {
    std::mt19937 rng(99u);
    std::uniform_real_distribution<float> coord(-30.0f, 30.0f);
    std::uniform_real_distribution<float> near(-3.0f, 3.0f);
    std::uniform_int_distribution<int> count(0, 32);
    int below_one = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        RocketSegments segments;
        std::vector<std::pair<glm::vec3, glm::vec3>> flights;
        const int n = count(rng);
        for (int i = 0; i < n; ++i) {
            const glm::vec3 start{coord(rng), coord(rng) * 0.1f, coord(rng)};
            // Some are points (a rocket that ends where it starts), most pass near the origin.
            const glm::vec3 end = i % 7 == 0 ? start : -start + glm::vec3(near(rng), 0, near(rng));
            flights.emplace_back(start, end);
            segments.add(start, end);
        }
        const glm::vec3 p{near(rng), 1.0f, near(rng)};
        float expected = 1.0f;
        for (const auto& f : flights) {
            expected = std::min(expected, rocketAvoidRate(f.first, f.second, p, 2.0f));
        }
        REQUIRE(segments.minRate(p, 2.0f) == expected);
        below_one += expected < 1.0f ? 1 : 0;
    }
    CHECK(below_one > 1000);
}

TEST_CASE("RocketSegments: empty, or only far flights, gives 1") {
    RocketSegments segments;
    CHECK(segments.minRate({0.0f, 1.0f, 0.0f}, 2.0f) == 1.0f);
    segments.add({100.0f, 1.0f, 0.0f}, {100.0f, 1.0f, 50.0f});
    CHECK(segments.minRate({0.0f, 1.0f, 0.0f}, 2.0f) == 1.0f);
    segments.add({-5.0f, 1.0f, 1.0f}, {5.0f, 1.0f, 1.0f});  // passes 1 m away
    CHECK(segments.minRate({0.0f, 1.0f, 0.0f}, 2.0f) == Approx(0.5f));
    segments.clear();
    CHECK(segments.empty());
    CHECK(segments.minRate({0.0f, 1.0f, 0.0f}, 2.0f) == 1.0f);
}
