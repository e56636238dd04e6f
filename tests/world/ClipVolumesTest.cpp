#include "world/ClipVolumes.h"

#include "WorldFixture.h"
#include "motion/ForwardKinematics.h"
#include "motion/PlacedPose.h"

#include <catch2/catch.hpp>

#include <random>

using feint::motion::Aabb;
using feint::motion::PartBoxes;
using feint::motion::Placement;

TEST_CASE("ClipVolumes: part boxes match forward kinematics of the placed pose") {
    const auto& lib = feint::test::library();
    const auto& vol = feint::test::volumes();
    std::mt19937 rng(7u);
    std::uniform_real_distribution<float> pos(-20.0f, 20.0f);
    std::uniform_real_distribution<float> yaw(-3.14159f, 3.14159f);
    for (int trial = 0; trial < 200; ++trial) {
        const int clip = 1 + trial % 22;
        const int frame = (trial * 7) % lib.clip(clip).frameCount();
        const Placement p{{pos(rng), pos(rng)}, yaw(rng)};
        PartBoxes got{};
        vol.partBoxes(clip, frame, p, got);
        const auto pose =
            feint::motion::placePose(p, lib.clip(clip).frames[static_cast<std::size_t>(frame)]);
        const PartBoxes expected = feint::motion::partBoxes(
            lib.skeleton(), feint::motion::forwardKinematics(lib.skeleton(), pose));
        for (std::size_t i = 0; i < got.size(); ++i) {
            for (int a = 0; a < 3; ++a) {
                REQUIRE(got[i].min[a] == Approx(expected[i].min[a]).margin(1e-4));
                REQUIRE(got[i].max[a] == Approx(expected[i].max[a]).margin(1e-4));
            }
        }
    }
}

TEST_CASE("ClipVolumes: frame and clip bounds contain the part boxes under any placement") {
    const auto& lib = feint::test::library();
    const auto& vol = feint::test::volumes();
    std::mt19937 rng(11u);
    std::uniform_real_distribution<float> pos(-500.0f, 500.0f);
    std::uniform_real_distribution<float> yaw(-3.14159f, 3.14159f);
    for (int clip = 1; clip <= 22; ++clip) {
        for (int trial = 0; trial < 30; ++trial) {
            const Placement p{{pos(rng), pos(rng)}, yaw(rng)};
            const int n = lib.clip(clip).frameCount();
            const int begin = trial % n;
            const int end = std::min(n, begin + 1 + trial * 3);
            const Aabb whole = vol.clipBound(clip, p, 0, n);
            const Aabb range = vol.clipBound(clip, p, begin, end);
            for (int f = 0; f < n; ++f) {
                const Aabb fb = vol.frameBound(clip, f, p);
                REQUIRE(feint::test::contains(whole, fb));
                if (f >= begin && f < end) {
                    REQUIRE(feint::test::contains(range, fb));
                }
                PartBoxes parts{};
                vol.partBoxes(clip, f, p, parts);
                for (const Aabb& b : parts) {
                    REQUIRE(feint::test::contains(fb, b));
                }
            }
        }
    }
}

TEST_CASE("ClipVolumes: a standing figure is about 1.75 m tall and 0.5 m wide") {
    const auto& vol = feint::test::volumes();
    PartBoxes parts{};
    vol.partBoxes(13, 0, Placement{}, parts);
    Aabb all = Aabb::empty();
    for (const Aabb& b : parts) {
        all.merge(b);
    }
    CHECK(all.max.y == Approx(1.75f).margin(0.02));
    CHECK(all.min.y == Approx(0.0f).margin(0.02));
    CHECK(all.extent().x == Approx(0.5f).margin(0.05));
}

TEST_CASE("ClipVolumes: placed parts by coordinate are the part boxes, bit for bit") {
    const auto& lib = feint::test::library();
    const auto& vol = feint::test::volumes();
    std::mt19937 rng(13u);
    std::uniform_real_distribution<float> pos(-500.0f, 500.0f);
    std::uniform_real_distribution<float> yaw(-3.14159f, 3.14159f);
    for (int trial = 0; trial < 400; ++trial) {
        const int clip = 1 + trial % 22;
        const int frame = (trial * 5) % lib.clip(clip).frameCount();
        const Placement p{{pos(rng), pos(rng)}, yaw(rng)};
        PartBoxes boxes{};
        vol.partBoxes(clip, frame, p, boxes);
        feint::world::PlacedParts parts;
        vol.placedParts(clip, frame, feint::motion::PlacementTransform(p), parts);
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            const Aabb b = parts.box(i);
            for (int a = 0; a < 3; ++a) {
                REQUIRE(b.min[a] == boxes[i].min[a]);
                REQUIRE(b.max[a] == boxes[i].max[a]);
            }
            // anyOverlaps agrees with Aabb::overlaps on a box touching part i alone.
            REQUIRE(parts.anyOverlaps(boxes[i]));
        }
    }
}

TEST_CASE("ClipVolumes: frame, chunk and clip boxes contain the part boxes under any placement") {
    const auto& lib = feint::test::library();
    const auto& vol = feint::test::volumes();
    std::mt19937 rng(17u);
    std::uniform_real_distribution<float> pos(-500.0f, 500.0f);
    std::uniform_real_distribution<float> yaw(-3.14159f, 3.14159f);
    constexpr int kChunk = feint::world::ClipVolumes::kChunkFrames;
    for (int clip = 1; clip <= 22; ++clip) {
        for (int trial = 0; trial < 20; ++trial) {
            const feint::motion::PlacementTransform p(Placement{{pos(rng), pos(rng)}, yaw(rng)});
            const int n = lib.clip(clip).frameCount();
            const int begin = trial % n;
            const int end = std::min(n, begin + 1 + trial * 3);
            const Aabb whole = vol.clipBox(clip, p, 0, n);
            const Aabb range = vol.clipBox(clip, p, begin, end);
            for (int f = 0; f < n; ++f) {
                const Aabb frame = vol.frameBox(clip, f, p);
                const Aabb chunk = vol.chunkBox(clip, f / kChunk, p);
                PartBoxes parts{};
                vol.partBoxes(clip, f, p, parts);
                for (const Aabb& b : parts) {
                    REQUIRE(feint::test::contains(frame, b));
                    REQUIRE(feint::test::contains(chunk, b));
                    REQUIRE(feint::test::contains(whole, b));
                    if (f >= begin && f < end) {
                        REQUIRE(feint::test::contains(range, b));
                    }
                }
            }
        }
    }
}
