#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace feint::motion {

/// The 16 body parts of the avatar, each carrying one collision box. The neck is part of the
/// head's box (the thesis counts 16 boxes; head + neck + 14 others would be 17).
enum class BodyPart : std::uint8_t {
    Pelvis,
    Abdomen,
    Chest,
    Head,
    UpperArmLeft,
    ForearmLeft,
    HandLeft,
    UpperArmRight,
    ForearmRight,
    HandRight,
    ThighLeft,
    ShinLeft,
    FootLeft,
    ThighRight,
    ShinRight,
    FootRight,
};

/// Number of body parts (and of collision boxes) of an avatar.
inline constexpr std::size_t kBodyPartCount = 16;

/// Stable snake_case name of a part, as used in JSON, the protocol and the docs.
std::string_view bodyPartName(BodyPart part);

/// The part of a given name, if any.
std::optional<BodyPart> bodyPartFromName(std::string_view name);

/// Index of a part into per-part arrays.
constexpr std::size_t index(BodyPart part) {
    return static_cast<std::size_t>(part);
}

/// Every part in index order, for loops.
constexpr std::array<BodyPart, kBodyPartCount> kAllBodyParts = {
    BodyPart::Pelvis,       BodyPart::Abdomen,     BodyPart::Chest,     BodyPart::Head,
    BodyPart::UpperArmLeft, BodyPart::ForearmLeft, BodyPart::HandLeft,  BodyPart::UpperArmRight,
    BodyPart::ForearmRight, BodyPart::HandRight,   BodyPart::ThighLeft, BodyPart::ShinLeft,
    BodyPart::FootLeft,     BodyPart::ThighRight,  BodyPart::ShinRight, BodyPart::FootRight,
};

}  // namespace feint::motion
