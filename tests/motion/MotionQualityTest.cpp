// The quality metrics on the shipped library and its transitions, and each metric shown to
// catch the fault it is for when a clip is broken on purpose.

#include "DefaultLibraryFixture.h"
#include "motion/MotionGraph.h"
#include "motion/MotionQuality.h"
#include "motion/PlacedPose.h"
#include "motion/SegmentPlayback.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

using namespace feint::motion;
using feint::motion::test::defaultLibrary;

namespace {

/// The default library with one clip's frames replaced (a broken copy).
MotionLibrary withFrames(const MotionLibrary& lib, int id, std::vector<Pose> frames) {
    std::vector<Clip> clips = lib.clips();
    clips[static_cast<std::size_t>(id - 1)].frames = std::move(frames);
    return MotionLibrary(lib.fps(), lib.blendFrames(), clips);
}

float roughestClipFrame(const MotionLibrary& lib) {
    float most = 0.0f;
    for (const Clip& c : lib.clips()) {
        most = std::max(most, clipQuality(lib, c.id).max_roughness_cm);
    }
    return most;
}

constexpr int kWalkForward1 = 2;
constexpr int kWalkForward2 = 3;
constexpr int kStand = 13;

}  // namespace

TEST_CASE("Motion quality: a figure standing still measures zero everywhere") {
    const MotionLibrary& lib = defaultLibrary();
    const std::vector<Pose> still(30, lib.clip(kStand).frames.front());
    const QualityMeasures q = framesQuality(lib, still);
    CHECK(q.frames == 30);
    CHECK(q.steps == 29);
    CHECK(q.mann_skating_cm == Approx(0.0).margin(1e-6));
    CHECK(q.skating_ratio == 0.0);
    CHECK(q.max_penetration_cm < 0.05f);
    CHECK(q.max_roughness_cm == Approx(0.0f).margin(1e-4));
    CHECK(q.max_knee_hyperextension_deg == 0.0f);
    CHECK(q.max_elbow_hyperextension_deg == 0.0f);
}

TEST_CASE("Motion quality: the shipped clips keep their feet planted and above the ground") {
    const MotionLibrary& lib = defaultLibrary();
    QualityMeter all(lib.skeleton(), lib.fps());
    for (const Clip& clip : lib.clips()) {
        const QualityMeasures q = clipQuality(lib, clip.id);
        INFO(clip.id << " " << clip.name);
        CHECK(q.max_penetration_cm <= 1.0f);
        CHECK(q.max_knee_hyperextension_deg <= 5.0f);
        CHECK(q.max_elbow_hyperextension_deg <= 5.0f);
        all.breakSequence();
        for (const Pose& pose : clip.frames) {
            all.add(pose);
        }
    }
    // Every clip played through once (measured: MANN 0.048 cm a frame, ratio 0.022; what
    // skates is the crawl transitions' feet: README, "Motion quality"). Bounds a little above
    // today's, so that a change for the worse shows.
    const QualityMeasures q = all.measures();
    CHECK(q.mann_skating_cm <= 0.055);
    CHECK(q.skating_ratio <= 0.03);
    // Every stepping clip (the walks, starts, stops, turns, 45-degree walks and side steps,
    // and their inverses) meets the goals, its feet clearing the ground before they move; so
    // do the acrobatics, whose ground path follows what they put on the ground.
    for (int stepping : {1, 2, 3, 4, 5, 6, 7, 8, 9, 15, 16, 17, 18, 19, 20, 21, 22}) {
        const QualityMeasures c = clipQuality(lib, stepping);
        INFO("clip " << stepping << " " << lib.clip(stepping).name);
        CHECK(c.mann_skating_cm <= 0.05);
        CHECK(c.skating_ratio <= 0.02);
    }
}

TEST_CASE("Motion quality: no transition of either graph is rougher than the roughest clip") {
    const MotionLibrary& lib = defaultLibrary();
    const float roughest = roughestClipFrame(lib);
    for (MotionGraphKind kind : {MotionGraphKind::Thesis, MotionGraphKind::Exits}) {
        MotionGraphSettings settings;
        settings.kind = kind;
        const MotionGraph graph(lib, settings);
        const MotionLibrary& pieces = graph.pieces();
        int measured = 0;
        for (const Clip& piece : pieces.clips()) {
            for (int next : piece.next) {
                if (graph.continues(piece.id, next)) {
                    continue;
                }
                const int from = graph.piece(piece.id).clip;
                const int to = graph.piece(next).clip;
                const QualityMeasures q = blendQuality(pieces, piece.id, next);
                ++measured;
                INFO(motionGraphKindName(kind) << ": " << from << " -> " << to);
                CHECK(q.max_roughness_cm <= roughest);
                // The thesis' own 1 -> 3 swaps the feet over its blend, the legs passing through
                // the vertical: the playback lifts it onto the ground (it reached 7.6 cm into it).
                CHECK(q.max_penetration_cm <= 1.0f);
            }
        }
        CHECK(measured > 100);
    }
}

TEST_CASE("Motion quality: a dragged foot shows as skating") {
    const MotionLibrary& lib = defaultLibrary();
    const QualityMeasures before = clipQuality(lib, kWalkForward1);
    // The whole figure slides sideways at 0.9 m/s (3 cm a frame), planted foot and all.
    std::vector<Pose> frames = lib.clip(kWalkForward1).frames;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        frames[i].root.x += 0.03f * static_cast<float>(i);
    }
    const QualityMeasures after = framesQuality(lib, frames);
    CHECK(after.mann_skating_cm > before.mann_skating_cm + 1.0);
    CHECK(after.skating_ratio == Approx(1.0));
    CHECK(before.skating_ratio <= 0.02);
}

TEST_CASE("Motion quality: a figure sunk into the floor shows as ground penetration") {
    const MotionLibrary& lib = defaultLibrary();
    std::vector<Pose> frames = lib.clip(kStand).frames;
    for (Pose& p : frames) {
        p.root.y -= 0.03f;
    }
    CHECK(framesQuality(lib, frames).max_penetration_cm == Approx(3.0f).margin(0.05f));
}

TEST_CASE("Motion quality: knees and elbows bent the wrong way show as hyperextension") {
    const MotionLibrary& lib = defaultLibrary();
    std::vector<Pose> frames = lib.clip(kStand).frames;
    const glm::quat knee_forward = glm::angleAxis(glm::radians(-20.0f), glm::vec3(1, 0, 0));
    const glm::quat elbow_back = glm::angleAxis(glm::radians(15.0f), glm::vec3(1, 0, 0));
    frames[5].rotations[index(BodyPart::ShinLeft)] = knee_forward;
    frames[7].rotations[index(BodyPart::ForearmRight)] = elbow_back;
    const QualityMeasures q = framesQuality(lib, frames);
    CHECK(q.max_knee_hyperextension_deg == Approx(20.0f).margin(0.1f));
    CHECK(q.max_elbow_hyperextension_deg == Approx(15.0f).margin(0.1f));
    // Bent the way they bend, they are not counted.
    frames[5].rotations[index(BodyPart::ShinLeft)] = glm::inverse(knee_forward);
    frames[7].rotations[index(BodyPart::ForearmRight)] = glm::inverse(elbow_back);
    const QualityMeasures bent = framesQuality(lib, frames);
    CHECK(bent.max_knee_hyperextension_deg == 0.0f);
    CHECK(bent.max_elbow_hyperextension_deg == 0.0f);
}

TEST_CASE("Motion quality: a blend cut short is rougher than its clips") {
    const MotionLibrary& lib = defaultLibrary();
    // Walk forward 2 -> Walk to Craw meets in one pose; a gap of 10 cm put into the crawl's
    // start (its root moved aside) must be closed by the blend.
    std::vector<Pose> frames = lib.clip(10).frames;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        frames[i].root.x += 0.10f * std::max(0.0f, 1.0f - static_cast<float>(i) / 30.0f);
    }
    const MotionLibrary gapped = withFrames(lib, 10, frames);
    const float own = std::max(clipQuality(gapped, kWalkForward2).max_roughness_cm,
                               clipQuality(gapped, 10).max_roughness_cm);
    const QualityMeasures blended = blendQuality(gapped, kWalkForward2, 10);
    // The same clips with a blend of one frame: the gap is crossed at once.
    const MotionLibrary cut(gapped.fps(), 1, gapped.clips());
    const QualityMeasures cut_short = blendQuality(cut, kWalkForward2, 10);
    CHECK(cut_short.max_roughness_cm > own + 5.0f);
    CHECK(cut_short.max_roughness_cm > blended.max_roughness_cm + 3.0f);
    CHECK(blended.max_roughness_cm <= own + 3.0f);
}

TEST_CASE("Motion quality: frames added over segments follow the blends as played") {
    const MotionLibrary& lib = defaultLibrary();
    // Two strides: Walk forward 1, Walk forward 2, Walk forward 1, each following the last.
    std::vector<MotionSegment> segments{{kWalkForward1, 0.5, Placement{}}};
    for (int clip : {kWalkForward2, kWalkForward1}) {
        segments.push_back(followingSegment(lib, segments.back(), clip));
    }
    QualityMeter meter(lib.skeleton(), lib.fps());
    addSegmentFrames(meter, lib, segments);
    const QualityMeasures q = meter.measures();
    const int frames = lib.advanceFrames(kWalkForward1) * 2 + lib.advanceFrames(kWalkForward2);
    CHECK(q.frames == frames + 1);
    CHECK(q.max_penetration_cm <= 1.0f);
    CHECK(q.max_roughness_cm <= std::max(clipQuality(lib, kWalkForward1).max_roughness_cm,
                                         clipQuality(lib, kWalkForward2).max_roughness_cm) +
                                    0.5f);
    CHECK(q.mann_skating_cm <= 0.05);
    CHECK(q.skating_ratio <= 0.02);
}
