#pragma once

#include <cstdint>

namespace feint::planner {

/// The number of bits set, bit by bit in parallel (a library call otherwise, on the baseline
/// instruction set): rocket slots in a hit mask.
inline int popcount(std::uint32_t v) {
    v = v - ((v >> 1) & 0x55555555u);
    v = (v & 0x33333333u) + ((v >> 2) & 0x33333333u);
    return static_cast<int>((((v + (v >> 4)) & 0x0F0F0F0Fu) * 0x01010101u) >> 24);
}

}  // namespace feint::planner
