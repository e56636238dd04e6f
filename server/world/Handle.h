#pragma once

#include <cstdint>

namespace feint::world {

/// A reference to an object held by a world: a slot index and the slot's generation when the
/// object was created. When the object goes, the slot's generation moves on, so an old handle
/// is detected as stale instead of reaching whatever lives in the slot next.
template <typename Tag>
struct Handle {
    std::uint32_t index = 0xffffffffu;
    std::uint32_t generation = 0;

    bool operator==(const Handle& o) const {
        return index == o.index && generation == o.generation;
    }
    bool operator!=(const Handle& o) const { return !(*this == o); }
    /// By index, then generation: sorted handles are searched (std::binary_search).
    bool operator<(const Handle& o) const {
        return index < o.index || (index == o.index && generation < o.generation);
    }
};

}  // namespace feint::world
