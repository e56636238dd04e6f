#include "motion/ClipWarp.h"

#include "motion/ClipAnalysis.h"
#include "motion/ForwardKinematics.h"
#include "motion/PlacedPose.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace feint::motion {
namespace {

constexpr float kDegree = 0.017453293f;

/// A direction of a clip's frame turned by a yaw, as a placement turns its local frame.
glm::vec3 turned(const glm::vec3& v, float yaw) {
    return PlacementTransform(Placement{glm::vec2(0.0f), yaw}).rotate(v);
}

/// The shortest rotation taking direction a to direction b.
glm::quat rotationBetween(const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 u = glm::normalize(a);
    const glm::vec3 v = glm::normalize(b);
    const float d = glm::dot(u, v);
    if (d > 1.0f - 1e-7f) {
        return {1.0f, 0.0f, 0.0f, 0.0f};
    }
    if (d < -1.0f + 1e-6f) {
        // Opposite: half a turn about any axis across them.
        glm::vec3 axis = glm::cross(u, glm::vec3(1.0f, 0.0f, 0.0f));
        if (glm::dot(axis, axis) < 1e-6f) {
            axis = glm::cross(u, glm::vec3(0.0f, 1.0f, 0.0f));
        }
        return glm::angleAxis(3.14159265f, glm::normalize(axis));
    }
    const glm::vec3 c = glm::cross(u, v);
    return glm::normalize(glm::quat(1.0f + d, c.x, c.y, c.z));
}

/// The warp's share at a frame: a smoothstep from 0 at frame 0 to 1 at `end_frame`.
float share(int frame, int end_frame) {
    const float u =
        std::clamp(static_cast<float>(frame) / static_cast<float>(end_frame), 0.0f, 1.0f);
    return u * u * (3.0f - 2.0f * u);
}

/// The change of ground the warp makes at one frame: a point p of the recorded frame goes to
/// to + turned(p - from, yaw), on the ground plane.
struct GroundShift {
    glm::vec2 from{0.0f};
    glm::vec2 to{0.0f};
    float yaw = 0.0f;

    glm::vec3 apply(const glm::vec3& p) const {
        const glm::vec3 r = turned({p.x - from.x, p.y, p.z - from.y}, yaw);
        return {r.x + to.x, r.y, r.z + to.y};
    }
};

/// Moves the ankle of one leg of a pose to `ankle` and turns its foot by `foot_yaw` about the
/// vertical, bending hip and knee in the leg's own plane (two bones: thigh and shin).
void reachWithLeg(const Skeleton& skeleton, Pose& pose, int side, const glm::vec3& ankle,
                  float foot_yaw) {
    const std::size_t thigh = index(side == 0 ? BodyPart::ThighLeft : BodyPart::ThighRight);
    const std::size_t shin = index(side == 0 ? BodyPart::ShinLeft : BodyPart::ShinRight);
    const std::size_t foot = index(side == 0 ? BodyPart::FootLeft : BodyPart::FootRight);
    const std::size_t pelvis = static_cast<std::size_t>(skeleton.parts[thigh].parent);
    const PartTransforms t = forwardKinematics(skeleton, pose);
    const glm::vec3 hip = t[thigh].position;
    const glm::vec3 knee = t[shin].position;
    const glm::vec3 heel = t[foot].position;
    const float l1 = glm::length(knee - hip);
    const float l2 = glm::length(heel - knee);
    const glm::vec3 to_target = ankle - hip;
    const float reach =
        std::clamp(glm::length(to_target), std::fabs(l1 - l2) + 1e-4f, l1 + l2 - 1e-4f);
    const glm::vec3 u = glm::normalize(to_target);
    // The knee is a hinge about the thigh's lateral axis and bends forward: it goes across the
    // new line on the side the hinge gives.
    const glm::vec3 hinge = t[thigh].rotation * glm::vec3(1.0f, 0.0f, 0.0f);
    const glm::vec3 side_dir = glm::normalize(glm::cross(u, hinge - glm::dot(hinge, u) * u));
    const float cos_hip =
        std::clamp((l1 * l1 + reach * reach - l2 * l2) / (2.0f * l1 * reach), -1.0f, 1.0f);
    const float sin_hip = std::sqrt(std::max(0.0f, 1.0f - cos_hip * cos_hip));
    const glm::vec3 new_knee = hip + l1 * (cos_hip * u + sin_hip * side_dir);
    const glm::vec3 new_ankle = hip + reach * u;

    const glm::quat thigh_world = rotationBetween(knee - hip, new_knee - hip) * t[thigh].rotation;
    const glm::quat shin_carried = thigh_world * pose.rotations[shin];
    const glm::vec3 shin_bone = shin_carried * skeleton.parts[foot].joint_offset;
    const glm::quat shin_world = rotationBetween(shin_bone, new_ankle - new_knee) * shin_carried;
    const glm::quat foot_world = yawRotation(foot_yaw) * t[foot].rotation;
    pose.rotations[thigh] = glm::normalize(glm::inverse(t[pelvis].rotation) * thigh_world);
    pose.rotations[shin] = glm::normalize(glm::inverse(thigh_world) * shin_world);
    pose.rotations[foot] = glm::normalize(glm::inverse(shin_world) * foot_world);
}

/// Where each foot is held, frame by frame: the offset of its ankle from where the warped body
/// carries it, and its extra yaw.
struct FootHold {
    std::vector<glm::vec3> offset;
    std::vector<float> yaw;
};

}  // namespace

std::string ClipWarp::describe() const {
    char text[64];
    if (stride != 1.0f) {
        std::snprintf(text, sizeof text, "stride %d%%",
                      static_cast<int>(std::lround(stride * 100)));
    } else if (drift_m != 0.0f) {
        std::snprintf(text, sizeof text, "drift %s %.2f m", drift_m > 0 ? "left" : "right",
                      static_cast<double>(std::fabs(drift_m)));
    } else if (turn_rad != 0.0f) {
        std::snprintf(text, sizeof text, "turn %s %d deg", turn_rad > 0 ? "left" : "right",
                      static_cast<int>(std::lround(std::fabs(turn_rad) / kDegree)));
    } else {
        std::snprintf(text, sizeof text, "as recorded");
    }
    return text;
}

std::vector<ClipWarp> standardWarps() {
    return {{0.85f, 0.0f, 0.0f}, {1.15f, 0.0f, 0.0f},           {1.0f, 0.1f, 0.0f},
            {1.0f, -0.1f, 0.0f}, {1.0f, 0.0f, 10.0f * kDegree}, {1.0f, 0.0f, -10.0f * kDegree}};
}

bool warpable(const Clip& clip, const Skeleton& skeleton, int end_frame) {
    if (end_frame < 2 || end_frame >= clip.frameCount()) {
        return false;
    }
    const std::vector<PartBoxes> boxes = clipBoxes(clip, skeleton);
    for (const PartBoxes& b : boxes) {
        const float left = b[index(BodyPart::FootLeft)].min.y;
        const float right = b[index(BodyPart::FootRight)].min.y;
        if (std::min(left, right) > 0.05f) {
            return false;  // in the air
        }
        if (std::min(b[index(BodyPart::HandLeft)].min.y, b[index(BodyPart::HandRight)].min.y) <
            0.1f) {
            return false;  // a hand on the ground
        }
    }
    for (const Stance& s : footStances(clip, skeleton)) {
        if (s.first == 0 && s.last >= end_frame) {
            return false;
        }
    }
    return true;
}

std::vector<Pose> warpedFrames(const Clip& clip, const Skeleton& skeleton, const ClipWarp& warp,
                               int end_frame) {
    const int count = clip.frameCount();
    // The warped ground path: each frame's recorded step, scaled and turned by the warp's
    // share so far, plus the drift's share.
    std::vector<GroundShift> shift(static_cast<std::size_t>(count));
    glm::vec2 at = clip.ground[0].position;
    // The drift goes across the way the clip moves (a side step's drift moves the body forward
    // or back), or to the figure's left when it stays about where it is.
    const glm::vec2 travel =
        clip.ground[static_cast<std::size_t>(end_frame)].position - clip.ground[0].position;
    constexpr float kStillM = 0.05f;
    const glm::vec2 across = glm::length(travel) > kStillM
                                 ? glm::normalize(glm::vec2(travel.y, -travel.x))
                                 : glm::vec2(1.0f, 0.0f);
    for (int i = 0; i < count; ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        const float w = share(i, end_frame);
        if (i > 0) {
            const float w_mid = 0.5f * (w + share(i - 1, end_frame));
            const glm::vec2 step = clip.ground[k].position - clip.ground[k - 1].position;
            const glm::vec3 s = turned({step.x, 0.0f, step.y}, warp.turn_rad * w_mid);
            at += warp.stride * glm::vec2(s.x, s.z) +
                  warp.drift_m * (w - share(i - 1, end_frame)) * across;
        }
        shift[k] = {clip.ground[k].position, at, warp.turn_rad * w};
    }
    std::vector<Pose> frames = clip.frames;
    for (int i = 0; i < count; ++i) {
        const GroundShift& g = shift[static_cast<std::size_t>(i)];
        Pose& pose = frames[static_cast<std::size_t>(i)];
        pose.root = g.apply(pose.root);
        pose.rotations[0] = glm::normalize(yawRotation(g.yaw) * pose.rotations[0]);
    }

    // Each stance is held where the warp puts it at one frame: its middle, or frame 0 when it
    // began before the clip (the predecessor holds it there), or end_frame when it lasts into
    // the successor (which starts there).
    std::vector<PartTransforms> recorded;
    recorded.reserve(static_cast<std::size_t>(count));
    for (const Pose& pose : clip.frames) {
        recorded.push_back(forwardKinematics(skeleton, pose));
    }
    const std::vector<Stance> stances = footStances(clip, skeleton);
    for (int side = 0; side < 2; ++side) {
        const BodyPart foot = side == 0 ? BodyPart::FootLeft : BodyPart::FootRight;
        const std::size_t p = index(foot);
        FootHold hold{std::vector<glm::vec3>(static_cast<std::size_t>(count), glm::vec3(0.0f)),
                      std::vector<float>(static_cast<std::size_t>(count), 0.0f)};
        std::vector<bool> held(static_cast<std::size_t>(count), false);
        for (const Stance& s : stances) {
            if (s.foot != foot) {
                continue;
            }
            const int at_frame = s.first == 0          ? 0
                                 : s.last >= end_frame ? end_frame
                                                       : (s.first + s.last) / 2;
            const GroundShift& c = shift[static_cast<std::size_t>(at_frame)];
            for (int i = s.first; i <= s.last; ++i) {
                const std::size_t k = static_cast<std::size_t>(i);
                const glm::vec3 ankle = recorded[k][p].position;
                hold.offset[k] = c.apply(ankle) - shift[k].apply(ankle);
                hold.yaw[k] = c.yaw - shift[k].yaw;
                held[k] = true;
            }
        }
        // Between holds the offset moves from one to the next. Frame 0 and end_frame are
        // holds of no offset unless a stance holds them (the predecessor and the successor
        // play there as the body goes); past the last hold the foot goes with the body.
        held[0] = true;
        held[static_cast<std::size_t>(end_frame)] = true;
        int previous = 0;
        for (int i = 1; i < count; ++i) {
            if (!held[static_cast<std::size_t>(i)]) {
                continue;
            }
            const std::size_t a = static_cast<std::size_t>(previous);
            const std::size_t b = static_cast<std::size_t>(i);
            for (int f = previous + 1; f < i; ++f) {
                const float t = static_cast<float>(f - previous) / static_cast<float>(i - previous);
                hold.offset[static_cast<std::size_t>(f)] =
                    hold.offset[a] + t * (hold.offset[b] - hold.offset[a]);
                hold.yaw[static_cast<std::size_t>(f)] =
                    hold.yaw[a] + t * (hold.yaw[b] - hold.yaw[a]);
            }
            previous = i;
        }
        for (int i = 0; i < count; ++i) {
            const std::size_t k = static_cast<std::size_t>(i);
            if (glm::length(hold.offset[k]) < 1e-6f && std::fabs(hold.yaw[k]) < 1e-7f) {
                continue;
            }
            Pose& pose = frames[k];
            const glm::vec3 carried = shift[k].apply(recorded[k][p].position);
            reachWithLeg(skeleton, pose, side, carried + hold.offset[k], hold.yaw[k]);
        }
    }
    return frames;
}

}  // namespace feint::motion
