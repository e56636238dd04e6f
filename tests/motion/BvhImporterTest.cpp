#include "MocapFixture.h"
#include "TestPaths.h"

#include "motion/BvhError.h"
#include "motion/BvhForwardKinematics.h"
#include "motion/BvhImporter.h"
#include "motion/BvhParser.h"
#include "motion/BvhRetargeter.h"
#include "motion/BvhSkeletonMap.h"
#include "motion/ForwardKinematics.h"
#include "motion/PlacedPose.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>

using namespace feint::motion;

namespace {

const std::string kMocap = feint::motion::test::mocapDir();
const std::string kCmuMap = std::string(FEINT_SCENARIOS_DIR) + "/motions/bvh-maps/cmu-3dsmax.json";

/// A root that walks +Z by 1 unit per frame at 120 fps and turns its chest about X by 1
/// degree per frame; 9 frames.
std::string walkingRoot() {
    std::string text =
        "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n"
        " CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
        " JOINT Chest\n {\n  OFFSET 0 2 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
        "  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\n"
        "MOTION\nFrames: 9\nFrame Time: 0.0083333333\n";
    for (int f = 0; f < 9; ++f) {
        text += "0 10 " + std::to_string(f) + " 0 0 0 0 0 " + std::to_string(f) + "\n";
    }
    return text;
}

/// A map driving the pelvis from Hips and everything else from Chest, 0.5 m per unit.
BvhSkeletonMap simpleMap() {
    BvhSkeletonMap map;
    map.name = "simple";
    map.units_to_metres = 0.5;
    for (BodyPart part : kAllBodyParts) {
        map.parts[index(part)].joint = part == BodyPart::Pelvis ? "Hips" : "Chest";
    }
    return map;
}

bool finite(const Pose& pose) {
    bool ok =
        std::isfinite(pose.root.x) && std::isfinite(pose.root.y) && std::isfinite(pose.root.z);
    for (const glm::quat& q : pose.rotations) {
        ok = ok && std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) &&
             std::isfinite(q.z);
    }
    return ok;
}

MotionLibrary twoClipLibrary(int frames) {
    std::vector<Clip> clips(2);
    for (int i = 0; i < 2; ++i) {
        clips[static_cast<std::size_t>(i)].id = i + 1;
        clips[static_cast<std::size_t>(i)].name = i == 0 ? "Walk" : "Inverse of Walk";
        clips[static_cast<std::size_t>(i)].next = {1, 2};
        clips[static_cast<std::size_t>(i)].preference = 0.5f;
        clips[static_cast<std::size_t>(i)].frames.resize(static_cast<std::size_t>(frames));
    }
    clips[1].inverse_of = 1;
    return MotionLibrary(30.0f, 2, std::move(clips));
}

}  // namespace

TEST_CASE("BVH import: resampling to 30 fps and units to metres", "[motion][bvh]") {
    const BvhFile file = parseBvh(walkingRoot(), "walk.bvh");
    const BvhImport result = importBvh(file, simpleMap(), {}, "walk.bvh");
    // 8 source frames at 120 fps span 1/15 s: 3 frames at 30 fps (0, 4, 8).
    REQUIRE(result.frames.size() == 3);
    CHECK(result.root_scale == Approx(0.5));
    CHECK(result.frames[0].root.z == Approx(0.0).margin(1e-6));
    CHECK(result.frames[1].root.z == Approx(4 * 0.5).margin(1e-4));
    CHECK(result.frames[2].root.z == Approx(8 * 0.5).margin(1e-4));
    CHECK(result.frames[2].root.y == Approx(10 * 0.5));
    // The chest turned 4 degrees about X relative to the pelvis per result frame.
    const float angle = glm::angle(result.frames[1].rotations[index(BodyPart::Abdomen)]);
    CHECK(angle == Approx(glm::radians(4.0f)).margin(1e-4));
    CHECK(result.last_time_s == Approx(8 * 0.0083333333));

    SECTION("a units override") {
        BvhImportSettings settings;
        settings.units_to_metres = 2.0;
        const BvhImport scaled = importBvh(file, simpleMap(), settings, "walk.bvh");
        CHECK(scaled.frames[2].root.z == Approx(16.0).margin(1e-4));
    }
    SECTION("stretching three source frames onto five") {
        BvhImportSettings settings;
        settings.first_frame = 2;
        settings.last_frame = 6;
        settings.frame_count = 5;
        settings.stretch = true;
        const BvhImport stretched = importBvh(file, simpleMap(), settings, "walk.bvh");
        REQUIRE(stretched.frames.size() == 5);
        CHECK(stretched.speed == Approx(0.25));
        CHECK(stretched.frames[4].root.z == Approx(2.0).margin(1e-4));
        CHECK(stretched.frames[1].root.z == Approx(0.5).margin(1e-4));
    }
    SECTION("a frame count that does not fit the range is an error") {
        BvhImportSettings settings;
        settings.first_frame = 0;
        settings.last_frame = 8;
        settings.frame_count = 4;
        CHECK_THROWS_WITH(importBvh(file, simpleMap(), settings, "walk.bvh"),
                          Catch::Contains("give 3 frames") && Catch::Contains("needs 4"));
        settings.last_frame = -1;
        CHECK_THROWS_WITH(importBvh(file, simpleMap(), settings, "walk.bvh"),
                          Catch::Contains("4 frames at 30"));
        settings.frame_count = 3;
        CHECK(importBvh(file, simpleMap(), settings, "walk.bvh").frames.size() == 3);
    }
    SECTION("a range outside the file is an error") {
        BvhImportSettings settings;
        settings.first_frame = 9;
        CHECK_THROWS_AS(importBvh(file, simpleMap(), settings, "walk.bvh"), BvhError);
        settings.first_frame = 4;
        settings.last_frame = 3;
        CHECK_THROWS_AS(importBvh(file, simpleMap(), settings, "walk.bvh"), BvhError);
        settings.last_frame = 9;
        CHECK_THROWS_AS(importBvh(file, simpleMap(), settings, "walk.bvh"), BvhError);
    }
}

TEST_CASE("BVH import: a map joint missing from the file is named", "[motion][bvh]") {
    const BvhFile file = parseBvh(walkingRoot(), "walk.bvh");
    BvhSkeletonMap map = simpleMap();
    map.parts[index(BodyPart::ShinLeft)].joint = "LeftKnee";
    CHECK_THROWS_WITH(BvhRetargeter(file, map, "walk.bvh"),
                      Catch::Contains("part 'shin_left'") && Catch::Contains("'LeftKnee'"));
    map = simpleMap();
    map.parts[index(BodyPart::Chest)].tip = "Hips";
    CHECK_THROWS_WITH(BvhRetargeter(file, map, "walk.bvh"), Catch::Contains("not below"));
    map = simpleMap();
    map.parts[index(BodyPart::Chest)].tip = "Chest/End Site";
    CHECK_NOTHROW(BvhRetargeter(file, map, "walk.bvh"));
}

TEST_CASE("BVH map: the shipped CMU map loads, bad maps are refused", "[motion][bvh]") {
    const BvhSkeletonMap map = loadBvhSkeletonMap(kCmuMap);
    CHECK(map.name == "cmu-3dsmax");
    CHECK(map.units_to_metres == Approx(0.056444));
    CHECK(map.parts[index(BodyPart::ThighLeft)].joint == "LeftHip");
    CHECK(map.parts[index(BodyPart::ThighLeft)].tip == "LeftKnee");
    CHECK(map.parts[index(BodyPart::FootRight)].tip.empty());

    nlohmann::json doc = nlohmann::json::parse(std::ifstream(kCmuMap));
    SECTION("a part left out") {
        doc["parts"].erase("shin_left");
        CHECK_THROWS_WITH(parseBvhSkeletonMap(doc, "m.json"),
                          Catch::Contains("m.json") && Catch::Contains("shin_left"));
    }
    SECTION("a unit that is not positive") {
        doc["units_to_metres"] = 0;
        CHECK_THROWS_WITH(parseBvhSkeletonMap(doc, "m.json"), Catch::Contains("units_to_metres"));
    }
    SECTION("an unknown part") {
        doc["parts"]["tail"] = {{"joint", "Tail"}};
        CHECK_THROWS_WITH(parseBvhSkeletonMap(doc, "m.json"), Catch::Contains("tail"));
    }
    SECTION("a tip equal to its joint") {
        doc["parts"]["head"]["tip"] = "Head";
        CHECK_THROWS_WITH(parseBvhSkeletonMap(doc, "m.json"),
                          Catch::Contains("part 'head', field 'tip'"));
    }
    SECTION("not JSON") {
        CHECK_THROWS_WITH(loadBvhSkeletonMap(std::string(FEINT_SOURCE_DIR) + "/CMakeLists.txt"),
                          Catch::Contains("not valid JSON"));
    }
}

TEST_CASE("BVH import: replacing a clip of a library", "[motion][bvh]") {
    const MotionLibrary library = twoClipLibrary(3);
    const BvhFile file = parseBvh(walkingRoot(), "walk.bvh");
    BvhImportSettings settings;
    settings.frame_count = library.clip(1).frameCount();
    const BvhImport result = importBvh(file, simpleMap(), settings, "walk.bvh");
    const MotionLibrary replaced = replaceClipFrames(library, 1, result.frames);
    CHECK(replaced.clip(1).name == "Walk");
    CHECK(replaced.clip(1).next == std::vector<int>{1, 2});
    CHECK(replaced.clip(1).frames[2].root.z == Approx(4.0).margin(1e-4));
    // The inverse clip follows: played backwards, it walks towards -Z from its frame 0.
    CHECK(replaced.clip(2).frames[2].root.z == Approx(-4.0).margin(1e-4));
    CHECK_THROWS_WITH(replaceClipFrames(library, 2, result.frames), Catch::Contains("inverse"));
    CHECK_THROWS_WITH(replaceClipFrames(library, 3, result.frames), Catch::Contains("no such"));
    std::vector<Pose> short_frames(result.frames.begin(), result.frames.begin() + 2);
    CHECK_THROWS_WITH(replaceClipFrames(library, 1, short_frames),
                      Catch::Contains("declares 3 frames"));
}

TEST_CASE("BVH import: the scaled 131_01 file's root path is the unscaled one in metres",
          "[motion][bvh][mocap]") {
    if (!feint::motion::test::mocapPresent()) {
        return;
    }
    const BvhFile unscaled = loadBvh(kMocap + "/131_01.bvh");
    const BvhFile scaled = loadBvh(kMocap + "/scaled_131_01.bvh");
    REQUIRE(unscaled.frame_count == 994);
    REQUIRE(scaled.frame_count == 995);
    double worst = 0.0;
    for (int f = 0; f < 994; ++f) {
        const glm::dvec3 a = bvhFramePose(unscaled, f).positions[0] * 0.056444;
        const glm::dvec3 b = bvhFramePose(scaled, f).positions[0];
        worst = std::max(worst, glm::length(a - b));
    }
    CHECK(worst < 1e-4);
    // Imported with a unit of 1 (metres), the scaled file gives the same clip as the original.
    const BvhSkeletonMap map = loadBvhSkeletonMap(kCmuMap);
    BvhImportSettings metres;
    metres.units_to_metres = 1.0;
    metres.last_frame = 993;
    const BvhImport a = importBvh(unscaled, map, {}, "131_01");
    const BvhImport b = importBvh(scaled, map, metres, "scaled_131_01");
    REQUIRE(a.frames.size() == b.frames.size());
    double root_gap = 0.0;
    for (std::size_t f = 0; f < a.frames.size(); ++f) {
        root_gap = std::max(root_gap,
                            static_cast<double>(glm::length(a.frames[f].root - b.frames[f].root)));
    }
    CHECK(root_gap < 2e-3);
}

TEST_CASE("BVH import: the 131_01 walk on our figure", "[motion][bvh][mocap]") {
    if (!feint::motion::test::mocapPresent()) {
        return;
    }
    const BvhFile file = loadBvh(kMocap + "/131_01.bvh");
    const BvhSkeletonMap map = loadBvhSkeletonMap(kCmuMap);
    const BvhImport result = importBvh(file, map, {}, "131_01");

    // 994 frames at 120 fps span 8.275 s: 249 frames at 30 fps (about 994 / 4).
    CHECK(result.frames.size() == 249);
    bool all_finite = true;
    float lowest_root = 1e9f;
    float highest_root = -1e9f;
    for (const Pose& pose : result.frames) {
        all_finite = all_finite && finite(pose);
        lowest_root = std::min(lowest_root, pose.root.y);
        highest_root = std::max(highest_root, pose.root.y);
    }
    CHECK(all_finite);
    // The clip starts at the origin facing +Z and walks forward. The take (start, walk,
    // stop; the actor crouches and turns round in the middle) moves the root 2.6 m over the
    // ground in 8.3 s: forward must lie in [1.5, 4] m, the same ground distance as the file's.
    const Pose& last = result.frames.back();
    const float forward = last.root.z;
    const float sideways = std::fabs(last.root.x);
    INFO("forward " << forward << " m, sideways " << sideways << " m");
    CHECK(forward > 1.5f);
    CHECK(forward < 4.0f);
    CHECK(sideways < 0.5f * forward);
    const double* first_values = file.frame(0);
    const double* last_values = file.frame(992);  // result frame 248 = source 992.004
    const double file_ground_m =
        std::hypot(last_values[0] - first_values[0], last_values[2] - first_values[2]) * 0.056444;
    CHECK(std::hypot(last.root.x, last.root.z) == Approx(file_ground_m).margin(0.01));
    // Heights are the file's, in metres: standing 0.954 m at frame 0, crouching to 0.5 m.
    CHECK(result.frames[0].root.y == Approx(first_values[1] * 0.056444).margin(1e-4));
    CHECK(lowest_root > 0.45f);
    CHECK(highest_root < 1.05f);
    // Standing at frame 0, our figure's lowest foot box touches the ground (within 4 cm).
    const PartBoxes boxes =
        partBoxes(Skeleton::standard(), forwardKinematics(Skeleton::standard(), result.frames[0]));
    const float sole =
        std::min(boxes[index(BodyPart::FootLeft)].min.y, boxes[index(BodyPart::FootRight)].min.y);
    INFO("sole at " << sole << " m");
    CHECK(std::fabs(sole) < 0.04f);

    // Retargeting: each mapped bone of ours points where the captured bone points.
    const BvhRetargeter retargeter(file, map, "131_01");
    const Skeleton& skeleton = Skeleton::standard();
    struct Bone {
        BodyPart part, child;
        const char* joint;
        const char* tip;
    };
    const Bone bones[] = {
        {BodyPart::ThighLeft, BodyPart::ShinLeft, "LeftHip", "LeftKnee"},
        {BodyPart::ShinRight, BodyPart::FootRight, "RightKnee", "RightAnkle"},
        {BodyPart::UpperArmLeft, BodyPart::ForearmLeft, "LeftShoulder", "LeftElbow"},
        {BodyPart::ForearmRight, BodyPart::HandRight, "RightElbow", "RightWrist"},
        {BodyPart::Abdomen, BodyPart::Chest, "lowerback", "Chest"},
    };
    double worst_angle = 0.0;
    for (int f : {0, 300, 600, 993}) {
        const PartTransforms ours = forwardKinematics(skeleton, retargeter.pose(f));
        const BvhGlobalPose theirs = bvhFramePose(file, f);
        for (const Bone& bone : bones) {
            const glm::dvec3 a = glm::normalize(
                glm::dvec3(ours[index(bone.child)].position - ours[index(bone.part)].position));
            const glm::dvec3 b = glm::normalize(
                theirs.positions[static_cast<std::size_t>(file.jointIndex(bone.tip))] -
                theirs.positions[static_cast<std::size_t>(file.jointIndex(bone.joint))]);
            worst_angle = std::max(worst_angle, std::acos(std::min(1.0, glm::dot(a, b))));
        }
        // The pelvis and the feet keep the captured orientation.
        const glm::quat pelvis = ours[index(BodyPart::Pelvis)].rotation;
        const glm::dquat hips = theirs.rotations[0];
        CHECK(std::fabs(glm::dot(glm::dquat(pelvis), hips)) == Approx(1.0).margin(1e-5));
    }
    CHECK(worst_angle < 1e-3);
}

TEST_CASE("BVH import: scaling the root to our figure", "[motion][bvh][mocap]") {
    if (!feint::motion::test::mocapPresent()) {
        return;
    }
    const BvhFile file = loadBvh(kMocap + "/131_01.bvh");
    const BvhSkeletonMap map = loadBvhSkeletonMap(kCmuMap);
    const BvhRetargeter plain(file, map, "131_01");
    const BvhRetargeter figure(file, map, "131_01", 0.0, true);
    CHECK(plain.rootScale() == Approx(0.056444));
    // Their thigh + shin: |(2.49329, -6.85026, 0)| + |(2.36770, -6.50520, 0)| units; ours 0.84 m.
    const double theirs = std::hypot(2.49329, 6.85026) + std::hypot(2.36770, 6.50520);
    CHECK(figure.rootScale() == Approx(0.84 / theirs));
}
