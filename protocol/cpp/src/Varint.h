#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

namespace feint::protocol::varint {

/// Unsigned LEB128 varints and zigzag signs, as binary frames carry them (protocol/README.md,
/// "Segment continuations"): 7 bits a byte, low bits first, at most 5 bytes, shortest form.
inline void put(std::string& out, std::uint32_t v) {
    while (v >= 0x80) {
        out.push_back(static_cast<char>((v & 0x7f) | 0x80));
        v >>= 7;
    }
    out.push_back(static_cast<char>(v));
}

inline std::uint32_t zigzag(std::int32_t v) {
    return (static_cast<std::uint32_t>(v) << 1) ^ static_cast<std::uint32_t>(v >> 31);
}

inline std::int64_t unzigzag(std::uint32_t v) {
    return static_cast<std::int64_t>(v >> 1) ^ -static_cast<std::int64_t>(v & 1);
}

/// Reads a varint of at most 5 bytes (32 bits) at `at`, in its shortest form; false (and `at`
/// anywhere) when the bytes are not one.
inline bool get(std::string_view in, std::size_t& at, std::uint32_t& v) {
    std::uint64_t value = 0;
    for (int i = 0; i < 5; ++i) {
        if (at >= in.size()) {
            return false;
        }
        const auto byte = static_cast<std::uint8_t>(in[at++]);
        value |= static_cast<std::uint64_t>(byte & 0x7f) << (7 * i);
        if ((byte & 0x80) == 0) {
            if (i > 0 && byte == 0) {
                return false;  // a longer form than needed
            }
            if (value > std::numeric_limits<std::uint32_t>::max()) {
                return false;
            }
            v = static_cast<std::uint32_t>(value);
            return true;
        }
    }
    return false;
}

}  // namespace feint::protocol::varint
