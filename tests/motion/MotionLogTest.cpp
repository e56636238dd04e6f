// Motion logs: written and read back as they were, and bad lines refused by line and field.

#include "DefaultLibraryFixture.h"
#include "motion/MotionLog.h"
#include "motion/SegmentPlayback.h"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>

using namespace feint::motion;
using feint::motion::test::defaultLibrary;

namespace {

/// A log of two avatars of the thesis' graph: a walk, and a stand.
MotionLog sampleLog() {
    const MotionLibrary& lib = defaultLibrary();
    MotionLog log;
    log.graph.kind = MotionGraphKind::Thesis;
    log.pieces = static_cast<int>(lib.clips().size());
    LoggedAvatar walker{"scene_a", 0, {{13, 0.0, Placement{{1.0f, 2.0f}, 0.5f}}}, {}};
    for (int clip : {1, 2, 3, 5}) {
        walker.segments.push_back(followingSegment(lib, walker.segments.back(), clip));
    }
    log.avatars.push_back(walker);
    log.avatars.push_back({"scene_a", 1, {{13, 0.25, Placement{{-3.0f, 0.0f}, -1.0f}}}, {}});
    return log;
}

std::string written(const MotionLog& log) {
    std::ostringstream out;
    writeMotionLog(out, log);
    return out.str();
}

/// Reads and checks a log's text; the error's message, or "" when it is accepted.
std::string refusal(const std::string& text) {
    std::istringstream in(text);
    try {
        const MotionLog log = readMotionLog(in, "log.jsonl");
        checkMotionLog(log, defaultLibrary(), "log.jsonl");
        return "";
    } catch (const MotionLogError& e) {
        return e.what();
    }
}

std::string header() {
    return written(MotionLog{{MotionGraphKind::Thesis, 6, 0.12f}, 24, {}});
}

}  // namespace

TEST_CASE("Motion log: what is written reads back the same, line by line") {
    const MotionLog log = sampleLog();
    std::istringstream in(written(log));
    const MotionLog back = readMotionLog(in, "log.jsonl");
    checkMotionLog(back, defaultLibrary(), "log.jsonl");
    CHECK(back.graph.kind == MotionGraphKind::Thesis);
    CHECK(back.pieces == 24);
    REQUIRE(back.avatars.size() == 2);
    REQUIRE(back.avatars[0].segments.size() == 5);
    CHECK(back.avatars[0].lines == std::vector<int>{2, 3, 4, 5, 6});
    CHECK(back.avatars[1].run == "scene_a");
    CHECK(back.avatars[1].avatar == 1);
    for (std::size_t i = 0; i < 5; ++i) {
        const MotionSegment& a = log.avatars[0].segments[i];
        const MotionSegment& b = back.avatars[0].segments[i];
        CHECK(b.clip == a.clip);
        CHECK(b.start_time_s == a.start_time_s);
        CHECK(b.placement.position.x == a.placement.position.x);
        CHECK(b.placement.position.y == a.placement.position.y);
        CHECK(b.placement.yaw == a.placement.yaw);
    }
}

TEST_CASE("Motion log: bad lines are refused, naming the line and the field") {
    const std::string h = header();
    const std::string seg = R"({"run":"r","avatar":0,"clip":13,"t":0,"x":0,"z":0,"yaw":0})";
    CHECK(refusal(h + seg + "\n") == "");
    CHECK(refusal("") == "log.jsonl:1: no header line");
    CHECK(refusal("[1]\n") == "log.jsonl:1: not a JSON object");
    CHECK(refusal(R"({"format":"other"})"
                  "\n") == "log.jsonl:1: 'format' must be \"feint-motion-log\"");
    CHECK(refusal(R"({"format":"feint-motion-log","version":2})"
                  "\n") == "log.jsonl:1: 'version' must be in 1..1");
    CHECK(refusal(h + "{\n") == "log.jsonl:2: not a JSON object");
    CHECK(refusal(h + R"({"run":"","avatar":0,"clip":13,"t":0,"x":0,"z":0,"yaw":0})") ==
          "log.jsonl:2: 'run' must be a non-empty string");
    CHECK(refusal(h + R"({"run":"r","avatar":0,"clip":25,"t":0,"x":0,"z":0,"yaw":0})") ==
          "log.jsonl:2: 'clip' must be in 1..24");
    CHECK(refusal(h + R"({"run":"r","avatar":0,"clip":13,"t":"0","x":0,"z":0,"yaw":0})") ==
          "log.jsonl:2: 't' must be a number");
    CHECK(refusal(h + R"({"run":"r","avatar":-1,"clip":13,"t":0,"x":0,"z":0,"yaw":0})") ==
          "log.jsonl:2: 'avatar' must be in 0..1073741824");
    // Out of time order, a clip that cannot follow, and one not where its predecessor ends.
    CHECK(refusal(h + seg + "\n" + seg + "\n") ==
          "log.jsonl:3: 't' must be later than avatar 0's segment before");
    const std::string stand_then = h + seg + "\n" + R"({"run":"r","avatar":0,"clip":)";
    const std::string t = std::to_string(defaultLibrary().advanceSeconds(13));
    CHECK(refusal(stand_then + "2,\"t\":" + t + R"(,"x":0,"z":0,"yaw":0})") ==
          "log.jsonl:3: 'clip' 2 cannot follow clip 13");
    CHECK(refusal(stand_then + "13,\"t\":" + t + R"(,"x":0.5,"z":0,"yaw":0})") ==
          "log.jsonl:3: 'x', 'z' and 'yaw' must be where the segment before ends");
    CHECK(refusal(stand_then + "13,\"t\":" + t + R"(,"x":0,"z":0,"yaw":0})") == "");
    // A log of another graph than the library's.
    CHECK(refusal(written(MotionLog{{MotionGraphKind::Exits, 6, 0.12f}, 289, {}})) ==
          "log.jsonl:1: 'pieces' is 289 but the motion graph has 24");
}
