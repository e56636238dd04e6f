#include "sim/AvatarOverlaps.h"

#include <numeric>

namespace feint::sim {

void AvatarOverlaps::find(const world::World& world,
                          const std::vector<world::AvatarHandle>& avatars, double t_s,
                          std::vector<bool>& overlapping, const world::ParallelFor& each) {
    const std::size_t n = avatars.size();
    const world::ClipVolumes& volumes = world.volumes();
    m_samples.assign(n, std::nullopt);
    m_bounds.assign(n, motion::Aabb::empty());
    m_boxes.resize(n);
    m_have_boxes.assign(n, 0);
    m_overlapping.assign(n, 0);
    m_pairs_of.assign(n, 0);
    m_compared_of.assign(n, 0);
    // Each step reads only what the step before wrote: no task writes what another reads.
    // First where every avatar stands, what it plays, and the box around its parts then.
    m_grid.build(world, avatars, t_s, each, [&](std::size_t i, const world::MotionSample& s) {
        m_samples[i] = s;
        m_bounds[i] = volumes.frameBound(s.segment.clip, s.frame, s.segment.placement);
    });
    const auto boundsMeet = [&](std::size_t i, std::size_t j) {
        return m_samples[j] && m_bounds[i].overlaps(m_bounds[j]);
    };
    // Then the part boxes of those whose box meets a neighbour's (each pair counted once, by
    // its lower index).
    world::forEachIndex(each, n, [&](std::size_t i) {
        if (!m_samples[i]) {
            return;
        }
        bool meets = false;
        m_grid.forEachNear(m_grid.position(i), kReachM, [&](std::size_t j) {
            if (j == i) {
                return;
            }
            if (j > i) {
                ++m_pairs_of[i];
            }
            meets = meets || boundsMeet(i, j);
        });
        if (meets) {
            const world::MotionSample& s = *m_samples[i];
            volumes.partBoxes(s.segment.clip, s.frame, s.segment.placement, m_boxes[i]);
            m_have_boxes[i] = 1;
        }
    });
    // Then each of those against its neighbours part by part, from its own task: the pair is
    // tested from both sides, and each side sets its own answer.
    world::forEachIndex(each, n, [&](std::size_t i) {
        if (m_have_boxes[i] == 0) {
            return;
        }
        m_grid.forEachNear(m_grid.position(i), kReachM, [&](std::size_t j) {
            if (j == i || m_have_boxes[j] == 0 || !boundsMeet(i, j)) {
                return;
            }
            if (j > i) {
                ++m_compared_of[i];
            }
            if (m_overlapping[i] != 0) {
                return;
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
    m_placed = std::accumulate(m_have_boxes.begin(), m_have_boxes.end(), std::int64_t{0});
}

}  // namespace feint::sim
