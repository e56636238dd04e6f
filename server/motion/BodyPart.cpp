#include "motion/BodyPart.h"

namespace feint::motion {
namespace {

constexpr std::array<std::string_view, kBodyPartCount> kNames = {
    "pelvis",    "abdomen",         "chest",         "head",       "upper_arm_left", "forearm_left",
    "hand_left", "upper_arm_right", "forearm_right", "hand_right", "thigh_left",     "shin_left",
    "foot_left", "thigh_right",     "shin_right",    "foot_right",
};

}  // namespace

std::string_view bodyPartName(BodyPart part) {
    return kNames[index(part)];
}

std::optional<BodyPart> bodyPartFromName(std::string_view name) {
    for (BodyPart part : kAllBodyParts) {
        if (kNames[index(part)] == name) {
            return part;
        }
    }
    return std::nullopt;
}

}  // namespace feint::motion
