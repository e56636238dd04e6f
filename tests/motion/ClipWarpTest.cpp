#include "DefaultLibraryFixture.h"

#include "motion/ClipAnalysis.h"
#include "motion/ClipWarp.h"
#include "motion/PlacedPose.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <cmath>

using namespace feint::motion;
using feint::motion::test::defaultLibrary;

namespace {

constexpr float kDegree = 0.017453293f;

/// The clip with its frames replaced (ground derived again, as the library does).
Clip withFrames(const Clip& clip, std::vector<Pose> frames) {
    Clip out = clip;
    out.frames = std::move(frames);
    out.ground.clear();
    for (const Pose& p : out.frames) {
        out.ground.push_back(groundOf(p));
    }
    return out;
}

/// The most a stance's foot slides, over the stances that start and end at the same frames in
/// both clips (metres).
float worstExtraSlide(const Clip& recorded, const Clip& warped) {
    const std::vector<Stance> a = footStances(recorded, Skeleton::standard());
    const std::vector<Stance> b = footStances(warped, Skeleton::standard());
    float worst = 0.0f;
    for (const Stance& s : a) {
        for (const Stance& t : b) {
            if (t.foot == s.foot && t.first <= s.first + 1 && t.last + 1 >= s.last &&
                t.last >= s.first) {
                worst = std::max(worst, t.drift_m - s.drift_m);
            }
        }
    }
    return worst;
}

}  // namespace

TEST_CASE("ClipWarp: the standard warps stay within their bounds") {
    const std::vector<ClipWarp> warps = standardWarps();
    REQUIRE(warps.size() == 6);
    for (const ClipWarp& w : warps) {
        CHECK(std::fabs(w.stride - 1.0f) <= 0.15f + 1e-6f);
        CHECK(std::fabs(w.drift_m) <= 0.1f + 1e-6f);
        CHECK(std::fabs(w.turn_rad) <= 10.0f * kDegree + 1e-6f);
    }
    CHECK(warps[0].describe() == "stride 85%");
    CHECK(warps[3].describe() == "drift right 0.10 m");
    CHECK(warps[4].describe() == "turn left 10 deg");
}

TEST_CASE("ClipWarp: walking clips are warpable, flights, crawls and the stand are not") {
    const MotionLibrary& lib = defaultLibrary();
    const auto warpableClip = [&](int id) {
        return warpable(lib.clip(id), lib.skeleton(), lib.advanceFrames(id));
    };
    CHECK(warpableClip(1));         // stop to walk
    CHECK(warpableClip(8));         // walk left 45
    CHECK(warpableClip(19));        // walk sideway left
    CHECK_FALSE(warpableClip(11));  // crawl forward: hands on the ground
    CHECK_FALSE(warpableClip(13));  // stand: both feet planted from first to last frame
    CHECK_FALSE(warpableClip(21));  // hand spring: in the air
    CHECK_FALSE(warpableClip(22));  // flip
}

TEST_CASE("ClipWarp: frame 0 is kept, the end moves by the warp, planted feet stay planted") {
    const MotionLibrary& lib = defaultLibrary();
    const Skeleton& skeleton = lib.skeleton();
    int warped_clips = 0;
    for (const Clip& clip : lib.clips()) {
        const int end = lib.advanceFrames(clip.id);
        if (!warpable(clip, skeleton, end)) {
            continue;
        }
        ++warped_clips;
        const Placement recorded_end = clip.ground[static_cast<std::size_t>(end)];
        const glm::vec2 travel = recorded_end.position - clip.ground[0].position;
        for (const ClipWarp& w : standardWarps()) {
            INFO(clip.name << ", " << w.describe());
            const Clip warped = withFrames(clip, warpedFrames(clip, skeleton, w, end));
            REQUIRE(warped.frameCount() == clip.frameCount());
            CHECK(glm::distance(warped.frames[0].root, clip.frames[0].root) < 1e-6f);
            const Placement warped_end = warped.ground[static_cast<std::size_t>(end)];
            const float turned = wrapAngle(warped_end.yaw - recorded_end.yaw);
            CHECK(std::fabs(turned - w.turn_rad) < 0.5f * kDegree);
            if (w.stride != 1.0f) {
                const float moved = glm::length(warped_end.position - clip.ground[0].position);
                CHECK(moved == Approx(w.stride * glm::length(travel)).margin(0.01));
            }
            if (w.drift_m != 0.0f) {
                CHECK(glm::distance(warped_end.position, recorded_end.position) ==
                      Approx(std::fabs(w.drift_m)).margin(0.01));
            }
            // A foot on the ground slides at most 5 mm more than it did as recorded.
            CHECK(worstExtraSlide(clip, warped) < 0.005f);
        }
    }
    CHECK(warped_clips >= 8);
}
