#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace feint::protocol::bytes {

/// Little-endian integers in binary frames (protocol/README.md): appended to `out`, read at `at`
/// (the caller has checked the length).
inline void putU16(std::string& out, std::uint32_t v) {
    out.push_back(static_cast<char>(v & 0xff));
    out.push_back(static_cast<char>((v >> 8) & 0xff));
}

inline void putU32(std::string& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i)
        out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

inline std::uint32_t getU16(std::string_view in, std::size_t at) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(in[at])) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(in[at + 1])) << 8;
}

inline std::uint32_t getU32(std::string_view in, std::size_t at) {
    return getU16(in, at) | getU16(in, at + 2) << 16;
}

}  // namespace feint::protocol::bytes
