#include "world/MotionLogRecorder.h"

#include "WorldFixture.h"
#include "motion/SegmentPlayback.h"

#include <catch2/catch.hpp>

#include <vector>

using feint::motion::MotionLog;
using feint::motion::MotionSegment;
using feint::motion::Placement;
using feint::world::AppendResult;
using feint::world::AvatarHandle;
using feint::world::MotionLogRecorder;
using feint::world::World;

TEST_CASE("Motion log recorder: every committed segment is kept, after the world drops it") {
    const feint::world::Scene scene = feint::test::shippedScene("arena");
    World world(scene, feint::test::library(), feint::test::volumes());
    const AvatarHandle walker = *world.spawnAvatar(Placement{{1.0f, 0.0f}, 0.0f}, 1);
    const AvatarHandle stander = *world.spawnAvatar(Placement{{-1.0f, 0.0f}, 0.0f}, 13);
    MotionLogRecorder recorder("arena");
    recorder.observe(world);
    std::vector<MotionSegment> walked{world.avatar(walker)->segments.front()};
    for (int step = 0; step < 600; ++step) {
        for (const AvatarHandle h : world.avatarsNeedingSegment(1.0 / 60.0)) {
            const int current = world.avatar(h)->segments.back().clip;
            const int next = h == walker ? (current == 2 ? 3 : 2) : 13;
            REQUIRE(world.appendSegment(h, next) == AppendResult::Appended);
            if (h == walker) {
                walked.push_back(world.avatar(h)->segments.back());
            }
        }
        world.step(1.0 / 60.0);
        recorder.observe(world);
    }
    // The world keeps only the segments still to play; the recorder has them all.
    CHECK(world.avatar(walker)->segments.size() < walked.size());
    MotionLog log;
    recorder.moveInto(log);
    REQUIRE(log.avatars.size() == 2);
    CHECK(log.avatars[0].run == "arena");
    CHECK(log.avatars[0].avatar == 0);
    CHECK(log.avatars[1].avatar == 1);
    const std::vector<MotionSegment>& kept = log.avatars[0].segments;
    REQUIRE(kept.size() == walked.size());
    for (std::size_t i = 0; i < kept.size(); ++i) {
        CHECK(kept[i].clip == walked[i].clip);
        CHECK(kept[i].start_time_s == walked[i].start_time_s);
    }
    for (std::size_t i = 1; i < log.avatars[1].segments.size(); ++i) {
        CHECK(log.avatars[1].segments[i].start_time_s >
              log.avatars[1].segments[i - 1].start_time_s);
    }
    // A removed avatar's slot taken again is a new avatar of the log.
    REQUIRE(world.removeAvatar(stander));
    REQUIRE(world.spawnAvatar(Placement{{-1.0f, 0.0f}, 0.0f}, 13));
    recorder.observe(world);
    MotionLog again;
    recorder.moveInto(again);
    REQUIRE(again.avatars.size() == 2);
    CHECK(again.avatars[1].segments.size() == 1);
}
