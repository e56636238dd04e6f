#include "DefaultLibraryFixture.h"
#include "TinyLibrary.h"
#include "motion/PlacedPose.h"
#include "motion/SegmentPlayback.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace feint::motion;

TEST_CASE("SegmentPlayback: the next segment starts at the blend window, where the last stands") {
    const MotionLibrary lib = test::tinyLibrary();
    const MotionSegment first{1, 2.0, {{1.0f, 0.0f}, 0.0f}};
    const MotionSegment next = followingSegment(lib, first, 2);
    CHECK(next.clip == 2);
    CHECK(next.start_time_s == Approx(2.0 + 3.0 / 30.0));
    CHECK(next.placement.position.x == Approx(1.0f));
    CHECK(next.placement.position.y == Approx(0.3f));
    CHECK(next.placement.yaw == Approx(0.0f).margin(1e-6));
}

TEST_CASE("SegmentPlayback: cross-fades linearly over the first n frames") {
    const MotionLibrary lib = test::tinyLibrary();
    const MotionSegment prev{1, 0.0, {}};
    const MotionSegment cur = followingSegment(lib, prev, 2);
    const double t0 = cur.start_time_s;
    const double frame = 1.0 / 30.0;
    // f = 0: the previous clip alone, at its frame 3.
    Pose p = segmentPose(lib, cur, &prev, t0);
    CHECK(p.root.y == Approx(0.98f));
    CHECK(p.root.z == Approx(0.3f));
    // f = 0.5: weight 0.25 of the current; both sampled at fractional frames.
    p = segmentPose(lib, cur, &prev, t0 + 0.5 * frame);
    CHECK(p.root.y == Approx(0.75 * 0.985 + 0.25 * 0.90).epsilon(1e-4));
    CHECK(p.root.z == Approx(0.75 * 0.35 + 0.25 * 0.40).epsilon(1e-4));
    // f = 1: half and half (the previous clip at its last frame).
    p = segmentPose(lib, cur, &prev, t0 + frame);
    CHECK(p.root.y == Approx(0.5 * 0.99 + 0.5 * 0.90).epsilon(1e-4));
    CHECK(p.root.z == Approx(0.5 * 0.4 + 0.5 * 0.5).epsilon(1e-4));
    // f = n: the current clip alone.
    p = segmentPose(lib, cur, &prev, t0 + 2.0 * frame);
    CHECK(p.root.y == Approx(0.90f));
    CHECK(p.root.z == Approx(0.3f + 0.4f));
    // Before the current segment starts, the previous plays alone.
    p = segmentPose(lib, cur, &prev, 1.0 * frame);
    CHECK(p.root.z == Approx(0.1f));
    // Without a previous segment, no blend; past the end the last frame holds.
    p = segmentPose(lib, cur, nullptr, t0);
    CHECK(p.root.z == Approx(0.3f));
    p = segmentPose(lib, cur, nullptr, t0 + 100.0);
    CHECK(p.root.z == Approx(0.3f + 0.8f));
}

TEST_CASE("SegmentPlayback: placement turns and moves the clip") {
    const MotionLibrary lib = test::tinyLibrary();
    const float quarter = 1.5707963f;
    const MotionSegment seg{2, 0.0, {{2.0f, 3.0f}, quarter}};
    // Facing +X after a quarter turn left: 0.2 m forward per frame goes along +X.
    const Pose p = segmentPose(lib, seg, nullptr, 1.0 / 30.0);
    CHECK(p.root.x == Approx(2.2f));
    CHECK(p.root.z == Approx(3.0f).margin(1e-5));
    CHECK(p.root.y == Approx(0.90f));
}

TEST_CASE("SegmentPlayback: a blend that would reach below the ground is lifted onto it") {
    // The thesis' 1 -> 3 (Stop to Walk into Walk forward 2) starts on the other foot: its blend
    // swings the legs through the vertical, 7.6 cm below the ground where the clips never go.
    const MotionLibrary& lib = feint::motion::test::defaultLibrary();
    const MotionSegment first{1, 0.0, {}};
    const MotionSegment second = followingSegment(lib, first, 3);
    const double frame = 1.0 / lib.fps();
    float deepest_blend = 0.0f;  // of the poses blended as they are
    float lowest = 1.0f;         // of the poses played
    for (double t = second.start_time_s; t < second.start_time_s + lib.blendFrames() * frame;
         t += 0.25 * frame) {
        const Pose played = segmentPose(lib, second, &first, t);
        const double f = (t - second.start_time_s) * lib.fps();
        const Pose plain =
            blendPoses(segmentPose(lib, first, nullptr, t), segmentPose(lib, second, nullptr, t),
                       static_cast<float>(f / lib.blendFrames()));
        deepest_blend = std::min(deepest_blend, lowestPoint(lib.skeleton(), plain));
        lowest = std::min(lowest, lowestPoint(lib.skeleton(), played));
        // Lifted, and only lifted: the root keeps its ground path.
        CHECK(played.root.x == Approx(plain.root.x).margin(1e-6));
        CHECK(played.root.z == Approx(plain.root.z).margin(1e-6));
        CHECK(played.root.y >= plain.root.y - 1e-6f);
    }
    CHECK(deepest_blend < -0.05f);
    CHECK(lowest == Approx(0.0f).margin(0.005));  // the clips themselves reach 0.2 cm below
}
