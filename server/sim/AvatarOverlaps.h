#pragma once

#include "world/AvatarGrid.h"
#include "world/World.h"

#include <cstdint>
#include <vector>

namespace feint::sim {

/// Which avatars have a part box overlapping another avatar's at a time: the interpenetration
/// that avatars seeing each other must bring to zero. The avatars' grid (world::AvatarGrid)
/// finds the pairs whose roots are near enough for any of their parts to touch; only those have
/// their 16 boxes placed and tested, so the cost follows the neighbours, not the crowd squared.
class AvatarOverlaps {
  public:
    /// Roots further apart than this cannot have touching parts: twice the most a part box
    /// reaches from the root on the ground (a crawl's outstretched arms, about 1.2 m).
    static constexpr float kReachM = 2.4f;

    /// Sets overlapping[i] for avatars[i] (the world's live avatars, in its order).
    void find(const world::World& world, const std::vector<world::AvatarHandle>& avatars,
              double t_s, std::vector<bool>& overlapping);
    /// The grid the last find built (where every avatar stood), for others to read.
    const world::AvatarGrid& grid() const { return m_grid; }
    /// Pairs whose boxes were tested by the last find (the work a test can bound).
    std::int64_t pairsTested() const { return m_pairs; }

  private:
    world::AvatarGrid m_grid;
    std::vector<motion::PartBoxes> m_boxes;
    std::vector<bool> m_have_boxes;
    std::int64_t m_pairs = 0;
};

}  // namespace feint::sim
