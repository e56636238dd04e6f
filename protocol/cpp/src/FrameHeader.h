#pragma once

#include "protocol/DecodeLimits.h"
#include "protocol/ProtocolError.h"

#include "ByteOrder.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace feint::protocol::binary {

/// Every binary frame starts the same way (the tables of protocol/README.md's pose snapshots,
/// continuations, rocket events and predicted poses): the magic 'F', its kind, the kind's
/// format version, a byte of flags, then its time (u32 ms); what follows is the kind's own.
inline constexpr std::uint8_t kMagic = 0x46;  // 'F'
inline constexpr std::uint8_t kKindPose = 0x01;
inline constexpr std::uint8_t kKindContinuations = 0x02;
inline constexpr std::uint8_t kKindRockets = 0x03;
inline constexpr std::size_t kHeaderBytes = 8;

/// Appends the header of a frame of `kind` and `format` with `flags`, at `time_ms`.
inline void putHeader(std::string& out, std::uint8_t kind, std::uint8_t format, std::uint8_t flags,
                      std::uint32_t time_ms) {
    out.push_back(static_cast<char>(kMagic));
    out.push_back(static_cast<char>(kind));
    out.push_back(static_cast<char>(format));
    out.push_back(static_cast<char>(flags));
    bytes::putU32(out, time_ms);
}

/// What a kind of frame asks of a frame's size and header, and how its refusals read.
struct HeaderRules {
    std::uint8_t kind = 0;
    std::uint8_t format = 0;
    std::uint8_t flags = 0;     ///< the flag bits the kind defines; the others must be 0
    std::size_t min_bytes = 0;  ///< the shortest frame of the kind
    const char* too_short = "";
    const char* other_kind = "";
    const char* other_format = "";
    const char* other_flags = "flags must be 0";
};

/// Why a frame's size or header does not do for `rules` (frame_too_large past the limits,
/// bad_binary for a frame too short or of another magic or kind, unsupported_version for
/// another format, bad_value for a flag the kind does not define); nullopt when they do.
inline std::optional<ProtocolError> checkHeader(std::string_view in, const DecodeLimits& limits,
                                                const HeaderRules& rules) {
    if (in.size() > limits.max_frame_bytes) {
        return ProtocolError{"frame_too_large",
                             "frame of " + std::to_string(in.size()) + " bytes exceeds " +
                                 std::to_string(limits.max_frame_bytes),
                             ""};
    }
    if (in.size() < rules.min_bytes || in.size() < kHeaderBytes) {
        return ProtocolError{"bad_binary", rules.too_short, ""};
    }
    if (static_cast<std::uint8_t>(in[0]) != kMagic) {
        return ProtocolError{"bad_binary", "not a Feint binary frame", "/magic"};
    }
    if (static_cast<std::uint8_t>(in[1]) != rules.kind) {
        return ProtocolError{"bad_binary", rules.other_kind, "/kind"};
    }
    if (static_cast<std::uint8_t>(in[2]) != rules.format) {
        return ProtocolError{"unsupported_version", rules.other_format, "/version"};
    }
    if ((static_cast<std::uint8_t>(in[3]) & ~rules.flags) != 0) {
        return ProtocolError{"bad_value", rules.other_flags, "/flags"};
    }
    return std::nullopt;
}

/// A header's flags and time (after checkHeader).
inline std::uint8_t flagsOf(std::string_view in) {
    return static_cast<std::uint8_t>(in[3]);
}
inline std::uint32_t timeOf(std::string_view in) {
    return bytes::getU32(in, 4);
}

}  // namespace feint::protocol::binary
