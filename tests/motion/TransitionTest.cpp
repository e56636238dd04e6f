// Every transition Figure 6.1 allows, played through SegmentPlayback as the server plays it.

#include "DefaultLibraryFixture.h"
#include "motion/ClipAnalysis.h"
#include "motion/ForwardKinematics.h"
#include "motion/PlacedPose.h"
#include "motion/SegmentPlayback.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

using namespace feint::motion;
using feint::motion::test::defaultLibrary;

namespace {

PartBoxes boxesOf(const MotionLibrary& lib, const Pose& pose) {
    return partBoxes(lib.skeleton(), forwardKinematics(lib.skeleton(), pose));
}

float largestStepInside(const MotionLibrary& lib, int id) {
    return measureClip(lib.clip(id), lib.fps(), lib.skeleton()).max_part_step_m;
}

// The one transition of the thesis' graph whose clips meet at different gait phases: Stop to
// Walk ends at the left heel strike, Walk forward 2 starts at the right one.
bool phaseMismatch(int from, int to) {
    return from == 1 && to == 3;
}

}  // namespace

TEST_CASE("Transitions: clips meet in the same pose at every allowed transition") {
    const MotionLibrary& lib = defaultLibrary();
    const int n = lib.blendFrames();
    for (const Clip& a : lib.clips()) {
        for (int b_id : a.next) {
            if (phaseMismatch(a.id, b_id)) {
                continue;
            }
            const Clip& b = lib.clip(b_id);
            const Placement at = lib.successorPlacement(a.id);
            for (int k = 0; k < n; ++k) {
                const PartBoxes end =
                    boxesOf(lib, a.frames[static_cast<std::size_t>(a.frameCount() - n + k)]);
                const PartBoxes start =
                    boxesOf(lib, placePose(at, b.frames[static_cast<std::size_t>(k)]));
                INFO(a.id << " -> " << b_id << ", window frame " << k);
                CHECK(largestPartStep(end, start) < 0.01f);
            }
        }
    }
}

TEST_CASE("Transitions: the standing group starts and ends in one neutral stance") {
    const MotionLibrary& lib = defaultLibrary();
    const Pose& neutral = lib.clip(13).frames.front();
    const PartBoxes reference = boxesOf(lib, neutral);
    auto local = [&](const Clip& c, int f) {
        return unplacePose(c.ground[static_cast<std::size_t>(f)],
                           c.frames[static_cast<std::size_t>(f)]);
    };
    for (int id : test::kStartsStanding) {
        INFO("clip " << id << " starts");
        CHECK(largestPartStep(boxesOf(lib, local(lib.clip(id), 0)), reference) < 0.005f);
    }
    for (int id : test::kEndsStanding) {
        const Clip& c = lib.clip(id);
        INFO("clip " << id << " ends");
        CHECK(largestPartStep(boxesOf(lib, local(c, c.frameCount() - 1)), reference) < 0.005f);
    }
}

// The bounds, between consecutive output frames (1/30 s), for every box centre:
// - at every allowed transition, at most 0.20 m (6 m/s, about a swinging foot's top speed);
// - at every transition whose clips meet at the same gait phase (all but 1 -> 3), at most 1.5
//   times the most any box centre moves between two frames inside the two clips involved,
//   and 0.1 mm for rounding (Lie, still, loops into itself).
// Measured with the committed library: 0.18 m at 1 -> 3 (the feet swap over the 4 blend
// frames), and at every other transition no more than the clips' own motion.
TEST_CASE("Transitions: no body part jumps at any allowed transition") {
    const MotionLibrary& lib = defaultLibrary();
    const int n = lib.blendFrames();
    const double dt = 1.0 / lib.fps();
    float worst_ratio = 0.0f;
    for (const Clip& a : lib.clips()) {
        for (int b_id : a.next) {
            const MotionSegment first{a.id, 0.0, {{0.5f, -1.0f}, 0.3f}};
            const MotionSegment second = followingSegment(lib, first, b_id);
            const float bound =
                1.5f * std::max(largestStepInside(lib, a.id), largestStepInside(lib, b_id)) + 1e-4f;
            float largest = 0.0f;
            PartBoxes before{};
            // From a few frames before the window to a few after it.
            const int from = a.frameCount() - n - 3;
            const int to = a.frameCount() + 3;
            for (int f = from; f <= to; ++f) {
                const double t = f * dt;
                const Pose pose = t < second.start_time_s ? segmentPose(lib, first, nullptr, t)
                                                          : segmentPose(lib, second, &first, t);
                const PartBoxes boxes = boxesOf(lib, pose);
                if (f > from) {
                    largest = std::max(largest, largestPartStep(before, boxes));
                }
                before = boxes;
            }
            INFO(a.id << " -> " << b_id << ": largest step " << largest << " m, bound " << bound);
            CHECK(largest <= 0.20f);
            if (!phaseMismatch(a.id, b_id)) {
                CHECK(largest <= bound);
                worst_ratio = std::max(worst_ratio, largest / bound);
            }
        }
    }
    // For the record (the assertions are above).
    WARN("worst step / relative bound over the phase-consistent transitions: " << worst_ratio);
}
