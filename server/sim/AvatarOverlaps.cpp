#include "sim/AvatarOverlaps.h"

#include <numeric>

namespace feint::sim {

void AvatarOverlaps::find(const world::World& world,
                          const std::vector<world::AvatarHandle>& avatars, double t_s,
                          std::vector<bool>& overlapping, const world::ParallelFor& each) {
    const std::size_t n = avatars.size();
    m_grid.build(world, avatars, t_s, each);
    m_boxes.resize(n);
    m_bounds.assign(n, motion::Aabb::empty());
    m_have_boxes.assign(n, 0);
    m_overlapping.assign(n, 0);
    m_pairs_of.assign(n, 0);
    m_compared_of.assign(n, 0);
    const auto hasNeighbour = [&](std::size_t i) {
        bool near = false;
        m_grid.forEachNear(m_grid.position(i), kReachM, [&](std::size_t j) { near |= j != i; });
        return near;
    };
    // First every avatar with a neighbour in reach places its own parts, then each looks at its
    // neighbours' (read only): no task writes what another reads.
    world::forEachIndex(each, n, [&](std::size_t i) {
        if (hasNeighbour(i) && world.partBoxesAt(avatars[i], t_s, m_boxes[i])) {
            for (const motion::Aabb& part : m_boxes[i]) {
                m_bounds[i].merge(part);
            }
            m_have_boxes[i] = 1;
        }
    });
    world::forEachIndex(each, n, [&](std::size_t i) {
        if (m_have_boxes[i] == 0) {
            return;
        }
        m_grid.forEachNear(m_grid.position(i), kReachM, [&](std::size_t j) {
            if (j == i || m_have_boxes[j] == 0) {
                return;
            }
            // Each pair is counted once, by its lower index, and tested from both sides: an
            // avatar's task sets its own answer alone.
            if (j > i) {
                ++m_pairs_of[i];
            }
            if (m_overlapping[i] != 0 || !m_bounds[i].overlaps(m_bounds[j])) {
                return;
            }
            if (j > i) {
                ++m_compared_of[i];
            }
            for (const motion::Aabb& pa : m_boxes[i]) {
                for (const motion::Aabb& pb : m_boxes[j]) {
                    if (pa.overlaps(pb)) {
                        m_overlapping[i] = 1;
                        return;
                    }
                }
            }
        });
    });
    overlapping.assign(n, false);
    for (std::size_t i = 0; i < n; ++i) {
        overlapping[i] = m_overlapping[i] != 0;
    }
    m_pairs = std::accumulate(m_pairs_of.begin(), m_pairs_of.end(), std::int64_t{0});
    m_compared = std::accumulate(m_compared_of.begin(), m_compared_of.end(), std::int64_t{0});
}

}  // namespace feint::sim
