#include "world/AvatarForecast.h"

#include "WorldFixture.h"
#include "motion/SegmentPlayback.h"
#include "motion/StopPaths.h"
#include "world/AvatarGrid.h"
#include "world/World.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

using feint::motion::Aabb;
using feint::motion::MotionSegment;
using feint::motion::PartBoxes;
using feint::motion::Placement;
using feint::world::AppendResult;
using feint::world::AvatarForecast;
using feint::world::AvatarHandle;
using feint::world::Scene;
using feint::world::World;

TEST_CASE("World: motionDuring hands over the segments playing over a span, then extrapolates") {
    const auto& lib = feint::test::library();
    const Scene scene = Scene::parse(feint::test::minimalSceneDocument(), "empty");
    World world(scene, lib, feint::test::volumes());
    const AvatarHandle a = *world.spawnAvatar(Placement{}, 1);
    REQUIRE(world.appendSegment(a, 2) == AppendResult::Appended);
    const double second_s = lib.advanceSeconds(1);
    std::vector<MotionSegment> span;
    REQUIRE(world.motionDuring(a, 0.0, second_s + 2.5 * lib.advanceSeconds(2), span));
    // Clip 1, clip 2 queued after it, then clip 2 again past the queue (twice more start
    // within the span).
    REQUIRE(span.size() == 4);
    CHECK(span[0].clip == 1);
    CHECK(span[1].clip == 2);
    CHECK(span[1].start_time_s == Approx(second_s));
    for (std::size_t k = 2; k < span.size(); ++k) {
        CHECK(span[k].clip == 2);
        CHECK(span[k].start_time_s == Approx(span[k - 1].start_time_s + lib.advanceSeconds(2)));
        CHECK(span[k].placement.position.y > span[k - 1].placement.position.y);
    }
    // A span inside one segment: that segment alone, the same as sampleMotion.
    span.clear();
    REQUIRE(world.motionDuring(a, second_s + 0.05, second_s + 0.1, span));
    REQUIRE(span.size() == 1);
    CHECK(span[0].clip == world.sampleMotion(a, second_s + 0.05)->segment.clip);
    CHECK_FALSE(world.motionDuring(feint::world::AvatarHandle{}, 0.0, 1.0, span));
}

TEST_CASE("AvatarForecast: it samples as the world does and its boxes hold every part") {
    const auto& lib = feint::test::library();
    const auto& volumes = feint::test::volumes();
    const Scene scene = Scene::parse(feint::test::minimalSceneDocument(), "empty");
    World world(scene, lib, volumes);
    Placement turned;
    turned.position = {3.0f, -2.0f};
    turned.yaw = 1.1f;
    const std::vector<AvatarHandle> avatars{*world.spawnAvatar(Placement{}, 1),
                                            *world.spawnAvatar(turned, 13)};
    REQUIRE(world.appendSegment(avatars[0], 2) == AppendResult::Appended);
    world.step(0.25);
    constexpr double kHorizonS = 2.0;
    AvatarForecast forecast;
    forecast.build(world, avatars, world.time(), kHorizonS);
    REQUIRE(forecast.size() == 2);
    float most_strayed = 0.0f;
    for (std::size_t i = 0; i < avatars.size(); ++i) {
        // Where it stands now: its played frame's ground.
        const auto now = world.sampleMotion(avatars[i], world.time());
        const glm::vec2 at =
            now->segment.placement
                .compose(lib.clip(now->segment.clip).ground[static_cast<std::size_t>(now->frame)])
                .position;
        for (double t = world.time(); t <= world.time() + kHorizonS; t += 1.0 / 60.0) {
            const auto expected = world.sampleMotion(avatars[i], t);
            const AvatarForecast::Sample s = forecast.at(i, t);
            REQUIRE(s.clip == expected->segment.clip);
            REQUIRE(s.frame == expected->frame);
            PartBoxes parts;
            REQUIRE(world.partBoxesAt(avatars[i], t, parts));
            const Aabb span = forecast.bound(i, t - 0.01, t + 0.01);
            for (const Aabb& b : parts) {
                REQUIRE(feint::test::contains(span, b));
                REQUIRE(feint::test::contains(
                    forecast.bound(i, world.time(), world.time() + kHorizonS), b));
                const float dx = std::max(std::abs(b.min.x - at.x), std::abs(b.max.x - at.x));
                const float dz = std::max(std::abs(b.min.z - at.y), std::abs(b.max.z - at.y));
                most_strayed = std::max(most_strayed, std::sqrt(dx * dx + dz * dz));
            }
        }
    }
    // The reach bounds how far the parts stray, and is not far above it (the walker's 2 s).
    CHECK(forecast.reach() >= most_strayed - 1e-4f);
    CHECK(forecast.reach() < most_strayed + 1.0f);
    // The walker's box early on does not hold where it walks at the end.
    const Aabb early = forecast.bound(0, world.time(), world.time() + 0.2);
    const Aabb late = forecast.bound(0, world.time() + 1.8, world.time() + 2.0);
    CHECK(late.max.z > early.max.z + 1.0f);
    // Before now: nothing; past the window (2.5 s): its last span's box.
    CHECK(forecast.bound(0, world.time() - 2.0, world.time() - 1.0).min.x > 1e29f);
    const Aabb past = forecast.bound(0, world.time() + 3.0, world.time() + 4.0);
    const Aabb last = forecast.bound(0, world.time() + 2.49, world.time() + 2.5);
    CHECK(past.min == last.min);
    CHECK(past.max == last.max);
}

TEST_CASE("AvatarForecast: an avatar is taken again only when it commits or its window runs out") {
    const auto& lib = feint::test::library();
    const auto& volumes = feint::test::volumes();
    const Scene scene = Scene::parse(feint::test::minimalSceneDocument(), "empty");
    World world(scene, lib, volumes);
    const std::vector<AvatarHandle> avatars{*world.spawnAvatar(Placement{}, 1),
                                            *world.spawnAvatar({{3.0f, 0.0f}, 0.0f}, 13)};
    constexpr double kHorizonS = 2.0;
    AvatarForecast forecast;
    forecast.build(world, avatars, world.time(), kHorizonS);
    CHECK(forecast.taken() == 2);
    // A tick later, nothing committed: both kept, and still sampled as the world does.
    world.step(1.0 / 60.0);
    forecast.build(world, avatars, world.time(), kHorizonS);
    CHECK(forecast.taken() == 0);
    // The walker commits its next clip: it alone is taken again.
    REQUIRE(world.appendSegment(avatars[0], 2) == AppendResult::Appended);
    world.step(1.0 / 60.0);
    forecast.build(world, avatars, world.time(), kHorizonS);
    CHECK(forecast.taken() == 1);
    for (double t = world.time(); t <= world.time() + kHorizonS; t += 1.0 / 60.0) {
        for (std::size_t i = 0; i < avatars.size(); ++i) {
            const auto expected = world.sampleMotion(avatars[i], t);
            REQUIRE(forecast.at(i, t).clip == expected->segment.clip);
            REQUIRE(forecast.at(i, t).frame == expected->frame);
        }
    }
    // Past the slack beyond the horizon, both are taken again.
    world.step(AvatarForecast::kSlackS + 0.05);
    forecast.build(world, avatars, world.time(), kHorizonS);
    CHECK(forecast.taken() == 2);
    // A different avatar at an index is taken, not kept.
    const std::vector<AvatarHandle> swapped{avatars[1], avatars[0]};
    forecast.build(world, swapped, world.time(), kHorizonS);
    CHECK(forecast.taken() == 2);
}

namespace {

// The frame a segment shows at t_s, a resting clip (Stand) played on past its end.
int frameShown(const feint::motion::MotionLibrary& lib, const feint::motion::StopPaths& stops,
               MotionSegment s, double t_s) {
    const double period = lib.advanceSeconds(s.clip);
    if (stops.rests(s.clip) && t_s >= s.start_time_s + period) {
        s.start_time_s += period * std::floor((t_s - s.start_time_s) / period);
    }
    return feint::world::segmentFrameAt(lib, s, t_s);
}

// What a list of segments shows at t_s: the last one started by then.
std::pair<const MotionSegment*, int> shown(const feint::motion::MotionLibrary& lib,
                                           const feint::motion::StopPaths& stops,
                                           const std::vector<MotionSegment>& motion, double t_s) {
    const MotionSegment* s = &motion.front();
    for (const MotionSegment& m : motion) {
        if (m.start_time_s <= t_s) {
            s = &m;
        }
    }
    return {s, frameShown(lib, stops, *s, t_s)};
}

}  // namespace

TEST_CASE("AvatarForecast: with stop paths, an avatar's reservation stops the quickest way") {
    const auto& lib = feint::test::library();
    const auto& volumes = feint::test::volumes();
    const feint::motion::StopPaths stops(lib);
    const Scene scene = Scene::parse(feint::test::minimalSceneDocument(), "empty");
    World world(scene, lib, volumes);
    // A walker (Stop to Walk, then Walk forward 1 queued, Walk forward 2 chosen but not yet
    // handed to the world) and a stander 3 m to its side.
    const std::vector<AvatarHandle> avatars{*world.spawnAvatar(Placement{}, 1),
                                            *world.spawnAvatar({{3.0f, 0.0f}, 0.0f}, 13)};
    REQUIRE(world.appendSegment(avatars[0], 2) == AppendResult::Appended);
    world.step(0.25);
    const std::vector<int> planned{3};
    AvatarForecast forecast;
    forecast.setStopPaths(&stops);
    forecast.build(world, avatars, world.time(), 2.0, {},
                   [&](std::size_t i) { return i == 0 ? &planned : nullptr; });
    // Expected: the queue, Walk forward 2, its quickest way to rest, then Stand for ever.
    const auto& queue = world.avatar(avatars[0])->segments;
    std::vector<MotionSegment> expected(queue.begin(), queue.end());
    expected.push_back(feint::motion::followingSegment(lib, expected.back(), 3));
    AvatarForecast::appendWayToRest(lib, stops, expected, world.time() + 8.0);
    REQUIRE(expected.size() == 5);
    CHECK(stops.rests(expected.back().clip));
    for (double t = world.time(); t <= world.time() + 12.0; t += 1.0 / 60.0) {
        const auto [segment, frame] = shown(lib, stops, expected, t);
        const AvatarForecast::Sample s = forecast.at(0, t);
        REQUIRE(s.clip == segment->clip);
        REQUIRE(s.frame == frame);
        // Its span box holds its parts, past the window too.
        PartBoxes parts;
        volumes.partBoxes(segment->clip, frame, segment->placement, parts);
        const Aabb span = forecast.bound(0, t - 0.01, t + 0.01);
        for (const Aabb& b : parts) {
            REQUIRE(feint::test::contains(span, b));
        }
    }
    // The stander, played on in place.
    CHECK(forecast.at(1, world.time() + 7.0).clip == 13);
}

TEST_CASE("AvatarForecast: firstContact finds the first frame a motion meets a reservation") {
    const auto& lib = feint::test::library();
    const auto& volumes = feint::test::volumes();
    const feint::motion::StopPaths stops(lib);
    const Scene scene = Scene::parse(feint::test::minimalSceneDocument(), "empty");
    // A walker's reservation (Walk forward 1, then its way to rest), and standers placed along
    // and beside its path: each stander's own motion (Stand, from now) is checked against it,
    // and the answer compared with both sampled finely, every 1/600 s.
    int met = 0;
    int clear = 0;
    for (int k = 0; k < 24; ++k) {
        World world(scene, lib, volumes);
        const float across = 0.15f * static_cast<float>(k % 6);  // 0 to 0.75 m aside
        const float along = 0.6f + 0.5f * static_cast<float>(k / 6);
        const std::vector<AvatarHandle> avatars{*world.spawnAvatar(Placement{}, 2),
                                                *world.spawnAvatar({{across, 30.0f}, 0.0f}, 13)};
        world.step(1.0 / 60.0);
        AvatarForecast forecast;
        forecast.setStopPaths(&stops);
        forecast.build(world, avatars, world.time(), 2.0);
        feint::world::AvatarGrid grid;
        grid.build(world, avatars, world.time());
        std::vector<MotionSegment> reserved{world.avatar(avatars[0])->segments.back()};
        AvatarForecast::appendWayToRest(lib, stops, reserved, world.time() + 8.0);
        // The stander's motion: Stand from now on, at (across, along), facing the walker.
        MotionSegment stand;
        stand.clip = 13;
        stand.start_time_s = world.time();
        stand.placement.position = {across, along};
        stand.placement.yaw = 3.14159265f;
        const std::vector<MotionSegment> mine{stand};
        const std::optional<double> found = forecast.firstContact(grid, 1, mine);
        std::optional<double> fine;
        for (double t = world.time(); t < world.time() + 8.0 && !fine; t += 1.0 / 600.0) {
            const auto [a, fa] = shown(lib, stops, reserved, t);
            const auto [b, fb] = shown(lib, stops, mine, t);
            PartBoxes pa;
            PartBoxes pb;
            volumes.partBoxes(a->clip, fa, a->placement, pa);
            volumes.partBoxes(b->clip, fb, b->placement, pb);
            for (const Aabb& x : pa) {
                for (const Aabb& y : pb) {
                    fine = fine ? fine : (x.overlaps(y) ? std::optional<double>(t) : fine);
                }
            }
        }
        INFO("stander at (" << across << ", " << along << ")");
        REQUIRE(found.has_value() == fine.has_value());
        if (found) {
            ++met;
            // The frame found holds the first contact.
            CHECK(*found <= *fine + 1e-9);
            CHECK(*fine < *found + 1.0 / lib.fps() + 1e-9);
        } else {
            ++clear;
        }
    }
    CHECK(met > 0);
    CHECK(clear > 0);
}
