#include "motion/PoseVectors.h"

#include "motion/ForwardKinematics.h"
#include "motion/SegmentPlayback.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace feint::motion {
namespace {

double round7(double v) {
    return std::round(v * 1e7) / 1e7;
}

MotionSegment at(int clip, double start, float x, float z, float yaw) {
    return {clip, start, {{x, z}, yaw}};
}

}  // namespace

std::vector<PoseVectorCase> standardPoseVectorCases(const MotionLibrary& library) {
    std::vector<PoseVectorCase> cases;
    auto chain = [&](const std::string& name, MotionSegment first, std::vector<int> next,
                     double time_s) {
        PoseVectorCase c{name, {first}, time_s};
        for (int clip : next) {
            c.segments.push_back(followingSegment(library, c.segments.back(), clip));
        }
        cases.push_back(c);
    };
    chain("walk forward 1 at the origin, on a frame", at(2, 0.0, 0, 0, 0), {}, 10.0 / 30.0);
    chain("walk forward 1 between frames", at(2, 0.0, 0, 0, 0), {}, 0.3456);
    chain("walk left 45 placed and turned", at(8, 2.0, 3.0f, -2.0f, 1.2f), {}, 2.81);
    chain("turn right in place, turned the other way", at(7, -1.0, -4.5f, 7.25f, -2.5f), {}, -0.2);
    chain("inverse of walk forward 1 (played backwards)", at(16, 5.0, 1.0f, 1.0f, 3.0f), {},
          5.4321);
    chain("hand spring back, upside down", at(21, 0.0, 0, 0, 0.5f), {}, 0.95);
    chain("flip turn 90 in the air", at(22, 0.0, 2.0f, 2.0f, 0), {}, 2.2);
    chain("crawl forward", at(11, 0.0, 0, 5.0f, 0), {}, 0.77);
    chain("stand before its start: clamped to frame 0", at(13, 1.0, 0, 0, 0), {}, 0.5);
    chain("past its end: clamped to the last frame", at(13, 0.0, 0, 0, 0), {}, 5.0);
    const double wf1 = library.advanceSeconds(2);
    chain("blend walk forward 1 into walk forward 2, a third in", at(2, 0.0, 0, 0, 0), {3},
          wf1 + 1.3 / 30.0);
    chain("blend into walk forward 2, just before its end", at(2, 0.0, 0, 0, 0), {3},
          wf1 + (library.blendFrames() - 0.2) / 30.0);
    const double s2w = library.advanceSeconds(1);
    chain("the thesis' mismatched stop-to-walk into walk forward 2", at(1, 0.0, 1, 1, -0.7f), {3},
          s2w + 2.0 / 30.0);
    chain("three clips: stand, turn left, walk sideway left", at(13, 0.0, 0, 0, 0), {6, 19},
          library.advanceSeconds(13) + library.advanceSeconds(6) + 1.5 / 30.0);
    return cases;
}

nlohmann::json evaluatePoseVector(const MotionLibrary& library, const PoseVectorCase& c) {
    std::size_t cur = 0;
    for (std::size_t i = 0; i < c.segments.size(); ++i) {
        if (c.segments[i].start_time_s <= c.time_s) {
            cur = i;
        }
    }
    const MotionSegment* prev = cur > 0 ? &c.segments[cur - 1] : nullptr;
    const Pose pose = segmentPose(library, c.segments[cur], prev, c.time_s);
    const PartTransforms parts = forwardKinematics(library.skeleton(), pose);
    nlohmann::json out = nlohmann::json::array();
    for (const PartTransform& p : parts) {
        const glm::quat q = glm::normalize(p.rotation);
        // One sign for a rotation: w >= 0 (q and -q are the same rotation).
        const float s = q.w < 0.0f ? -1.0f : 1.0f;
        out.push_back(
            {{"position", {round7(p.position.x), round7(p.position.y), round7(p.position.z)}},
             {"rotation", {round7(s * q.w), round7(s * q.x), round7(s * q.y), round7(s * q.z)}}});
    }
    return out;
}

nlohmann::json makePoseVectors(const MotionLibrary& library) {
    nlohmann::json cases = nlohmann::json::array();
    for (const PoseVectorCase& c : standardPoseVectorCases(library)) {
        nlohmann::json segments = nlohmann::json::array();
        for (const MotionSegment& s : c.segments) {
            segments.push_back({{"clip", s.clip},
                                {"start_time_s", s.start_time_s},
                                {"x", s.placement.position.x},
                                {"z", s.placement.position.y},
                                {"yaw", s.placement.yaw}});
        }
        cases.push_back({{"name", c.name},
                         {"segments", segments},
                         {"time_s", c.time_s},
                         {"parts", evaluatePoseVector(library, c)}});
    }
    return {{"format", "feint-pose-vectors"},
            {"version", 1},
            {"library", "scenarios/motions/default.json"},
            {"tolerance", {{"position_m", 1e-4}, {"rotation", 1e-4}}},
            {"parts_order", "BodyPart index order (server/motion/BodyPart.h)"},
            {"cases", cases}};
}

}  // namespace feint::motion
