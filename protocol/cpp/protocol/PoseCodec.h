#pragma once

#include "protocol/DecodeLimits.h"
#include "protocol/PoseSnapshot.h"
#include "protocol/ProtocolError.h"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

namespace feint::protocol {

/// Bytes of a pose frame's header.
inline constexpr std::size_t kPoseHeaderBytes = 34;
/// Bytes per avatar in a pose frame: id (2) + root (3 x 2) + 16 rotations (4 each).
inline constexpr std::size_t kPoseAvatarBytes = 72;

/// A decoded pose frame, or why it was refused.
using PoseDecodeResult = std::variant<PoseSnapshot, ProtocolError>;

/// Encodes a snapshot as one binary frame (layout in protocol/README.md, "Sampled poses").
/// Root positions are clamped into the bounds; rotations are normalised (a zero or non-finite
/// quaternion is sent as the identity).
std::string encodePoseSnapshot(const PoseSnapshot& snapshot);

/// Decodes and validates a binary pose frame. Never throws.
PoseDecodeResult decodePoseSnapshot(std::string_view bytes,
                                    const DecodeLimits& limits = kServerLimits);

/// Packs a unit quaternion as "smallest three": 2 bits for the index of the largest component
/// (x, y, z, w = 0..3), then the other three in order, 10 bits each. Exposed for tests.
std::uint32_t packRotation(const glm::quat& rotation);
/// Unpacks a rotation packed by packRotation; false if the bits are not a valid rotation.
bool unpackRotation(std::uint32_t bits, glm::quat& rotation);

/// The plain-JSON meaning of a snapshot, as in protocol/vectors/pose.json.
nlohmann::json toMeaning(const PoseSnapshot& snapshot);
/// A snapshot from its meaning (the inverse of toMeaning). Never throws.
PoseDecodeResult poseSnapshotFromMeaning(const nlohmann::json& meaning);

}  // namespace feint::protocol
