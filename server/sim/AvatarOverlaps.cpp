#include "sim/AvatarOverlaps.h"

namespace feint::sim {

void AvatarOverlaps::find(const world::World& world,
                          const std::vector<world::AvatarHandle>& avatars, double t_s,
                          std::vector<bool>& overlapping) {
    const std::size_t n = avatars.size();
    overlapping.assign(n, false);
    m_pairs = 0;
    m_grid.build(world, avatars, t_s);
    m_boxes.resize(n);
    m_have_boxes.assign(n, false);
    const auto boxesOf = [&](std::size_t i) -> const motion::PartBoxes& {
        if (!m_have_boxes[i]) {
            world.partBoxesAt(avatars[i], t_s, m_boxes[i]);
            m_have_boxes[i] = true;
        }
        return m_boxes[i];
    };
    for (std::size_t i = 0; i < n; ++i) {
        m_grid.forEachNear(m_grid.position(i), kReachM, [&](std::size_t j) {
            if (j <= i) {
                return;  // each pair once
            }
            ++m_pairs;
            const motion::PartBoxes& a = boxesOf(i);
            const motion::PartBoxes& b = boxesOf(j);
            for (const motion::Aabb& pa : a) {
                for (const motion::Aabb& pb : b) {
                    if (pa.overlaps(pb)) {
                        overlapping[i] = true;
                        overlapping[j] = true;
                        return;
                    }
                }
            }
        });
    }
}

}  // namespace feint::sim
