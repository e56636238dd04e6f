#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

// Private to the codec: the ranges and string rules of protocol/README.md, in one place.
namespace feint::protocol::detail {

/// Which characters a string field may hold.
enum class Charset {
    Text,   ///< any character but ASCII control characters (display names, messages)
    Ident,  ///< [A-Za-z0-9_.-] (room and scene names)
    Code,   ///< [a-z0-9_] (error codes, operation names)
    Token,  ///< printable ASCII without space (tokens, URLs)
};

/// Length (in UTF-8 bytes) and characters of a string field.
struct StringRule {
    std::size_t min_bytes = 1;
    std::size_t max_bytes = 64;
    Charset charset = Charset::Text;
};

inline constexpr std::int64_t kMaxU32 = 4294967295LL;
inline constexpr std::int64_t kMaxId16 = 65535;
inline constexpr std::int64_t kMaxSafeInt = 9007199254740991LL;  // 2^53 - 1
inline constexpr std::int64_t kMaxMillimetres = 1000000;         // 1 km
inline constexpr std::int64_t kMaxSpeedMmps = 1000000;           // 1 km/s
inline constexpr std::int64_t kMaxYaw = 31416;                   // pi in 1e-4 rad
inline constexpr std::int64_t kMaxPitch = 15708;                 // pi/2 in 1e-4 rad
inline constexpr std::int64_t kMaxOffsetMs = 600000;             // 10 minutes
inline constexpr std::int64_t kMaxHealthTenths = 1000000;        // 100000 hit points
inline constexpr std::int64_t kMaxPriority = 1000000000000LL;    // 1e8 in 1e-4 units
inline constexpr double kMetres = 1000.0;                        // wire units per metre
inline constexpr double kRadians = 10000.0;                      // wire units per radian
inline constexpr double kHealth = 10.0;                          // wire units per hit point
inline constexpr double kPriority = 10000.0;                     // wire units per unit

inline constexpr StringRule kRoomRule{1, 32, Charset::Ident};
inline constexpr StringRule kSceneRule{1, 64, Charset::Ident};
inline constexpr StringRule kNameRule{1, 32, Charset::Text};
inline constexpr StringRule kTokenRule{1, 128, Charset::Token};
inline constexpr StringRule kUrlRule{1, 256, Charset::Token};
inline constexpr StringRule kCodeRule{1, 32, Charset::Code};
inline constexpr StringRule kMessageRule{0, 256, Charset::Text};
inline constexpr StringRule kPointerRule{0, 128, Charset::Text};

/// Whether `text` obeys `rule`'s character set (its length is checked apart).
inline bool charsetAllows(Charset charset, std::string_view text) {
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        switch (charset) {
            case Charset::Text:
                if (c < 0x20 || c == 0x7f)
                    return false;
                break;
            case Charset::Ident:
                if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '.' || c == '-'))
                    return false;
                break;
            case Charset::Code:
                if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'))
                    return false;
                break;
            case Charset::Token:
                if (c <= 0x20 || c >= 0x7f)
                    return false;
                break;
        }
    }
    return true;
}

}  // namespace feint::protocol::detail
