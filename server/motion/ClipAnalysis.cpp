#include "motion/ClipAnalysis.h"

#include "motion/PlacedPose.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace feint::motion {
namespace {

constexpr float kDegreesPerRadian = 57.29577951308232f;

}  // namespace

std::vector<PartBoxes> clipBoxes(const Clip& clip, const Skeleton& skeleton) {
    std::vector<PartBoxes> out;
    out.reserve(clip.frames.size());
    for (const Pose& pose : clip.frames) {
        out.push_back(partBoxes(skeleton, forwardKinematics(skeleton, pose)));
    }
    return out;
}

float largestPartStep(const PartBoxes& a, const PartBoxes& b) {
    float most = 0.0f;
    for (std::size_t i = 0; i < kBodyPartCount; ++i) {
        most = std::max(most, glm::length(a[i].center() - b[i].center()));
    }
    return most;
}

ClipMeasures measureClip(const Clip& clip, float fps, const Skeleton& skeleton) {
    ClipMeasures m;
    if (clip.frames.empty()) {
        return m;
    }
    m.duration_s = clip.frameCount() / static_cast<double>(fps);
    const Placement start = groundOf(clip.frames.front());
    const Placement end = start.relativeOf(groundOf(clip.frames.back()));
    m.forward_m = end.position.y;
    m.lateral_m = end.position.x;
    m.turn_deg = end.yaw * kDegreesPerRadian;

    const std::vector<PartBoxes> boxes = clipBoxes(clip, skeleton);
    m.max_height_m = -1e30f;
    m.min_height_m = 1e30f;
    m.min_width_m = 1e30f;
    m.max_feet_clearance_m = -1e30f;
    for (std::size_t f = 0; f < boxes.size(); ++f) {
        Aabb all = Aabb::empty();
        for (const Aabb& box : boxes[f]) {
            all.merge(box);
        }
        m.max_height_m = std::max(m.max_height_m, all.max.y);
        m.min_height_m = std::min(m.min_height_m, all.min.y);
        m.max_depth_m = std::max(m.max_depth_m, all.extent().z);
        m.min_width_m = std::min(m.min_width_m, all.extent().x);
        const float feet = std::min(boxes[f][index(BodyPart::FootLeft)].min.y,
                                    boxes[f][index(BodyPart::FootRight)].min.y);
        m.max_feet_clearance_m = std::max(m.max_feet_clearance_m, feet);
        if (f > 0) {
            m.max_part_step_m =
                std::max(m.max_part_step_m, largestPartStep(boxes[f - 1], boxes[f]));
        }
    }
    return m;
}

std::vector<Stance> footStances(const Clip& clip, const Skeleton& skeleton, float contact_m) {
    const std::vector<PartBoxes> boxes = clipBoxes(clip, skeleton);
    std::vector<Stance> out;
    for (BodyPart foot : {BodyPart::FootLeft, BodyPart::FootRight}) {
        const std::size_t p = index(foot);
        int first = -1;
        glm::vec3 anchor{0.0f};
        for (int f = 0; f <= static_cast<int>(boxes.size()); ++f) {
            const bool down = f < static_cast<int>(boxes.size()) &&
                              boxes[static_cast<std::size_t>(f)][p].min.y <= contact_m;
            if (down && first < 0) {
                first = f;
                anchor = boxes[static_cast<std::size_t>(f)][p].center();
                out.push_back({foot, f, f, 0.0f});
            } else if (down) {
                const glm::vec3 c = boxes[static_cast<std::size_t>(f)][p].center();
                const float slide = glm::length(glm::vec2(c.x - anchor.x, c.z - anchor.z));
                out.back().last = f;
                out.back().drift_m = std::max(out.back().drift_m, slide);
            } else {
                first = -1;
            }
        }
    }
    return out;
}

}  // namespace feint::motion
