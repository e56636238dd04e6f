#include "MocapFixture.h"
#include "TestPaths.h"

#include "motion/BvhError.h"
#include "motion/BvhParser.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <string>
#include <utility>

using namespace feint::motion;

namespace {

// Two joints and an End Site; CRLF in the header, LF in the motion, no leading zero.
const std::string kSmall =
    "HIERARCHY\r\n"
    "ROOT Hips\r\n"
    "{\r\n"
    "\tOFFSET 0 0 0\r\n"
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\r\n"
    "\tJOINT Chest\r\n"
    "\t{\r\n"
    "\t\tOFFSET 0.0 2.5 -0.25\r\n"
    "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\r\n"
    "\t\tEnd Site\r\n"
    "\t\t{\r\n"
    "\t\t\tOFFSET 0 1 0\r\n"
    "\t\t}\r\n"
    "\t}\r\n"
    "}\r\n"
    "MOTION\r\n"
    "Frames: 2\n"
    "Frame Time: .0333333\n"
    "1 2 3 10 20 30 -1 -2 -3\n"
    "4 5 6 .5 -.5 +7 0 0 0\n";

/// The line and message of the BvhError that parsing `text` throws.
std::pair<int, std::string> failure(const std::string& text) {
    try {
        parseBvh(text, "test.bvh");
    } catch (const BvhError& e) {
        return {e.line(), e.what()};
    }
    FAIL("no BvhError for:\n" << text.substr(0, 400));
    return {0, ""};
}

/// kSmall with one substring replaced.
std::string smallWith(const std::string& from, const std::string& to) {
    std::string text = kSmall;
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("BVH: a small file with mixed line ends parses completely", "[motion][bvh]") {
    const BvhFile file = parseBvh(kSmall, "small.bvh");
    REQUIRE(file.joints.size() == 3);
    CHECK(file.joints[0].name == "Hips");
    CHECK(file.joints[0].parent == -1);
    CHECK(file.joints[1].name == "Chest");
    CHECK(file.joints[1].parent == 0);
    CHECK(file.joints[1].offset.y == Approx(2.5));
    CHECK(file.joints[1].offset.z == Approx(-0.25));
    CHECK(file.joints[1].first_channel == 6);
    REQUIRE(file.joints[1].channels.size() == 3);
    CHECK(file.joints[1].channels[1] == BvhChannel::Xrotation);
    CHECK(file.joints[2].end_site);
    CHECK(file.joints[2].name == "Chest/End Site");
    CHECK(file.joints[2].channels.empty());
    CHECK(file.channel_count == 9);
    CHECK(file.frame_count == 2);
    CHECK(file.frame_time_s == Approx(0.0333333));
    REQUIRE(file.values.size() == 18);
    CHECK(file.frame(1)[3] == Approx(0.5));
    CHECK(file.frame(1)[4] == Approx(-0.5));
    CHECK(file.frame(1)[5] == Approx(7.0));
    CHECK(file.first_motion_line == 19);
    CHECK(file.jointIndex("Chest") == 1);
    CHECK(file.jointIndex("chest") == -1);
}

TEST_CASE("BVH: CR-only line ends and a trailing blank line are accepted", "[motion][bvh]") {
    std::string text = kSmall;
    std::string cr;
    for (char c : text) {
        if (c != '\r') {
            cr += c == '\n' ? '\r' : c;
        }
    }
    const BvhFile file = parseBvh(cr + "\r\r", "cr.bvh");
    CHECK(file.frame_count == 2);
    CHECK(file.frame(0)[8] == Approx(-3.0));
}

TEST_CASE("BVH: malformed files give a BvhError with the line at fault", "[motion][bvh]") {
    SECTION("truncated inside the hierarchy") {
        const auto [line, what] = failure(kSmall.substr(0, kSmall.find("End Site")));
        CHECK(line == 10);
        CHECK_THAT(what, Catch::Contains("end of file"));
    }
    SECTION("truncated in the motion") {
        const auto [line, what] = failure(kSmall.substr(0, kSmall.find("4 5 6")));
        CHECK_THAT(what, Catch::Contains("truncated"));
        CHECK(line == 20);
    }
    SECTION("a motion line with too few values") {
        const auto [line, what] = failure(smallWith("4 5 6 .5", "4 5 .5"));
        CHECK(line == 20);
        CHECK_THAT(what, Catch::Contains("frame 1 has 8 values") && Catch::Contains("9 channels"));
    }
    SECTION("a motion line with too many values") {
        const auto [line, what] = failure(smallWith("-1 -2 -3", "-1 -2 -3 4"));
        CHECK(line == 19);
        CHECK_THAT(what, Catch::Contains("10 values"));
    }
    SECTION("text in a number") {
        const auto [line, what] = failure(smallWith("-1 -2 -3", "-1 -2x -3"));
        CHECK(line == 19);
        CHECK_THAT(what, Catch::Contains("'-2x'") && Catch::Contains("joint 'Chest'") &&
                             Catch::Contains("Xrotation"));
    }
    SECTION("text in an OFFSET") {
        const auto [line, what] = failure(smallWith("0.0 2.5", "0.0 two"));
        CHECK(line == 8);
        CHECK_THAT(what, Catch::Contains("OFFSET"));
    }
    SECTION("not finite numbers") {
        CHECK(failure(smallWith("-1 -2 -3", "-1 nan -3")).first == 19);
        CHECK(failure(smallWith("-1 -2 -3", "-1 inf -3")).first == 19);
        CHECK(failure(smallWith("-1 -2 -3", "-1 1e999 -3")).first == 19);
    }
    SECTION("an absurd angle") {
        const auto [line, what] = failure(smallWith("-1 -2 -3", "-1 -2e9 -3"));
        CHECK(line == 19);
        CHECK_THAT(what, Catch::Contains("out of range"));
    }
    SECTION("absurd or missing Frames") {
        CHECK(failure(smallWith("Frames: 2", "Frames: -3")).first == 17);
        CHECK(failure(smallWith("Frames: 2", "Frames: 0")).first == 17);
        CHECK(failure(smallWith("Frames: 2", "Frames: 99999999999")).first == 17);
        CHECK(failure(smallWith("Frames: 2", "Frames: 2.5")).first == 17);
        CHECK(failure(smallWith("Frames: 2", "Frames: 1000000000")).first == 17);
        const auto [line, what] = failure(smallWith("Frames: 2\n", ""));
        CHECK(line == 17);
        CHECK_THAT(what, Catch::Contains("'Frames:'"));
    }
    SECTION("more motion lines than Frames declares") {
        const auto [line, what] = failure(smallWith("Frames: 2", "Frames: 1"));
        CHECK(line == 20);
        CHECK_THAT(what, Catch::Contains("more motion lines"));
    }
    SECTION("absurd or missing Frame Time") {
        CHECK(failure(smallWith(".0333333", "0")).first == 18);
        CHECK(failure(smallWith(".0333333", "-0.01")).first == 18);
        CHECK(failure(smallWith(".0333333", "1e6")).first == 18);
        CHECK(failure(smallWith(".0333333", "fast")).first == 18);
        CHECK(failure(smallWith("Frame Time: .0333333\n", "")).first == 18);
    }
    SECTION("a bad CHANNELS line") {
        CHECK(failure(smallWith("CHANNELS 3 Zrotation", "CHANNELS 9 Zrotation")).first == 9);
        CHECK(failure(smallWith("Zrotation Xrotation Yrotation", "Zrotation Xrotation Wrotation"))
                  .first == 9);
        CHECK(failure(smallWith("Zrotation Xrotation Yrotation", "Zrotation Xrotation Xrotation"))
                  .first == 9);
    }
    SECTION("a duplicate joint name") {
        const auto [line, what] = failure(smallWith("JOINT Chest", "JOINT Hips"));
        CHECK(line == 6);
        CHECK_THAT(what, Catch::Contains("twice"));
    }
    SECTION("an unknown keyword") {
        const auto [line, what] = failure(smallWith("End Site", "Nope Site"));
        CHECK(line == 10);
        CHECK_THAT(what, Catch::Contains("'Nope'"));
    }
    SECTION("no HIERARCHY") {
        CHECK(failure("MOTION\nFrames: 1\n").first == 1);
    }
    SECTION("an empty file") {
        CHECK_THAT(failure("").second, Catch::Contains("end of file"));
    }
}

TEST_CASE("BVH: thousands of nested JOINTs hit the depth cap, not the stack", "[motion][bvh]") {
    std::string text = "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
    constexpr int kDepth = 20000;
    for (int i = 1; i <= kDepth; ++i) {
        text += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 0\n";
    }
    for (int i = 0; i <= kDepth; ++i) {
        text += "}\n";
    }
    text += "MOTION\nFrames: 1\nFrame Time: 0.01\n45\n";
    const auto [line, what] = failure(text);
    CHECK_THAT(what, Catch::Contains("deeper than 64"));
    CHECK(line == 6 + 4 * 64);  // the 65th JOINT keyword
    // With the cap raised, the same file parses (the parser keeps its own stack).
    BvhParserSettings deep;
    deep.max_depth = kDepth;
    deep.max_joints = kDepth + 1;
    const BvhFile file = parseBvh(text, "deep.bvh", deep);
    CHECK(file.joints.size() == kDepth + 1);
    CHECK(file.channel_count == 1);
    CHECK(file.frame(0)[0] == Approx(45.0));
}

TEST_CASE("BVH: the CMU 131_01 file parses as documented", "[motion][bvh][mocap]") {
    if (!feint::motion::test::mocapPresent()) {
        return;
    }
    const std::string path = feint::motion::test::mocapDir() + "/131_01.bvh";
    const BvhFile file = loadBvh(path);
    CHECK(file.frame_count == 994);
    CHECK(file.frame_time_s == Approx(0.0083333));
    CHECK(file.channel_count == 96);
    int joints = 0;
    for (const BvhJoint& j : file.joints) {
        joints += j.end_site ? 0 : 1;
    }
    CHECK(joints == 31);
    CHECK(file.joints[0].name == "Hips");
    CHECK(file.frame(0)[0] == Approx(5.23));
    CHECK(file.frame(993)[0] == Approx(file.values[993 * 96]));
    // The left arm uses another channel order than the rest.
    const int shoulder = file.jointIndex("LeftShoulder");
    REQUIRE(shoulder >= 0);
    CHECK(file.joints[static_cast<std::size_t>(shoulder)].channels[1] == BvhChannel::Xrotation);
}

TEST_CASE("BVH: a missing file is an error naming it", "[motion][bvh]") {
    CHECK_THROWS_WITH(loadBvh("no/such/file.bvh"), Catch::Contains("no/such/file.bvh"));
}
