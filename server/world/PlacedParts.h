#pragma once

#include "motion/Aabb.h"
#include "motion/BodyPart.h"

#include <array>
#include <cstddef>

namespace feint::world {

/// The 16 part boxes of one frame of a placed clip, stored by coordinate (six arrays of 16) so
/// that placing them and testing them against a box run over all parts at once.
struct PlacedParts {
    using Lanes = std::array<float, motion::kBodyPartCount>;
    Lanes min_x{}, min_y{}, min_z{};
    Lanes max_x{}, max_y{}, max_z{};

    /// The box of part p.
    motion::Aabb box(std::size_t p) const {
        return {{min_x[p], min_y[p], min_z[p]}, {max_x[p], max_y[p], max_z[p]}};
    }

    /// True when any part box overlaps the box (touching counts): Aabb::overlaps per part.
    bool anyOverlaps(const motion::Aabb& b) const {
        int any = 0;
        for (std::size_t p = 0; p < motion::kBodyPartCount; ++p) {
            any |= static_cast<int>(min_x[p] <= b.max.x) & static_cast<int>(b.min.x <= max_x[p]) &
                   static_cast<int>(min_y[p] <= b.max.y) & static_cast<int>(b.min.y <= max_y[p]) &
                   static_cast<int>(min_z[p] <= b.max.z) & static_cast<int>(b.min.z <= max_z[p]);
        }
        return any != 0;
    }
};

}  // namespace feint::world
