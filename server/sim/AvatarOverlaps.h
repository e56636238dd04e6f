#pragma once

#include "world/AvatarGrid.h"
#include "world/ParallelFor.h"
#include "world/World.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace feint::sim {

/// Which avatars have a part box overlapping another avatar's at a time: the interpenetration
/// that avatars seeing each other must bring to zero. The avatars' grid (world::AvatarGrid)
/// finds the pairs whose roots are near enough for any of their parts to touch. Of those, only
/// the avatars whose frame bound (a box around all 16 parts, from the frame's cylinder: no
/// part placed) meets a neighbour's place their 16 boxes, and only pairs whose bounds meet are
/// tested part by part, so the cost follows the neighbours, not the crowd squared. The avatars
/// are taken on the threads `each` gives, each avatar's answer written by its own task alone.
class AvatarOverlaps {
  public:
    /// Roots further apart than this cannot have touching parts: twice the most a part box
    /// reaches from the root on the ground (a crawl's outstretched arms, about 1.2 m).
    static constexpr float kReachM = 2.4f;

    /// Sets overlapping[i] for avatars[i] (the world's live avatars, in its order).
    void find(const world::World& world, const std::vector<world::AvatarHandle>& avatars,
              double t_s, std::vector<bool>& overlapping, const world::ParallelFor& each = {});
    /// The grid the last find built (where every avatar stood), for others to read.
    const world::AvatarGrid& grid() const { return m_grid; }
    /// Pairs within reach of each other in the last find (the work a test can bound).
    std::int64_t pairsTested() const { return m_pairs; }
    /// Of those, the pairs whose frame bounds met, so that their parts were tested.
    std::int64_t pairsCompared() const { return m_compared; }
    /// Avatars that placed their 16 part boxes in the last find.
    std::int64_t avatarsPlaced() const { return m_placed; }

  private:
    world::AvatarGrid m_grid;
    std::vector<std::optional<world::MotionSample>> m_samples;  // what each plays at t_s
    std::vector<motion::Aabb> m_bounds;                         // around all 16 parts
    std::vector<motion::PartBoxes> m_boxes;
    std::vector<char> m_have_boxes;        // 1: m_boxes[i] holds its parts
    std::vector<char> m_overlapping;       // per avatar, written by its own task only
    std::vector<std::int64_t> m_pairs_of;  // pairs (i, j > i) near, per i
    std::vector<std::int64_t> m_compared_of;
    std::int64_t m_pairs = 0;
    std::int64_t m_compared = 0;
    std::int64_t m_placed = 0;
};

}  // namespace feint::sim
