// The committed default library (scenarios/motions/default.json) against Figure 6.1 and the
// properties its clips' names promise.

#include "DefaultLibraryFixture.h"
#include "motion/ClipAnalysis.h"
#include "motion/ForwardKinematics.h"
#include "motion/MotionLibraryFile.h"
#include "motion/PlacedPose.h"
#include "motion/synth/MotionSynthesizer.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

using namespace feint::motion;
using feint::motion::test::defaultLibrary;

namespace {

const ClipMeasures& measures(int id) {
    static const std::vector<ClipMeasures> all = [] {
        std::vector<ClipMeasures> out;
        for (const Clip& c : defaultLibrary().clips()) {
            out.push_back(measureClip(c, defaultLibrary().fps(), defaultLibrary().skeleton()));
        }
        return out;
    }();
    return all[static_cast<std::size_t>(id - 1)];
}

// Ground speed (m/s) between two frames of a clip.
double speedBetween(const Clip& clip, int a, int b, float fps) {
    const glm::vec2 d = clip.ground[static_cast<std::size_t>(b)].position -
                        clip.ground[static_cast<std::size_t>(a)].position;
    return glm::length(d) / ((b - a) / static_cast<double>(fps));
}

std::string fileText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

TEST_CASE("Default library: the motion graph of Figure 6.1 at 30 fps") {
    struct Row {
        int id;
        const char* name;
        int frames;
        std::vector<int> next;
    };
    const std::vector<int> st = {1, 6, 7, 13, 15, 19, 20, 21, 22};
    const std::vector<Row> figure = {
        {1, "Stop to Walk", 46, {2, 3, 8, 9, 10}},
        {2, "Walk forward 1", 21, {3, 4}},
        {3, "Walk forward 2", 26, {2, 5, 8, 9, 10}},
        {4, "Walk_forward1 to Stop", 42, st},
        {5, "Walk_forward2 to Stop", 47, st},
        {6, "Turn left in place", 54, st},
        {7, "Turn right in place", 44, st},
        {8, "Walk left 45", 47, {2, 5, 8, 9, 10}},
        {9, "Walk right 45", 50, {2, 5, 8, 9, 10}},
        {10, "Walk to Craw", 57, {11, 12, 14}},
        {11, "Craw forward", 55, {11, 12, 14}},
        {12, "Craw to Walk", 35, {3, 4}},
        {13, "Stand", 20, st},
        {14, "Craw", 30, {11, 12, 14}},
        {15, "Inverse of Walk_forward1 to Stop", 42, {16}},
        {16, "Inverse of Walk_forward1", 21, {17, 18}},
        {17, "Inverse of Walk_forward2", 26, {16}},
        {18, "Inverse of Stop to Walk", 46, st},
        {19, "Walk sideway left", 40, st},
        {20, "Walk sideway right", 40, st},
        {21, "Hand spring back", 60, st},
        {22, "Flip turn 90", 128, st},
        // The knockout clips, not the thesis': added at the end, so every id above stays.
        {23, "Collapse", 45, {24}},
        {24, "Lie", 30, {24}},
    };
    const MotionLibrary& lib = defaultLibrary();
    CHECK(lib.fps() == 30.0f);
    REQUIRE(lib.clips().size() == figure.size());
    for (const Row& row : figure) {
        INFO("clip " << row.id);
        const Clip& c = lib.clip(row.id);
        CHECK(c.id == row.id);
        CHECK(c.name == row.name);
        CHECK(c.frameCount() == row.frames);
        CHECK(c.next == row.next);
        CHECK(c.knockout == (row.id >= 23));
        CHECK(c.preference >= 0.0f);
        CHECK(c.preference <= 1.0f);
    }
    // The inverse clips are their sources backwards.
    CHECK(lib.clip(15).inverse_of == 4);
    CHECK(lib.clip(16).inverse_of == 2);
    CHECK(lib.clip(17).inverse_of == 3);
    CHECK(lib.clip(18).inverse_of == 1);
    // Complex motions are preferred less than walking, the acrobatics least; crawling forward,
    // a plain gait, above getting down to it and up from it (Scene D in
    // server/planner/decisions/002-horizons-idling-reaction-latency.md).
    CHECK(lib.clip(2).preference > lib.clip(19).preference);
    CHECK(lib.clip(2).preference > lib.clip(11).preference);
    CHECK(lib.clip(11).preference > lib.clip(10).preference);
    CHECK(lib.clip(11).preference > lib.clip(12).preference);
    CHECK(lib.clip(19).preference > lib.clip(21).preference);
    CHECK(lib.clip(10).preference > lib.clip(21).preference);
}

TEST_CASE("Default library: the synthesizer regenerates the committed file byte for byte") {
    const MotionLibrary lib = synth::synthesizeMotionLibrary();
    const std::string path =
        (std::filesystem::temp_directory_path() / "feint-default-regenerated.json").string();
    saveMotionLibrary(lib, synth::kSynthSource, path);
    const std::string regenerated = fileText(path);
    std::remove(path.c_str());
    const std::string committed = fileText(test::defaultLibraryPath());
    REQUIRE(!committed.empty());
    CHECK(regenerated.size() == committed.size());
    CHECK(regenerated == committed);
}

TEST_CASE("Default library: the walk cycle is a natural stride at about 1 m/s") {
    const MotionLibrary& lib = defaultLibrary();
    // Played: WF1 then WF2 then WF1 again, each starting at its predecessor's blend window.
    const Placement cycle = lib.successorPlacement(2).compose(lib.successorPlacement(3));
    const double played_s = lib.advanceSeconds(2) + lib.advanceSeconds(3);
    const double played_speed = glm::length(cycle.position) / played_s;
    // Over the clips' own 47 frames (21 + 26).
    const double clip_speed = (measures(2).forward_m + measures(3).forward_m) /
                              (measures(2).duration_s + measures(3).duration_s);
    INFO("played stride " << glm::length(cycle.position) << " m in " << played_s << " s");
    CHECK(played_speed >= 0.8);
    CHECK(played_speed <= 1.1);
    CHECK(clip_speed >= 0.8);
    CHECK(clip_speed <= 1.1);
    // A whole cycle keeps the heading.
    CHECK(std::fabs(cycle.yaw) < 0.01f);
    // The legs and the opposite arms swing: at WF1's first frame (left heel strike) the left
    // foot leads and the right arm is forward.
    const Clip& wf1 = lib.clip(2);
    const PartTransforms fk = forwardKinematics(lib.skeleton(), wf1.frames[0]);
    CHECK(fk[index(BodyPart::FootLeft)].position.z >
          fk[index(BodyPart::FootRight)].position.z + 0.4f);
    CHECK(fk[index(BodyPart::HandRight)].position.z >
          fk[index(BodyPart::HandLeft)].position.z + 0.1f);
}

TEST_CASE("Default library: a stance foot slides no more than 2 cm") {
    const MotionLibrary& lib = defaultLibrary();
    for (int id : {1, 2, 3, 4, 5, 6, 7, 8, 9, 13, 15, 16, 17, 18, 19, 20}) {
        for (const Stance& s : footStances(lib.clip(id), lib.skeleton())) {
            INFO("clip " << id << " " << bodyPartName(s.foot) << " frames " << s.first << ".."
                         << s.last);
            CHECK(s.drift_m <= 0.02f);
        }
    }
}

TEST_CASE("Default library: starting accelerates and stopping decelerates") {
    const MotionLibrary& lib = defaultLibrary();
    const float fps = lib.fps();
    const Clip& start = lib.clip(1);
    CHECK(speedBetween(start, 0, 6, fps) < 0.1);
    CHECK(speedBetween(start, 40, 45, fps) > 0.85);
    for (int id : {4, 5}) {
        INFO("clip " << id);
        const Clip& stop = lib.clip(id);
        const int last = stop.frameCount() - 1;
        CHECK(speedBetween(stop, 0, 3, fps) > 0.85);
        CHECK(speedBetween(stop, last - 6, last, fps) < 0.05);
    }
}

TEST_CASE("Default library: turns in place turn a quarter and stay put") {
    CHECK(measures(6).turn_deg == Approx(90.0).margin(5.0));
    CHECK(measures(7).turn_deg == Approx(-90.0).margin(5.0));
    for (int id : {6, 7}) {
        INFO("clip " << id);
        const Clip& c = defaultLibrary().clip(id);
        for (const Placement& g : c.ground) {
            CHECK(glm::length(g.position) < 0.3f);
        }
    }
}

TEST_CASE("Default library: walk left and right 45 change the heading by 45 degrees") {
    CHECK(measures(8).turn_deg == Approx(45.0).margin(5.0));
    CHECK(measures(9).turn_deg == Approx(-45.0).margin(5.0));
    CHECK(measures(8).lateral_m > 0.2f);
    CHECK(measures(9).lateral_m < -0.2f);
}

TEST_CASE("Default library: side steps travel sideways, the body side-on to the travel") {
    for (int id : {19, 20}) {
        INFO("clip " << id);
        const ClipMeasures& m = measures(id);
        const float dir = id == 19 ? 1.0f : -1.0f;
        CHECK(dir * m.lateral_m > 0.4f);
        CHECK(std::fabs(m.forward_m) < 0.05f);
        CHECK(std::fabs(m.turn_deg) < 2.0f);
        // Front-to-back depth (along the clip's +Z, which the body keeps facing) against the
        // frontal width (along X): what gets the avatar through a gap narrower than its width.
        INFO("depth " << m.max_depth_m << " m, width " << m.min_width_m << " m");
        CHECK(m.max_depth_m < 0.6f * m.min_width_m);
    }
}

TEST_CASE("Default library: crawling stays low, on hands and knees") {
    const MotionLibrary& lib = defaultLibrary();
    CHECK(measures(11).max_height_m < 0.9f);
    CHECK(measures(14).max_height_m < 0.9f);
    CHECK(measures(11).forward_m > 0.3f);
    for (int id : {11, 14}) {
        INFO("clip " << id);
        const Clip& c = lib.clip(id);
        for (std::size_t f = 0; f < c.frames.size(); ++f) {
            const PartBoxes boxes =
                partBoxes(lib.skeleton(), forwardKinematics(lib.skeleton(), c.frames[f]));
            // At least one hand and one shin on the ground (within 4 cm) at every frame; the head
            // low.
            const float hand = std::min(boxes[index(BodyPart::HandLeft)].min.y,
                                        boxes[index(BodyPart::HandRight)].min.y);
            const float shin = std::min(boxes[index(BodyPart::ShinLeft)].min.y,
                                        boxes[index(BodyPart::ShinRight)].min.y);
            INFO("frame " << f);
            CHECK(hand < 0.04f);
            CHECK(shin < 0.04f);
            CHECK(boxes[index(BodyPart::Head)].max.y < 0.9f);
        }
    }
}

TEST_CASE("Default library: the hand spring goes back through a handstand") {
    const MotionLibrary& lib = defaultLibrary();
    const ClipMeasures& m = measures(21);
    CHECK(m.forward_m <= -1.5f);
    CHECK(m.forward_m >= -2.5f);
    bool handstand = false;
    for (const Pose& pose : lib.clip(21).frames) {
        const PartBoxes b = partBoxes(lib.skeleton(), forwardKinematics(lib.skeleton(), pose));
        const float hands =
            std::min(b[index(BodyPart::HandLeft)].min.y, b[index(BodyPart::HandRight)].min.y);
        const float feet =
            std::min(b[index(BodyPart::FootLeft)].min.y, b[index(BodyPart::FootRight)].min.y);
        if (hands < 0.02f && feet > 1.2f && b[index(BodyPart::Head)].center().y < pose.root.y) {
            handstand = true;
        }
    }
    CHECK(handstand);
}

TEST_CASE("Default library: the flip turns 90 degrees in the air") {
    const ClipMeasures& m = measures(22);
    CHECK(m.turn_deg == Approx(90.0).margin(5.0));
    CHECK(m.max_feet_clearance_m > 0.2f);  // both feet off the ground at once
}

TEST_CASE("Default library: the collapse falls from the neutral stance to lie as Lie lies") {
    const MotionLibrary& lib = defaultLibrary();
    const Clip& collapse = lib.clip(23);
    const Clip& lie = lib.clip(24);
    const ClipMeasures& m = measures(23);
    CHECK(m.duration_s >= 1.2);
    CHECK(m.duration_s <= 1.6);
    CHECK(measures(24).duration_s == Approx(1.0).margin(0.05));
    // It starts in the neutral stance (every standing clip's first frame), so it blends from
    // standing, and ends lying: nothing higher than 0.35 m, the head on the floor.
    const auto boxes = [&](const Pose& pose) {
        return partBoxes(lib.skeleton(), forwardKinematics(lib.skeleton(), pose));
    };
    CHECK(largestPartStep(boxes(collapse.frames.front()), boxes(lib.clip(13).frames.front())) <
          0.005f);
    const PartBoxes lying = boxes(collapse.frames.back());
    for (const Aabb& b : lying) {
        CHECK(b.max.y < 0.35f);
    }
    CHECK(lying[index(BodyPart::Head)].min.y < 0.02f);
    // It goes on into Lie seamlessly: Lie, placed where the collapse puts its successor, is
    // the collapse's last frames, held.
    const Placement at = lib.successorPlacement(23);
    for (int k = 0; k < lib.blendFrames(); ++k) {
        const Pose& end = collapse.frames[static_cast<std::size_t>(lib.advanceFrames(23) + k)];
        CHECK(largestPartStep(boxes(end), boxes(placePose(at, lie.frames[k]))) < 1e-4f);
    }
    // Lie loops in place, every frame the same.
    CHECK(glm::length(lib.successorPlacement(24).position) < 1e-5f);
    CHECK(std::fabs(lib.successorPlacement(24).yaw) < 1e-5f);
    for (const Pose& pose : lie.frames) {
        CHECK(largestPartStep(boxes(pose), boxes(lie.frames.front())) < 1e-5f);
    }
    // Nothing goes through the floor, in any frame of either: no box lower than 1 cm.
    for (int id : {23, 24}) {
        INFO("clip " << id);
        for (const PartBoxes& frame : clipBoxes(lib.clip(id), lib.skeleton())) {
            for (const Aabb& b : frame) {
                CHECK(b.min.y >= -0.01f);
            }
        }
    }
}

TEST_CASE("Default library: standing idles with slight motion") {
    const Clip& c = defaultLibrary().clip(13);
    const ClipMeasures& m = measures(13);
    CHECK(m.max_part_step_m > 0.001f);
    CHECK(m.max_part_step_m < 0.02f);
    for (const Placement& g : c.ground) {
        CHECK(glm::length(g.position) < 0.03f);
        CHECK(std::fabs(g.yaw) < 0.02f);
    }
}

TEST_CASE("Default library: standing and walking frames stand on the ground") {
    const MotionLibrary& lib = defaultLibrary();
    for (const Clip& c : lib.clips()) {
        INFO("clip " << c.id);
        const ClipMeasures& m = measures(c.id);
        // Nothing ever sinks into the ground.
        CHECK(m.min_height_m >= -0.01f);
    }
    for (int id : {1, 2, 3, 4, 5, 6, 7, 8, 9, 13, 15, 16, 17, 18, 19, 20}) {
        INFO("clip " << id);
        for (const PartBoxes& boxes : clipBoxes(lib.clip(id), lib.skeleton())) {
            const float lowest = std::min(boxes[index(BodyPart::FootLeft)].min.y,
                                          boxes[index(BodyPart::FootRight)].min.y);
            CHECK(std::fabs(lowest) <= 0.01f);
        }
    }
}
