#include "planner/RocketIndex.h"

#include "world/SegmentHitsBox.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace feint::planner;

namespace {

/// Whether a flight crosses the ground rectangle, as MotionTree's reach test asks (a box as tall
/// as the sky).
bool crosses(const RocketThreat& r, const glm::vec2& lo, const glm::vec2& hi) {
    const feint::motion::Aabb box{{lo.x, -1e6f, lo.y}, {hi.x, 1e6f, hi.y}};
    return feint::world::segmentHitsBox(r.origin, r.positionAt(r.end_time_s), box).has_value();
}

std::vector<RocketThreat> randomSky(std::mt19937& rng, int count, float spread_m) {
    std::uniform_real_distribution<float> where(-spread_m, spread_m);
    std::uniform_int_distribution<int> yaw_step(0, 17);
    std::uniform_real_distribution<float> flight(0.0f, 3.0f);
    std::vector<RocketThreat> rockets;
    for (int i = 0; i < count; ++i) {
        RocketThreat r;
        r.id = static_cast<std::uint32_t>(1000 + 7 * i);
        r.origin = {where(rng), 1.2f, where(rng)};
        // Figure 6.23's directions (multiples of 20 degrees), and now and then an axis-aligned
        // or vertical one (the grid's edge cases).
        const float yaw = static_cast<float>(yaw_step(rng)) * 20.0f * 3.14159265f / 180.0f;
        r.velocity = {20.0f * std::sin(yaw), 0.0f, 20.0f * std::cos(yaw)};
        if (i % 11 == 0) {
            r.velocity = {0.0f, 0.0f, 20.0f};
        } else if (i % 13 == 0) {
            r.velocity = {0.0f, -20.0f, 0.0f};
        }
        r.launch_time_s = 1.0;
        r.end_time_s = 1.0 + flight(rng);
        rockets.push_back(r);
    }
    return rockets;
}

}  // namespace

TEST_CASE(
    "RocketIndex: near() finds every flight that crosses a rectangle, in order, each once "
    "(seeded)") {
    std::mt19937 rng(17u);
    const std::vector<RocketThreat> rockets = randomSky(rng, 600, 80.0f);
    const RocketIndex index(rockets);
    std::uniform_real_distribution<float> where(-120.0f, 120.0f);
    std::uniform_real_distribution<float> size(0.0f, 12.0f);
    std::vector<std::uint32_t> found;
    std::size_t crossing_total = 0;
    std::size_t found_total = 0;
    for (int q = 0; q < 2000; ++q) {
        const glm::vec2 lo{where(rng), where(rng)};
        const glm::vec2 hi = lo + glm::vec2(size(rng), size(rng));
        index.near(lo, hi, found);
        CHECK(std::is_sorted(found.begin(), found.end()));
        CHECK(std::adjacent_find(found.begin(), found.end()) == found.end());
        for (std::uint32_t i = 0; i < rockets.size(); ++i) {
            if (crosses(rockets[i], lo, hi)) {
                ++crossing_total;
                CHECK(std::binary_search(found.begin(), found.end(), i));
            }
        }
        found_total += found.size();
    }
    CHECK(crossing_total > 1000);  // the queries meet flights often
    // A grid, not a list: a rectangle a few metres across gets a small part of the sky.
    CHECK(found_total < 2000 * rockets.size() / 10);
}

TEST_CASE(
    "RocketIndex: appendNearFrom() finds every flight since an id that crosses a rectangle "
    "(seeded)") {
    std::mt19937 rng(23u);
    const std::vector<RocketThreat> rockets = randomSky(rng, 400, 80.0f);
    const RocketIndex index(rockets);
    std::uniform_real_distribution<float> where(-120.0f, 120.0f);
    std::uniform_real_distribution<float> size(0.0f, 12.0f);
    std::uniform_int_distribution<std::uint32_t> since(0u, index.endId());
    std::vector<std::uint32_t> found;
    std::size_t crossing_total = 0;
    std::size_t found_total = 0;
    std::size_t later_total = 0;
    for (int q = 0; q < 1000; ++q) {
        const glm::vec2 lo{where(rng), where(rng)};
        const glm::vec2 hi = lo + glm::vec2(size(rng), size(rng));
        const std::uint32_t from = since(rng);
        found.assign(1, 12345u);  // appended after what is there
        index.appendNearFrom(from, lo, hi, found);
        REQUIRE(!found.empty());
        CHECK(found.front() == 12345u);
        found.erase(found.begin());
        for (std::size_t k = 0; k < found.size(); ++k) {
            CHECK(rockets[found[k]].id >= from);
            if (k > 0) {
                CHECK(rockets[found[k - 1]].id < rockets[found[k]].id);
            }
        }
        for (std::uint32_t i = 0; i < rockets.size(); ++i) {
            later_total += rockets[i].id >= from ? 1 : 0;
            if (rockets[i].id >= from && crosses(rockets[i], lo, hi)) {
                ++crossing_total;
                CHECK(std::find(found.begin(), found.end(), i) != found.end());
            }
        }
        found_total += found.size();
    }
    CHECK(crossing_total > 300);
    // The flights' bounds leave out most of those launched since.
    CHECK(found_total < later_total / 4);
}

TEST_CASE("RocketIndex: a rectangle past the sky, or an empty sky, finds nothing") {
    std::mt19937 rng(3u);
    const RocketIndex index(randomSky(rng, 50, 20.0f));
    std::vector<std::uint32_t> found{42u};
    index.near({500.0f, 500.0f}, {510.0f, 510.0f}, found);
    CHECK(found.empty());
    index.near({-510.0f, -510.0f}, {-500.0f, -500.0f}, found);
    CHECK(found.empty());
    const RocketIndex empty({});
    empty.near({-1.0f, -1.0f}, {1.0f, 1.0f}, found);
    CHECK(found.empty());
    CHECK_FALSE(empty.contains(0u));
}

TEST_CASE("RocketIndex: a sky kilometres wide gets larger cells and still finds every crossing") {
    std::mt19937 rng(9u);
    std::vector<RocketThreat> rockets = randomSky(rng, 200, 10.0f);
    RocketThreat far;
    far.id = 5u;
    far.origin = {40000.0f, 1.0f, -40000.0f};
    far.velocity = {-20000.0f, 0.0f, 20000.0f};
    far.launch_time_s = 0.0;
    far.end_time_s = 2.0;  // crosses the whole sky, through the crowd's corner of it
    rockets.push_back(far);
    const RocketIndex index(rockets);
    std::vector<std::uint32_t> found;
    std::uniform_real_distribution<float> where(-30.0f, 30.0f);
    for (int q = 0; q < 500; ++q) {
        const glm::vec2 lo{where(rng), where(rng)};
        const glm::vec2 hi = lo + glm::vec2(4.0f);
        index.near(lo, hi, found);
        for (std::uint32_t i = 0; i < rockets.size(); ++i) {
            if (crosses(rockets[i], lo, hi)) {
                CHECK(std::binary_search(found.begin(), found.end(), i));
            }
        }
    }
}

TEST_CASE("RocketIndex: contains() knows the ids it holds") {
    std::mt19937 rng(1u);
    const std::vector<RocketThreat> rockets = randomSky(rng, 100, 30.0f);
    const RocketIndex index(rockets);
    for (const RocketThreat& r : rockets) {
        CHECK(index.contains(r.id));
        CHECK_FALSE(index.contains(r.id + 1));  // ids step by 7
    }
    CHECK(index.rockets().size() == rockets.size());
}
