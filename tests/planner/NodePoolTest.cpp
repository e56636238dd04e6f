#include "planner/NodePool.h"

#include <catch2/catch.hpp>

#include <random>
#include <vector>

using namespace feint::planner;

TEST_CASE("NodePool: fixed capacity, full is reported, reused slots get a new generation") {
    NodePool pool(3);
    const NodeIndex a = pool.allocate();
    const NodeIndex b = pool.allocate();
    const NodeIndex c = pool.allocate();
    CHECK(pool.allocate() == kNoNode);
    CHECK(pool.used() == 3);
    const std::uint16_t generation = pool[b].generation;
    pool.release(b);
    CHECK(pool.available() == 1);
    const NodeIndex again = pool.allocate();
    CHECK(again == b);
    CHECK(pool[again].generation != generation);
    CHECK(a != c);
}

TEST_CASE("NodePool: slots are touched only when first handed out, under a movable limit") {
    NodePool pool(1000);
    CHECK(pool.highWater() == 0);
    std::vector<NodeIndex> held;
    for (int i = 0; i < 10; ++i) {
        held.push_back(pool.allocate());
    }
    CHECK(pool.highWater() == 10);
    // A released slot serves before the high-water mark moves.
    pool.release(held[3]);
    CHECK(pool.allocate() == held[3]);
    CHECK(pool.highWater() == 10);
    // The limit bounds the nodes in use, not the capacity; a lower one refuses, and nodes in
    // use beyond it stay.
    pool.setLimit(12);
    CHECK(pool.available() == 2);
    CHECK(pool.allocate() != kNoNode);
    CHECK(pool.allocate() != kNoNode);
    CHECK(pool.allocate() == kNoNode);
    pool.setLimit(5);
    CHECK(pool.used() == 12);
    CHECK(pool.available() == 0);
    CHECK(pool.allocate() == kNoNode);
    pool.setLimit(5000);
    CHECK(pool.limit() == 1000);  // clamped to the capacity
    CHECK(pool.highWater() == 12);
}

TEST_CASE("NodePool: slots come in the order of a free list threaded through the nodes (seeded)") {
    // The order a tree's nodes get their slots in decides nothing of what it plans, but the
    // same order keeps a run's memory layout what it was: last freed first, and after clear,
    // the lowest index first.
    std::mt19937 rng(7);
    NodePool pool(64);
    std::vector<NodeIndex> reference_free;  // a model of the old linked free list
    for (NodeIndex i = 63; i >= 0; --i) {
        reference_free.push_back(i);
    }
    std::vector<NodeIndex> held;
    for (int step = 0; step < 2000; ++step) {
        if (!held.empty() && (rng() % 3 == 0 || held.size() == 64)) {
            const std::size_t k = rng() % held.size();
            pool.release(held[k]);
            reference_free.push_back(held[k]);
            held.erase(held.begin() + static_cast<std::ptrdiff_t>(k));
        } else {
            const NodeIndex got = pool.allocate();
            REQUIRE(got == reference_free.back());
            reference_free.pop_back();
            held.push_back(got);
        }
    }
    pool.clear();
    CHECK(pool.allocate() == 0);
    CHECK(pool.allocate() == 1);
}
