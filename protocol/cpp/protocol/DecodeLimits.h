#pragma once

#include <cstddef>

namespace feint::protocol {

/// Limits a decoder enforces before it looks at a frame's content.
struct DecodeLimits {
    std::size_t max_frame_bytes = 4096;  ///< larger frames are refused (`frame_too_large`)
    std::size_t max_nesting = 16;        ///< deeper arrays/objects are refused (`too_deep`)
};

/// Default limits for client-to-server messages (4 KiB).
inline constexpr DecodeLimits kClientLimits{4096, 16};
/// Default limits for server-to-client messages (1 MiB: keyframes of big rooms).
inline constexpr DecodeLimits kServerLimits{1u << 20, 16};

}  // namespace feint::protocol
