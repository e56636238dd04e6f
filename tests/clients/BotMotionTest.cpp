#include "TestPaths.h"

#include "bot/AvatarMirror.h"
#include "bot/RandomRocketModel.h"
#include "bot/SceneObstacles.h"
#include "motion/ForwardKinematics.h"
#include "motion/MotionLibraryFile.h"
#include "motion/SegmentPlayback.h"

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <fstream>

using namespace feint;
using namespace feint::bot;

namespace {

const motion::MotionLibrary& library() {
    static const motion::MotionLibrary lib =
        motion::loadMotionLibrary(std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json");
    return lib;
}

protocol::SegmentEvent seg(protocol::AvatarId a, int clip, int dt_ms, float x, float z, float yaw) {
    protocol::SegmentEvent e;
    e.avatar = a;
    e.clip = clip;
    e.start_offset_ms = dt_ms;
    e.start = {{x, z}, yaw};
    return e;
}

}  // namespace

TEST_CASE("AvatarMirror: poses from the segment stream equal segmentPose on the same segments") {
    const motion::MotionLibrary& lib = library();
    protocol::Keyframe k;
    k.time_ms = 1000;
    k.avatars.push_back({3, 100.0f, std::nullopt});
    k.segments.push_back(seg(3, 13, -200, 1.0f, 2.0f, 0.5f));
    AvatarMirror m;
    m.applyKeyframe(k);
    const motion::MotionSegment first = toMotionSegment(k.segments[0], k.time_ms);
    const motion::MotionSegment next = motion::followingSegment(lib, first, 1);
    protocol::Events ev;
    ev.time_ms = 1100;
    ev.segments.push_back(
        seg(3, next.clip, static_cast<int>(std::llround(next.start_time_s * 1000.0)) - 1100,
            next.placement.position.x, next.placement.position.y, next.placement.yaw));
    m.applyEvents(ev);
    CHECK(m.avatars() == std::vector<protocol::AvatarId>{3});
    CHECK_FALSE(m.poseAt(lib, 3, 0.7));  // before the first segment
    for (double t : {0.9, next.start_time_s + 0.01, next.start_time_s + 0.5}) {
        const bool in_next = t >= next.start_time_s;
        const motion::Pose want = in_next ? motion::segmentPose(lib, next, &first, t)
                                          : motion::segmentPose(lib, first, nullptr, t);
        const auto got = m.poseAt(lib, 3, t);
        REQUIRE(got);
        CHECK(glm::distance(got->root, want.root) < 1e-3f);
    }
    // A segment that starts no later than a queued one replaces it (a re-plan).
    protocol::Events replan;
    replan.time_ms = 1100;
    replan.segments.push_back(seg(3, 13, 50, 5.0f, 5.0f, 0.0f));
    m.applyEvents(replan);
    CHECK(*m.lastSegmentStart(3) == Approx(1.15));
    protocol::Events gone;
    gone.time_ms = 1200;
    gone.removed.push_back(3);
    m.applyEvents(gone);
    CHECK_FALSE(m.has(3));
}

TEST_CASE(
    "RandomRocketModel: launch dist away, flying back at the aim point, yaw in 20-degree steps") {
    RandomRocketModel model({0.0, 30.0, 20.0, 7u});
    CHECK(model.flightSeconds() == Approx(1.5));
    const glm::vec3 target{1.0f, 1.3f, -2.0f};
    for (int i = 0; i < 50; ++i) {
        const RocketShot s = model.draw(target);
        CHECK(glm::distance(s.origin_m, target) == Approx(30.0f).epsilon(1e-4));
        CHECK(std::fmod(s.yaw_deg, 20.0) == Approx(0.0).margin(1e-9));
        CHECK(s.yaw_deg < 360.0);
        const glm::vec3 dir{std::cos(s.pitch_rad) * std::sin(s.yaw_rad), std::sin(s.pitch_rad),
                            std::cos(s.pitch_rad) * std::cos(s.yaw_rad)};
        const glm::vec3 arrive = s.origin_m + dir * 30.0f;
        CHECK(glm::distance(arrive, target) < 1e-3f);
    }
    // Same seed, same draws.
    RandomRocketModel a({std::nullopt, 10.0, 20.0, 3u});
    RandomRocketModel b({std::nullopt, 10.0, 20.0, 3u});
    for (int i = 0; i < 10; ++i) {
        const RocketShot x = a.draw(target);
        const RocketShot y = b.draw(target);
        CHECK(x.yaw_deg == y.yaw_deg);
        CHECK(x.pitch_deg == y.pitch_deg);
        CHECK(x.origin_m.y >= target.y);  // folded above the horizon
    }
}

TEST_CASE("SceneObstacles: static boxes of a scene file, part boxes overlapping them") {
    std::ifstream in(std::string(FEINT_SCENARIOS_DIR) + "/scenes/arena.json");
    const nlohmann::json doc = nlohmann::json::parse(in);
    const SceneObstacles scene = SceneObstacles::fromJson(doc, "arena.json");
    CHECK_FALSE(scene.boxes().empty());
    CHECK(scene.movingObjects() == 1);  // the sliding crate
    const motion::MotionLibrary& lib = library();
    const motion::Pose standing =
        motion::segmentPose(lib, {13, 0.0, {{4.6f, 4.6f}, 0.0f}}, nullptr, 0.0);
    const motion::PartBoxes inside =
        motion::partBoxes(lib.skeleton(), motion::forwardKinematics(lib.skeleton(), standing));
    CHECK(scene.firstOverlap(inside) >= 0);  // standing in crate_1
    const motion::Pose clear =
        motion::segmentPose(lib, {13, 0.0, {{0.0f, 0.0f}, 0.0f}}, nullptr, 0.0);
    CHECK(scene.firstOverlap(motion::partBoxes(
              lib.skeleton(), motion::forwardKinematics(lib.skeleton(), clear))) == -1);
    nlohmann::json bad = doc;
    bad["objects"][0]["boxes"][0]["max"][1] = -1.0;
    CHECK_THROWS_WITH(SceneObstacles::fromJson(bad, "bad.json"),
                      Catch::Contains("bad.json") && Catch::Contains("crate_1") &&
                          Catch::Contains("/objects/0/boxes/0/max/1"));
    nlohmann::json wrong = doc;
    wrong.erase("bounds");
    CHECK_THROWS_WITH(SceneObstacles::fromJson(wrong, "wrong.json"), Catch::Contains("wrong.json"));
}
