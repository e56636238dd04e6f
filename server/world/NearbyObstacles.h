#pragma once

#include "motion/Aabb.h"

#include <vector>

namespace feint::world {

class Scene;

/// The obstacles of a scene that may touch a region of space: the static boxes overlapping it
/// (one broadphase query) and the moving objects whose swept bound overlaps it. Gathered once
/// for a region and then used for every clip instance inside it: the successors of one tree node
/// start at one placement, so one query serves them all.
class NearbyObstacles {
  public:
    /// Replaces the lists with the obstacles that may touch `region`.
    void gather(const Scene& scene, const motion::Aabb& region);

    /// The region gathered for.
    const motion::Aabb& region() const { return m_region; }
    /// Indices of the static boxes overlapping the region, ascending.
    const std::vector<int>& statics() const { return m_statics; }
    /// Indices of the moving objects whose swept bound overlaps the region, ascending.
    const std::vector<int>& movers() const { return m_movers; }

  private:
    motion::Aabb m_region = motion::Aabb::empty();
    std::vector<int> m_statics;
    std::vector<int> m_movers;
};

}  // namespace feint::world
