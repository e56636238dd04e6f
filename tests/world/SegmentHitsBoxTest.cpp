#include "world/SegmentHitsBox.h"

#include <catch2/catch.hpp>

using feint::motion::Aabb;
using feint::world::segmentHitsBox;

namespace {
const Aabb kUnit{{0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f}};
}

TEST_CASE("segmentHitsBox: entry fraction of a segment crossing the box") {
    const auto f = segmentHitsBox({-1.0f, 0.5f, 0.5f}, {3.0f, 0.5f, 0.5f}, kUnit);
    REQUIRE(f);
    CHECK(*f == Approx(0.25f));
    // Travelling the other way enters at the far face.
    const auto g = segmentHitsBox({3.0f, 0.5f, 0.5f}, {-1.0f, 0.5f, 0.5f}, kUnit);
    REQUIRE(g);
    CHECK(*g == Approx(0.5f));
}

TEST_CASE("segmentHitsBox: a segment that stops short or passes by misses") {
    CHECK_FALSE(segmentHitsBox({-1.0f, 0.5f, 0.5f}, {-0.1f, 0.5f, 0.5f}, kUnit));
    CHECK_FALSE(segmentHitsBox({-1.0f, 1.5f, 0.5f}, {3.0f, 1.5f, 0.5f}, kUnit));
    // Diagonal that passes beside a corner.
    CHECK_FALSE(segmentHitsBox({-1.0f, 0.5f, 1.2f}, {0.2f, 0.5f, 2.4f}, kUnit));
}

TEST_CASE("segmentHitsBox: parallel rays hit only inside the slab") {
    // Parallel to the x slabs (no x motion), inside them: hits.
    const auto in = segmentHitsBox({0.5f, -1.0f, 0.5f}, {0.5f, 2.0f, 0.5f}, kUnit);
    REQUIRE(in);
    CHECK(*in == Approx(1.0f / 3.0f));
    // Parallel, outside the x slab: never.
    CHECK_FALSE(segmentHitsBox({1.5f, -1.0f, 0.5f}, {1.5f, 2.0f, 0.5f}, kUnit));
    CHECK_FALSE(segmentHitsBox({-0.01f, -1.0f, 0.5f}, {-0.01f, 2.0f, 0.5f}, kUnit));
}

TEST_CASE("segmentHitsBox: a start inside the box hits at 0") {
    const auto f = segmentHitsBox({0.5f, 0.5f, 0.5f}, {5.0f, 5.0f, 5.0f}, kUnit);
    REQUIRE(f);
    CHECK(*f == 0.0f);
    // A zero-length segment: inside hits, outside misses.
    CHECK(segmentHitsBox({0.2f, 0.2f, 0.2f}, {0.2f, 0.2f, 0.2f}, kUnit));
    CHECK_FALSE(segmentHitsBox({2.0f, 0.2f, 0.2f}, {2.0f, 0.2f, 0.2f}, kUnit));
}

TEST_CASE("segmentHitsBox: grazing contacts count") {
    // Sliding along the top face.
    const auto face = segmentHitsBox({-1.0f, 1.0f, 0.5f}, {2.0f, 1.0f, 0.5f}, kUnit);
    REQUIRE(face);
    CHECK(*face == Approx(1.0f / 3.0f));
    // Along an edge.
    CHECK(segmentHitsBox({-1.0f, 1.0f, 1.0f}, {2.0f, 1.0f, 1.0f}, kUnit));
    // Touching a corner diagonally: x and z reach the corner (1, 1) at the same fraction.
    const auto corner = segmentHitsBox({2.0f, 0.5f, 0.0f}, {0.0f, 0.5f, 2.0f}, kUnit);
    REQUIRE(corner);
    CHECK(*corner == Approx(0.5f));
    // Ending exactly on a face.
    const auto end = segmentHitsBox({-1.0f, 0.5f, 0.5f}, {0.0f, 0.5f, 0.5f}, kUnit);
    REQUIRE(end);
    CHECK(*end == Approx(1.0f));
}
