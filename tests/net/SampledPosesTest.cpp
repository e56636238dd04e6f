#include "net/SampledPoses.h"

#include "WorldFixture.h"
#include "motion/SegmentPlayback.h"
#include "world/World.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

using feint::net::SampledPoses;
namespace protocol = feint::protocol;
namespace world = feint::world;

TEST_CASE("SampledPoses: each avatar is sampled once a tick, whatever the snapshots asking") {
    const world::Scene scene = world::Scene::parse(feint::test::minimalSceneDocument(), "empty");
    world::World w(scene, feint::test::library(), feint::test::volumes());
    std::vector<world::AvatarHandle> by_id;
    for (int k = 0; k < 3; ++k) {
        feint::motion::Placement p;
        p.position = {2.0f * k, 1.0f};
        by_id.push_back(*w.spawnAvatar(p, 13));
    }
    world::FieldBounds bounds;
    bounds.min = {-20.0f, -20.0f};
    bounds.max = {20.0f, 20.0f};
    SampledPoses sampled(feint::test::library(), w, by_id, bounds, 1234);

    const protocol::PoseSnapshot all = sampled.snapshot({});
    CHECK(all.time_ms == 1234);
    CHECK(all.bounds_min_m == glm::vec3(-20.0f, -1.0f, -20.0f));
    CHECK(all.bounds_max_m == glm::vec3(20.0f, 5.0f, 20.0f));
    REQUIRE(all.avatars.size() == 3);
    for (std::size_t id = 0; id < 3; ++id) {
        const world::Avatar* a = w.avatar(by_id[id]);
        const feint::motion::Pose expected = feint::motion::segmentPose(
            feint::test::library(), a->segments.back(), nullptr, w.time());
        CHECK(all.avatars[id].avatar == id);
        CHECK(glm::length(all.avatars[id].root_m - expected.root) < 1e-6f);
    }
    // A subset in the order asked, an id with no avatar left out, nothing sampled again.
    const protocol::PoseSnapshot some = sampled.snapshot({2, 7, 0});
    REQUIRE(some.avatars.size() == 2);
    CHECK(some.avatars[0].avatar == 2);
    CHECK(some.avatars[1].avatar == 0);
    CHECK(sampled.sampled() == 3);
}
