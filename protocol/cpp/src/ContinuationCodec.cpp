#include "protocol/ContinuationCodec.h"

#include "FrameHeader.h"
#include "Varint.h"

#include <nlohmann/json.hpp>

#include <limits>

namespace feint::protocol {
namespace {

using varint::unzigzag;
using varint::zigzag;

constexpr binary::HeaderRules kContinuationRules{
    binary::kKindContinuations,
    static_cast<std::uint8_t>(kContinuationFrameVersion),
    0,
    kContinuationHeaderBytes + 1,
    "shorter than the continuation header",
    "not a continuation frame",
    "continuation frame of another format version"};
constexpr std::uint32_t kMaxClip = 65535;
constexpr std::uint32_t kMaxAvatar = 65535;
constexpr std::int64_t kMaxOffsetMs = 600000;

std::string path(std::size_t i, const char* field) {
    return "/continuations/" + std::to_string(i) + "/" + field;
}

ProtocolError error(std::string code, std::string message, std::string field) {
    return ProtocolError{std::move(code), std::move(message), std::move(field)};
}

}  // namespace

std::string encodeContinuations(const ContinuationFrame& frame) {
    std::string out;
    out.reserve(kContinuationHeaderBytes + 5 + 4 * frame.continuations.size());
    binary::putHeader(out, binary::kKindContinuations,
                      static_cast<std::uint8_t>(kContinuationFrameVersion), 0, frame.time_ms);
    varint::put(out, static_cast<std::uint32_t>(frame.continuations.size()));
    std::uint32_t avatar = 0;
    for (const SegmentContinuation& c : frame.continuations) {
        varint::put(out, c.avatar - avatar);
        avatar = c.avatar;
        varint::put(out, static_cast<std::uint32_t>(c.clip));
        varint::put(out, zigzag(c.start_offset_ms));
    }
    return out;
}

int binaryFrameKind(std::string_view in) {
    if (in.size() < 2 || static_cast<std::uint8_t>(in[0]) != binary::kMagic) {
        return -1;
    }
    return static_cast<std::uint8_t>(in[1]);
}

ContinuationDecodeResult decodeContinuations(std::string_view in, const DecodeLimits& limits) {
    if (const std::optional<ProtocolError> refused =
            binary::checkHeader(in, limits, kContinuationRules)) {
        return *refused;
    }
    ContinuationFrame frame;
    frame.time_ms = binary::timeOf(in);
    std::size_t at = kContinuationHeaderBytes;
    std::uint32_t count = 0;
    if (!varint::get(in, at, count)) {
        return error("bad_binary", "the count is not a varint", "/continuations");
    }
    // Every record takes 3 bytes at least: a count beyond what is left cannot be right.
    if (count > (in.size() - at) / 3) {
        return error("bad_binary",
                     "length does not match " + std::to_string(count) + " continuations",
                     "/continuations");
    }
    frame.continuations.reserve(count);
    std::uint32_t avatar = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
        std::uint32_t delta = 0;
        std::uint32_t clip = 0;
        std::uint32_t offset = 0;
        if (!varint::get(in, at, delta)) {
            return error("bad_binary", "not a varint", path(i, "avatar"));
        }
        if (delta > kMaxAvatar - avatar) {
            return error("out_of_range", "avatar id above 65535", path(i, "avatar"));
        }
        if (!varint::get(in, at, clip)) {
            return error("bad_binary", "not a varint", path(i, "clip"));
        }
        if (clip > kMaxClip) {
            return error("out_of_range", "clip id above 65535", path(i, "clip"));
        }
        if (!varint::get(in, at, offset)) {
            return error("bad_binary", "not a varint", path(i, "start_offset_ms"));
        }
        const std::int64_t dt = unzigzag(offset);
        if (dt < -kMaxOffsetMs || dt > kMaxOffsetMs) {
            return error("out_of_range", "start offset beyond ±600000 ms",
                         path(i, "start_offset_ms"));
        }
        avatar += delta;
        if (i > 0 && delta == 0 && dt <= frame.continuations.back().start_offset_ms) {
            return error("bad_value", "an avatar's continuations must start in order",
                         path(i, "start_offset_ms"));
        }
        frame.continuations.push_back(
            {static_cast<AvatarId>(avatar), static_cast<int>(clip), static_cast<int>(dt)});
    }
    if (at != in.size()) {
        return error("bad_binary", "bytes after the last continuation", "/continuations");
    }
    return frame;
}

nlohmann::json toMeaning(const ContinuationFrame& frame) {
    nlohmann::json list = nlohmann::json::array();
    for (const SegmentContinuation& c : frame.continuations) {
        list.push_back(
            {{"avatar", c.avatar}, {"clip", c.clip}, {"start_offset_ms", c.start_offset_ms}});
    }
    return {{"time_ms", frame.time_ms}, {"continuations", std::move(list)}};
}

ContinuationDecodeResult continuationsFromMeaning(const nlohmann::json& meaning) {
    const auto integer = [](const nlohmann::json& j, const char* key, std::int64_t lo,
                            std::int64_t hi, std::int64_t& out) {
        if (!j.is_object() || !j.contains(key) || !j[key].is_number_integer()) {
            return false;
        }
        out = j[key].get<std::int64_t>();
        return out >= lo && out <= hi;
    };
    ContinuationFrame frame;
    std::int64_t time_ms = 0;
    if (!integer(meaning, "time_ms", 0, std::numeric_limits<std::uint32_t>::max(), time_ms)) {
        return error("bad_value", "time_ms must be an unsigned 32-bit integer", "/time_ms");
    }
    frame.time_ms = static_cast<std::uint32_t>(time_ms);
    if (!meaning.contains("continuations") || !meaning["continuations"].is_array()) {
        return error("missing_field", "continuations must be a list", "/continuations");
    }
    const nlohmann::json& list = meaning["continuations"];
    for (std::size_t i = 0; i < list.size(); ++i) {
        std::int64_t avatar = 0;
        std::int64_t clip = 0;
        std::int64_t dt = 0;
        if (!integer(list[i], "avatar", 0, kMaxAvatar, avatar)) {
            return error("bad_value", "avatar must be 0..65535", path(i, "avatar"));
        }
        if (!integer(list[i], "clip", 0, kMaxClip, clip)) {
            return error("bad_value", "clip must be 0..65535", path(i, "clip"));
        }
        if (!integer(list[i], "start_offset_ms", -kMaxOffsetMs, kMaxOffsetMs, dt)) {
            return error("bad_value", "start_offset_ms must be within ±600000",
                         path(i, "start_offset_ms"));
        }
        if (i > 0) {
            const SegmentContinuation& last = frame.continuations.back();
            if (avatar < last.avatar || (avatar == last.avatar && dt <= last.start_offset_ms)) {
                return error("bad_value", "continuations must be ordered by avatar, then start",
                             path(i, "avatar"));
            }
        }
        frame.continuations.push_back(
            {static_cast<AvatarId>(avatar), static_cast<int>(clip), static_cast<int>(dt)});
    }
    return frame;
}

}  // namespace feint::protocol
