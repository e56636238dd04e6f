// The synthesizer's contact anchoring: what touches the ground stays where it touched it, and
// a figure in the air keeps the ground motion it left with.

#include "DefaultLibraryFixture.h"
#include "motion/MotionQuality.h"
#include "motion/synth/ContactAnchor.h"

#include <catch2/catch.hpp>

#include <vector>

using namespace feint::motion;
using feint::motion::test::defaultLibrary;

namespace {

constexpr int kStand = 13;
constexpr float kContactM = 0.025f;

/// `count` frames of a pose whose keyed root moves `step` a frame, lifted 30 cm from frame
/// `lift_from` on.
std::vector<Pose> keyedFrames(const Pose& pose, int count, const glm::vec3& step, int lift_from) {
    std::vector<Pose> frames;
    for (int f = 0; f < count; ++f) {
        Pose p = pose;
        p.root += step * static_cast<float>(f);
        if (f >= lift_from) {
            p.root.y += 0.3f;
        }
        frames.push_back(p);
    }
    return frames;
}

}  // namespace

TEST_CASE("Contact anchor: a standing figure carried by its keys stays where its feet are") {
    const MotionLibrary& lib = defaultLibrary();
    const Pose still = lib.clip(kStand).frames.front();
    // Keyed 0.67 m/s along the ground.
    std::vector<Pose> frames = keyedFrames(still, 30, {-0.01f, 0.0f, 0.02f}, 30);
    const QualityMeasures before = framesQuality(lib, frames);
    CHECK(before.skating_ratio > 0.9);  // as keyed, the feet slide all along
    synth::anchorContacts(frames, lib.skeleton(), kContactM);
    for (const Pose& p : frames) {
        CHECK(p.root.x == Approx(still.root.x).margin(1e-5));
        CHECK(p.root.z == Approx(still.root.z).margin(1e-5));
        CHECK(p.root.y == still.root.y);  // heights are the keys'
    }
    const QualityMeasures after = framesQuality(lib, frames);
    CHECK(after.mann_skating_cm < 1e-3);
    CHECK(after.skating_ratio == 0.0);
}

TEST_CASE("Contact anchor: in the air the figure keeps the ground motion it left with") {
    const MotionLibrary& lib = defaultLibrary();
    const Pose still = lib.clip(kStand).frames.front();
    // On the ground for 4 frames, then 30 cm up; the keys move the root 5 cm a frame all along.
    std::vector<Pose> frames = keyedFrames(still, 12, {0.0f, 0.0f, 0.05f}, 4);
    synth::anchorContacts(frames, lib.skeleton(), kContactM);
    // Held on the ground (no motion to leave with), so it stays over the same spot in the air.
    for (const Pose& p : frames) {
        CHECK(p.root.z == Approx(still.root.z).margin(1e-5));
    }
    CHECK(frames.back().root.y == Approx(still.root.y + 0.3f));
}
