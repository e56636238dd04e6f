#include "motion/Skeleton.h"

namespace feint::motion {
namespace {

Skeleton makeStandard() {
    Skeleton s;
    auto set = [&s](BodyPart part, BodyPart parent, glm::vec3 offset, glm::vec3 center,
                    glm::vec3 half) {
        s.parts[index(part)] = {static_cast<int>(index(parent)), offset, center, half};
    };
    // Heights in the rest pose: hip joint 0.95 m, spine joint 1.05 m, chest joint 1.25 m,
    // neck base 1.50 m, top of head 1.75 m, shoulders 1.45 m, knees 0.47 m, ankles 0.07 m.
    s.parts[index(BodyPart::Pelvis)] = {
        -1, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0.16f, 0.09f, 0.10f}};
    set(BodyPart::Abdomen, BodyPart::Pelvis, {0.0f, 0.10f, 0.0f}, {0.0f, 0.10f, 0.0f},
        {0.15f, 0.10f, 0.10f});
    set(BodyPart::Chest, BodyPart::Abdomen, {0.0f, 0.20f, 0.0f}, {0.0f, 0.13f, 0.0f},
        {0.18f, 0.13f, 0.11f});
    set(BodyPart::Head, BodyPart::Chest, {0.0f, 0.25f, 0.0f}, {0.0f, 0.125f, 0.01f},
        {0.09f, 0.125f, 0.10f});
    for (int side = 0; side < 2; ++side) {
        const float x = side == 0 ? 1.0f : -1.0f;  // the figure's left is +X
        const BodyPart upper = side == 0 ? BodyPart::UpperArmLeft : BodyPart::UpperArmRight;
        const BodyPart fore = side == 0 ? BodyPart::ForearmLeft : BodyPart::ForearmRight;
        const BodyPart hand = side == 0 ? BodyPart::HandLeft : BodyPart::HandRight;
        const BodyPart thigh = side == 0 ? BodyPart::ThighLeft : BodyPart::ThighRight;
        const BodyPart shin = side == 0 ? BodyPart::ShinLeft : BodyPart::ShinRight;
        const BodyPart foot = side == 0 ? BodyPart::FootLeft : BodyPart::FootRight;
        set(upper, BodyPart::Chest, {x * 0.20f, 0.20f, 0.0f}, {0.0f, -0.15f, 0.0f},
            {0.05f, 0.15f, 0.05f});
        set(fore, upper, {0.0f, -0.30f, 0.0f}, {0.0f, -0.13f, 0.0f}, {0.04f, 0.13f, 0.04f});
        set(hand, fore, {0.0f, -0.26f, 0.0f}, {0.0f, -0.08f, 0.0f}, {0.025f, 0.08f, 0.04f});
        set(thigh, BodyPart::Pelvis, {x * 0.09f, -0.04f, 0.0f}, {0.0f, -0.22f, 0.0f},
            {0.07f, 0.22f, 0.07f});
        set(shin, thigh, {0.0f, -0.44f, 0.0f}, {0.0f, -0.20f, 0.0f}, {0.05f, 0.20f, 0.05f});
        set(foot, shin, {0.0f, -0.40f, 0.0f}, {0.0f, -0.04f, 0.05f}, {0.045f, 0.03f, 0.12f});
    }
    // Ankle at 0.95 - 0.04 - 0.44 - 0.40 = 0.07 m; foot box bottom at 0.07 - 0.04 - 0.03 = 0.
    s.standing_root_height = 0.95f;
    return s;
}

}  // namespace

const Skeleton& Skeleton::standard() {
    static const Skeleton skeleton = makeStandard();
    return skeleton;
}

}  // namespace feint::motion
