#pragma once

#include "protocol/DecodeLimits.h"
#include "protocol/ProtocolError.h"
#include "protocol/WireTypes.h"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace feint::protocol {

/// A segment that follows the one before it (protocol version 3): avatar `avatar` plays `clip`
/// next, from where and when its current chain of segments ends. The start is sent only to
/// name that end (and to check it): the client takes the segment whose successor starts at
/// the frame's time plus `start_offset_ms` (within 2 ms), and appends `clip` there, at that
/// segment's successor placement and with the library's blend.
struct SegmentContinuation {
    AvatarId avatar = 0;
    int clip = 0;             ///< clip id in the motion library, 0..65535
    int start_offset_ms = 0;  ///< the start, ms after the frame's time (±600 000)
};

/// One tick's continuations: a binary frame of kind 2 (protocol/README.md, "Segment
/// continuations"), sent before the tick's `events` to sessions of version 3.
struct ContinuationFrame {
    std::uint32_t time_ms = 0;  ///< the tick's server time (the `t` of its events)
    /// Ordered by avatar, and by start within one avatar.
    std::vector<SegmentContinuation> continuations;
};

/// Bytes of a continuation frame's fixed header (magic, kind, format, flags, time).
inline constexpr std::size_t kContinuationHeaderBytes = 8;
/// The format version of continuation frames (byte 2).
inline constexpr int kContinuationFrameVersion = 1;

using ContinuationDecodeResult = std::variant<ContinuationFrame, ProtocolError>;

/// Encodes a frame; its continuations must be in the frame's order (by avatar, then start).
std::string encodeContinuations(const ContinuationFrame& frame);

/// Decodes and validates a continuation frame. Never throws.
ContinuationDecodeResult decodeContinuations(std::string_view bytes,
                                             const DecodeLimits& limits = kServerLimits);

/// The kind byte (offset 1) of a Feint binary frame, or -1 if it is not one (too short or
/// another magic): 1 for pose snapshots, 2 for continuations, 3 for rocket events.
int binaryFrameKind(std::string_view bytes);

/// The plain-JSON meaning of a frame, as in protocol/vectors/continuations.json.
nlohmann::json toMeaning(const ContinuationFrame& frame);
/// A frame from its meaning (the inverse of toMeaning). Never throws.
ContinuationDecodeResult continuationsFromMeaning(const nlohmann::json& meaning);

}  // namespace feint::protocol
