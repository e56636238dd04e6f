#include "SyntheticLibrary.h"

#include "motion/PlacedPose.h"

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace feint::test {
namespace {

struct Spec {
    const char* name;
    int frames;
    std::vector<int> next;
    float forward_m_per_frame;  // along +Z in the clip's frame
    float side_m_per_frame;     // along +X (the avatar's left)
    float turn_deg;             // over the clip, positive to the left
    float root_height_m;        // pelvis height
    int inverse_of;
};

const std::vector<int> kStandNext = {1, 6, 7, 13, 15, 19, 20, 21, 22};

}  // namespace

motion::MotionLibrary syntheticLibrary() {
    const std::vector<Spec> specs = {
        {"Stop to Walk", 46, {2, 3, 8, 9, 10}, 0.025f, 0, 0, 0.95f, 0},
        {"Walk forward 1", 21, {3, 4}, 0.045f, 0, 0, 0.95f, 0},
        {"Walk forward 2", 26, {2, 5, 8, 9, 10}, 0.045f, 0, 0, 0.95f, 0},
        {"Walk_forward1 to Stop", 42, kStandNext, 0.02f, 0, 0, 0.95f, 0},
        {"Walk_forward2 to Stop", 47, kStandNext, 0.02f, 0, 0, 0.95f, 0},
        {"Turn left in place", 54, kStandNext, 0, 0, 90, 0.95f, 0},
        {"Turn right in place", 44, kStandNext, 0, 0, -90, 0.95f, 0},
        {"Walk left 45", 47, {2, 5, 8, 9, 10}, 0.04f, 0, 45, 0.95f, 0},
        {"Walk right 45", 50, {2, 5, 8, 9, 10}, 0.04f, 0, -45, 0.95f, 0},
        {"Walk to Crawl", 57, {11, 12, 14}, 0.015f, 0, 0, 0.5f, 0},
        {"Crawl forward", 55, {11, 12, 14}, 0.015f, 0, 0, 0.5f, 0},
        {"Crawl to Walk", 35, {3, 4}, 0.015f, 0, 0, 0.95f, 0},
        {"Stand", 20, kStandNext, 0, 0, 0, 0.95f, 0},
        {"Crawl", 30, {11, 12, 14}, 0, 0, 0, 0.5f, 0},
        {"Inverse of Walk_forward1 to Stop", 42, {16}, 0, 0, 0, 0.95f, 4},
        {"Inverse of Walk_forward1", 21, {17, 18}, 0, 0, 0, 0.95f, 2},
        {"Inverse of Walk_forward2", 26, {16}, 0, 0, 0, 0.95f, 3},
        {"Inverse of Stop to Walk", 46, kStandNext, 0, 0, 0, 0.95f, 1},
        {"Walk sideway left", 40, kStandNext, 0, 0.02f, 0, 0.95f, 0},
        {"Walk sideway right", 40, kStandNext, 0, -0.02f, 0, 0.95f, 0},
        {"Hand spring back", 60, kStandNext, -0.03f, 0, 0, 0.95f, 0},
        {"Flip turn 90", 128, kStandNext, 0.01f, 0, 90, 0.95f, 0},
    };
    std::vector<motion::Clip> clips;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const Spec& s = specs[i];
        motion::Clip clip;
        clip.id = static_cast<int>(i) + 1;
        clip.name = s.name;
        clip.next = s.next;
        clip.preference = 1.0f;
        clip.inverse_of = s.inverse_of;
        if (s.inverse_of == 0) {
            glm::vec2 at(0.0f);
            for (int f = 0; f < s.frames; ++f) {
                const float u = static_cast<float>(f) / static_cast<float>(s.frames - 1);
                const float yaw = glm::radians(s.turn_deg) * u;
                motion::Pose pose;
                pose.root = {at.x, s.root_height_m, at.y};
                pose.rotations[0] = motion::yawRotation(yaw);
                const float swing = 0.4f * std::sin(6.2831853f * u);
                pose.rotations[motion::index(motion::BodyPart::UpperArmLeft)] =
                    glm::angleAxis(swing, glm::vec3(1.0f, 0.0f, 0.0f));
                pose.rotations[motion::index(motion::BodyPart::UpperArmRight)] =
                    glm::angleAxis(-swing, glm::vec3(1.0f, 0.0f, 0.0f));
                clip.frames.push_back(pose);
                // Move in the heading of this frame.
                const motion::Placement p{at, yaw};
                const glm::vec3 step = p.rotate({s.side_m_per_frame, 0.0f, s.forward_m_per_frame});
                at += glm::vec2(step.x, step.z);
            }
        } else {
            clip.frames.resize(static_cast<std::size_t>(s.frames));
        }
        clips.push_back(std::move(clip));
    }
    return motion::MotionLibrary(30.0f, 2, std::move(clips));
}

}  // namespace feint::test
