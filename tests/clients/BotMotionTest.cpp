#include "TestPaths.h"

#include "bot/AvatarMirror.h"
#include "bot/RandomRocketModel.h"
#include "bot/SceneObstacles.h"
#include "core/RandomRockets.h"
#include "motion/ForwardKinematics.h"
#include "motion/MotionGraph.h"
#include "motion/MotionLibraryFile.h"
#include "motion/SegmentPlayback.h"

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <random>
#include <set>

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

TEST_CASE(
    "RandomRocketModel: draws the rockets of the shared Figure 6.23 definition, as the "
    "world's launcher does") {
    // The world's launcher draws with core::drawLaunchDirection and places with launchOffset
    // from its own seeded generator: the bot's model, seeded alike, gives the same shots.
    for (const std::optional<double> pitch :
         {std::optional<double>(30.0), std::optional<double>()}) {
        RandomRocketModel model({pitch, 25.0, 20.0, 11u});
        std::mt19937 rng(11u);
        const glm::vec3 target{-3.0f, 1.2f, 4.0f};
        for (int i = 0; i < 40; ++i) {
            const RocketShot s = model.draw(target);
            const core::LaunchDirection d = core::drawLaunchDirection(rng, pitch);
            CHECK(s.yaw_deg == d.yaw_deg);
            CHECK(s.pitch_deg == d.pitch_deg);
            CHECK(s.origin_m == target + core::launchOffset(d) * 25.0f);
        }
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

TEST_CASE("AvatarMirror: segments left out because their clip goes on are played all the same") {
    // The exits graph's pieces: most name the piece that goes on with their clip.
    const motion::MotionGraph graph(library(), motion::MotionGraphSettings{});
    const motion::MotionLibrary& lib = graph.pieces();
    // The server's queue: a walk from a standing start, pieces chosen as the stream goes on,
    // taking the clip's own continuation where there is one and otherwise its first successor.
    std::vector<motion::MotionSegment> full;
    full.push_back({graph.firstPiece(13), 1.0, {{1.0f, 2.0f}, 0.5f}});
    int left_out = 0;
    std::vector<bool> sent{true};
    for (int i = 0; i < 40; ++i) {
        const motion::Clip& c = lib.clip(full.back().clip);
        // Now and then a piece that does not go on (a transition), as a planner may choose.
        const bool go_on = c.goes_on != 0 && i % 7 != 6;
        int next = go_on ? c.goes_on : c.next.front();
        for (std::size_t n = 0; !go_on && n < c.next.size() && next == c.goes_on; ++n) {
            next = c.next[n];
        }
        full.push_back(motion::followingSegment(lib, full.back(), next));
        sent.push_back(next != c.goes_on);
        left_out += next == c.goes_on ? 1 : 0;
    }
    REQUIRE(left_out > 10);
    REQUIRE(left_out < 40);
    // The stream as a client of version 2 gets it: only the segments that are not predictable,
    // each in the tick it was committed (here: all at once up front, then checked over time).
    AvatarMirror m;
    protocol::Keyframe k;
    k.time_ms = 1000;
    k.avatars.push_back({7, 100.0f, std::nullopt});
    for (std::size_t i = 0; i < full.size(); ++i) {
        if (sent[i]) {
            k.segments.push_back(seg(
                7, full[i].clip,
                static_cast<int>(std::llround(full[i].start_time_s * 1000.0)) - 1000,
                full[i].placement.position.x, full[i].placement.position.y, full[i].placement.yaw));
        }
    }
    m.applyKeyframe(k);
    // The stream carries start times in whole milliseconds: a part may be where it is half a
    // millisecond earlier or later, at the fastest speed a part moves in the clips played.
    std::set<int> played;
    for (const motion::MotionSegment& s : full) {
        played.insert(s.clip);
    }
    float fastest_mps = 0.0f;
    for (const int clip : played) {
        const std::vector<motion::Pose>& frames = lib.clip(clip).frames;
        for (std::size_t f = 1; f < frames.size(); ++f) {
            const motion::PartTransforms a = motion::forwardKinematics(lib.skeleton(), frames[f]);
            const motion::PartTransforms b =
                motion::forwardKinematics(lib.skeleton(), frames[f - 1]);
            for (std::size_t p = 0; p < motion::kBodyPartCount; ++p) {
                fastest_mps =
                    std::max(fastest_mps, glm::distance(a[p].position, b[p].position) * lib.fps());
            }
        }
    }
    const float tolerance_m = 0.5e-3f * fastest_mps + 5e-4f;
    INFO("fastest part " << fastest_mps << " m/s");
    REQUIRE(tolerance_m < 5e-3f);
    // Up to the last segment's start, which is played too (it may be an implicit one).
    const double end = full.back().start_time_s;
    std::vector<double> times;
    for (double t = 1.0; t < end; t += 0.011) {
        times.push_back(t);
    }
    times.push_back(end);
    for (const double t : times) {
        std::size_t cur = 0;
        for (std::size_t i = 0; i < full.size(); ++i) {
            if (full[i].start_time_s <= t + 1e-9) {
                cur = i;
            }
        }
        const motion::Pose want =
            motion::segmentPose(lib, full[cur], cur > 0 ? &full[cur - 1] : nullptr, t);
        const auto got = m.poseAt(lib, 7, t);
        REQUIRE(got);
        INFO("t = " << t << ", segment " << cur << " of clip " << full[cur].clip);
        const motion::PartTransforms a = motion::forwardKinematics(lib.skeleton(), *got);
        const motion::PartTransforms b = motion::forwardKinematics(lib.skeleton(), want);
        for (std::size_t p = 0; p < motion::kBodyPartCount; ++p) {
            CHECK(glm::distance(a[p].position, b[p].position) < tolerance_m);
        }
    }
    // Every segment is held again, the implicit ones where the server has them.
    const std::vector<motion::MotionSegment> held = m.segments(7);
    REQUIRE(held.size() == full.size());
    for (std::size_t i = 0; i < full.size(); ++i) {
        CHECK(held[i].clip == full[i].clip);
        CHECK(held[i].start_time_s == Approx(full[i].start_time_s).margin(1e-3));
    }
    // A segment that arrives replaces the implicit ones at or after its start.
    const motion::MotionSegment& last = full.back();
    const double at = last.start_time_s + lib.advanceSeconds(last.clip);
    protocol::Events ev;
    ev.time_ms = 1000;
    ev.segments.push_back(seg(7, lib.clip(last.clip).next.back(),
                              static_cast<int>(std::llround(at * 1000.0)) - 1000, 0.0f, 0.0f,
                              0.0f));
    (void)m.poseAt(lib, 7, at + 1.0);  // implicit segments after the last, if its clip goes on
    m.applyEvents(ev);
    REQUIRE(m.lastSegmentStart(7));
    CHECK(*m.lastSegmentStart(7) == Approx(at).margin(1e-3));
    CHECK(m.segments(7).back().clip == lib.clip(last.clip).next.back());
}

TEST_CASE("AvatarMirror: a split keyframe's first part replaces the state, later parts add") {
    AvatarMirror m;
    protocol::Events ev;
    ev.time_ms = 500;
    ev.spawned.push_back({9, 100.0f, std::nullopt});
    ev.segments.push_back(seg(9, 13, 0, 0.0f, 0.0f, 0.0f));
    m.applyEvents(ev);
    REQUIRE(m.has(9));
    protocol::Keyframe first;
    first.time_ms = 1000;
    first.part = 0;
    first.parts = 2;
    first.avatars.push_back({0, 100.0f, std::nullopt});
    first.segments.push_back(seg(0, 13, -100, 1.0f, 0.0f, 0.0f));
    m.applyKeyframe(first);
    CHECK(m.avatars() == std::vector<protocol::AvatarId>{0});
    protocol::Keyframe second = first;
    second.part = 1;
    second.avatars = {{1, 100.0f, std::nullopt}};
    second.segments = {seg(1, 13, -100, 2.0f, 0.0f, 0.0f)};
    m.applyKeyframe(second);
    CHECK(m.avatars() == std::vector<protocol::AvatarId>{0, 1});
    // A whole keyframe (no part) replaces everything again.
    protocol::Keyframe whole;
    whole.time_ms = 2000;
    whole.avatars.push_back({1, 100.0f, std::nullopt});
    whole.segments.push_back(seg(1, 13, 0, 2.0f, 0.0f, 0.0f));
    m.applyKeyframe(whole);
    CHECK(m.avatars() == std::vector<protocol::AvatarId>{1});
}

TEST_CASE("AvatarMirror: the shared implicit-segment vectors (also checked by the page's track)") {
    std::ifstream in(std::string(FEINT_SOURCE_DIR) + "/protocol/vectors/implicit-segments.json");
    REQUIRE(in);
    const nlohmann::json vectors = nlohmann::json::parse(in);
    REQUIRE(vectors["format"] == "feint-implicit-segment-vectors");
    std::ifstream lib_in(std::string(FEINT_SOURCE_DIR) + "/" +
                         vectors["library"].get<std::string>());
    nlohmann::json doc = nlohmann::json::parse(lib_in);
    for (auto& clip : doc["clips"]) {
        const std::string id = std::to_string(clip["id"].get<int>());
        if (vectors["goes_on"].contains(id)) {
            clip["goes_on"] = vectors["goes_on"][id];
        }
    }
    const motion::MotionLibrary lib = motion::parseMotionLibrary(doc, "implicit vectors");
    const double tol_start = vectors["tolerance"]["start_s"].get<double>();
    const double tol_pos = vectors["tolerance"]["position_m"].get<double>();
    const double tol_yaw = vectors["tolerance"]["yaw_rad"].get<double>();
    REQUIRE(vectors["cases"].size() >= 5);
    for (const nlohmann::json& c : vectors["cases"]) {
        INFO(c["name"].get<std::string>());
        AvatarMirror m;
        protocol::Keyframe k;
        k.avatars.push_back({0, 100.0f, std::nullopt});
        m.applyKeyframe(k);
        std::vector<int> sent_at_ms;
        for (const nlohmann::json& step : c["steps"]) {
            if (step.contains("add")) {
                const nlohmann::json& a = step["add"];
                const int ms = static_cast<int>(std::lround(a[1].get<double>() * 1000.0));
                protocol::Events ev;
                ev.segments.push_back(seg(0, a[0].get<int>(), ms, a[2].get<float>(),
                                          a[3].get<float>(), a[4].get<float>()));
                m.applyEvents(ev);
                sent_at_ms.push_back(ms);
            } else {
                m.extend(lib, 0, step["extend"].get<double>());
            }
        }
        const std::vector<motion::MotionSegment> held = m.segments(0);
        REQUIRE(held.size() == c["held"].size());
        for (std::size_t i = 0; i < held.size(); ++i) {
            const nlohmann::json& want = c["held"][i];
            CHECK(held[i].clip == want[0].get<int>());
            CHECK(held[i].start_time_s == Approx(want[1].get<double>()).margin(tol_start));
            CHECK(held[i].placement.position.x == Approx(want[2].get<double>()).margin(tol_pos));
            CHECK(held[i].placement.position.y == Approx(want[3].get<double>()).margin(tol_pos));
            CHECK(held[i].placement.yaw == Approx(want[4].get<double>()).margin(tol_yaw));
            // An implicit segment is where the server appends its predecessor's successor.
            const int ms = static_cast<int>(std::lround(held[i].start_time_s * 1000.0));
            const bool sent =
                std::find(sent_at_ms.begin(), sent_at_ms.end(), ms) != sent_at_ms.end();
            if (i > 0 && !sent) {
                const motion::MotionSegment s =
                    motion::followingSegment(lib, held[i - 1], held[i].clip);
                CHECK(held[i].clip == lib.clip(held[i - 1].clip).goes_on);
                CHECK(held[i].start_time_s == Approx(s.start_time_s).margin(1e-9));
                CHECK(glm::distance(held[i].placement.position, s.placement.position) < 1e-6f);
            }
        }
    }
}
