#include "motion/ClipAnalysis.h"
#include "motion/PlacedPose.h"

#include <catch2/catch.hpp>

using namespace feint::motion;

namespace {

// Three frames of the rest pose (whose soles touch the ground, head top at 1.75 m), moving
// 0.1 m forward a frame.
Clip slide() {
    Clip c;
    c.id = 1;
    c.name = "slide";
    for (int k = 0; k < 3; ++k) {
        Pose p;
        p.root = {0.0f, Skeleton::standard().standing_root_height, 0.1f * k};
        c.frames.push_back(p);
    }
    return c;
}

}  // namespace

TEST_CASE("ClipAnalysis: a rest pose sliding forward") {
    const Clip c = slide();
    const ClipMeasures m = measureClip(c, 30.0f, Skeleton::standard());
    CHECK(m.duration_s == Approx(0.1));
    CHECK(m.forward_m == Approx(0.2f));
    CHECK(m.lateral_m == Approx(0.0f).margin(1e-6));
    CHECK(m.turn_deg == Approx(0.0f).margin(1e-4));
    CHECK(m.max_height_m == Approx(1.75f));
    CHECK(m.min_height_m == Approx(0.0f).margin(1e-5));
    CHECK(m.max_part_step_m == Approx(0.1f));
    CHECK(m.max_feet_clearance_m == Approx(0.0f).margin(1e-5));
    // Rest pose: chest (0.11 m behind the joint) to toes (0.17 m ahead); arms at the sides.
    CHECK(m.max_depth_m == Approx(0.28f).margin(1e-4));
    CHECK(m.min_width_m == Approx(0.50f).margin(1e-4));
    // Both feet are down the whole time and slide 0.2 m.
    const std::vector<Stance> stances = footStances(c, Skeleton::standard());
    REQUIRE(stances.size() == 2);
    for (const Stance& s : stances) {
        CHECK(s.first == 0);
        CHECK(s.last == 2);
        CHECK(s.drift_m == Approx(0.2f));
    }
}

TEST_CASE("ClipAnalysis: a hop and a turn") {
    Clip c = slide();
    c.frames[1].root.y += 0.05f;                         // both feet 5 cm up
    c.frames[2].rotations[0] = yawRotation(0.5235988f);  // 30 degrees to the left
    const ClipMeasures m = measureClip(c, 30.0f, Skeleton::standard());
    CHECK(m.turn_deg == Approx(30.0f).epsilon(1e-4));
    CHECK(m.max_feet_clearance_m == Approx(0.05f).epsilon(1e-4));
    CHECK(m.max_height_m == Approx(1.80f));
    const std::vector<Stance> stances = footStances(c, Skeleton::standard());
    // Each foot: down at frame 0, up at 1, down again at 2.
    REQUIRE(stances.size() == 4);
    for (const Stance& s : stances) {
        CHECK(s.first == s.last);
        CHECK(s.drift_m == 0.0f);
    }
}
