#include "motion/synth/ContactAnchor.h"

#include "motion/ForwardKinematics.h"

#include <array>
#include <cstddef>

namespace feint::motion::synth {
namespace {

constexpr std::array<BodyPart, 4> kEnds{BodyPart::HandLeft, BodyPart::HandRight, BodyPart::FootLeft,
                                        BodyPart::FootRight};
constexpr std::size_t kCorners = kEnds.size() * 8;

/// The 8 corners of each hand and foot box, placed by the pose.
std::array<glm::vec3, kCorners> endCorners(const Skeleton& skeleton, const Pose& pose) {
    const PartTransforms placed = forwardKinematics(skeleton, pose);
    std::array<glm::vec3, kCorners> out{};
    std::size_t k = 0;
    for (const BodyPart part : kEnds) {
        const PartDefinition& def = skeleton.parts[static_cast<std::size_t>(part)];
        const PartTransform& t = placed[static_cast<std::size_t>(part)];
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 sign{(c & 1) != 0 ? 1.0f : -1.0f, (c & 2) != 0 ? 1.0f : -1.0f,
                                 (c & 4) != 0 ? 1.0f : -1.0f};
            out[k++] = t.position + t.rotation * (def.box_center + sign * def.box_half);
        }
    }
    return out;
}

}  // namespace

void anchorContacts(std::vector<Pose>& frames, const Skeleton& skeleton, float contact_m) {
    if (frames.size() < 2 || contact_m <= 0.0f) {
        return;
    }
    glm::vec2 offset{0.0f};    // from the keyed ground path to the one played
    glm::vec2 velocity{0.0f};  // the played root's ground motion over the last frame
    std::array<glm::vec3, kCorners> before = endCorners(skeleton, frames.front());
    for (std::size_t f = 1; f < frames.size(); ++f) {
        const glm::vec2 last{frames[f - 1].root.x, frames[f - 1].root.z};
        Pose& pose = frames[f];
        pose.root.x += offset.x;
        pose.root.z += offset.y;
        std::array<glm::vec3, kCorners> now = endCorners(skeleton, pose);
        glm::vec2 slid{0.0f};
        float weight = 0.0f;
        for (std::size_t k = 0; k < kCorners; ++k) {
            if (before[k].y >= contact_m || now[k].y >= contact_m) {
                continue;
            }
            const float w = (contact_m - std::max(before[k].y, now[k].y)) / contact_m;
            slid += w * glm::vec2(now[k].x - before[k].x, now[k].z - before[k].z);
            weight += w;
        }
        // On the ground the root moves back by what the contacts slid; in the air it keeps
        // the motion it left the ground with.
        const glm::vec2 correction =
            weight > 0.0f ? -slid / weight : last + velocity - glm::vec2(pose.root.x, pose.root.z);
        offset += correction;
        pose.root.x += correction.x;
        pose.root.z += correction.y;
        for (glm::vec3& corner : now) {
            corner.x += correction.x;
            corner.z += correction.y;
        }
        velocity = glm::vec2(pose.root.x, pose.root.z) - last;
        before = now;
    }
}

}  // namespace feint::motion::synth
