#include "sim/DitherWatch.h"

#include "motion/MotionLibraryFile.h"

#include "TestPaths.h"

#include <catch2/catch.hpp>

#include <string>

using namespace feint;

namespace {

const motion::MotionLibrary& library() {
    static const motion::MotionLibrary lib =
        motion::loadMotionLibrary(std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json");
    return lib;
}

constexpr int kSidewayLeft = 19;
constexpr int kSidewayRight = 20;
constexpr int kTurnLeft = 6;
constexpr int kTurnRight = 7;
constexpr int kWalk1 = 2;
constexpr int kWalk2 = 3;

}  // namespace

TEST_CASE("DitherWatch: opposite clips are read off their motion") {
    const sim::DitherWatch watch(library());
    CHECK(watch.opposite(kSidewayLeft, kSidewayRight));
    CHECK(watch.opposite(kTurnLeft, kTurnRight));
    CHECK(watch.opposite(8, 9));                  // walk left 45, walk right 45
    CHECK_FALSE(watch.opposite(kWalk1, kWalk2));  // the walking cycle goes one way
    CHECK_FALSE(watch.opposite(kSidewayLeft, kSidewayLeft));
    CHECK_FALSE(watch.opposite(kSidewayLeft, 999));
}

TEST_CASE("DitherWatch: a loop is four alternations over 3 s, reported once") {
    sim::DitherWatch watch(library());
    CHECK_FALSE(watch.started(kSidewayLeft, 0.0));
    CHECK_FALSE(watch.started(kSidewayRight, 1.0));
    CHECK_FALSE(watch.started(kSidewayLeft, 2.0));
    const auto loop = watch.started(kSidewayRight, 3.0);
    REQUIRE(loop);
    CHECK(((loop->first == kSidewayLeft && loop->second == kSidewayRight) ||
           (loop->first == kSidewayRight && loop->second == kSidewayLeft)));
    CHECK_FALSE(watch.started(kSidewayLeft, 4.0));  // the same loop goes on: reported already
    // Walking on breaks it; a new loop is reported again.
    CHECK_FALSE(watch.started(kWalk1, 5.0));
    for (int k = 0; k < 3; ++k) {
        CHECK_FALSE(watch.started(k % 2 == 0 ? kTurnLeft : kTurnRight, 6.0 + k));
    }
    CHECK(watch.started(kTurnRight, 9.0));
}

TEST_CASE("DitherWatch: quick alternations under 3 s, walking, or a new command are no loop") {
    sim::DitherWatch watch(library());
    for (int k = 0; k < 4; ++k) {
        CHECK_FALSE(watch.started(k % 2 == 0 ? kSidewayLeft : kSidewayRight, 0.5 * k));
    }
    sim::DitherWatch walking(library());
    for (int k = 0; k < 8; ++k) {
        CHECK_FALSE(walking.started(k % 2 == 0 ? kWalk1 : kWalk2, 1.0 * k));
    }
    sim::DitherWatch told(library());
    CHECK_FALSE(told.started(kSidewayLeft, 0.0));
    CHECK_FALSE(told.started(kSidewayRight, 1.0));
    told.commandChanged();
    CHECK_FALSE(told.started(kSidewayLeft, 2.0));
    CHECK_FALSE(told.started(kSidewayRight, 3.0));
}
