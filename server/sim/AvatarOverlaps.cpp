#include "sim/AvatarOverlaps.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace feint::sim {
namespace {

std::int64_t cellKey(int x, int z) {
    return (static_cast<std::int64_t>(x) << 32) ^ static_cast<std::uint32_t>(z);
}

}  // namespace

void AvatarOverlaps::find(const world::World& world,
                          const std::vector<world::AvatarHandle>& avatars, double t_s,
                          std::vector<bool>& overlapping) {
    const std::size_t n = avatars.size();
    overlapping.assign(n, false);
    m_pairs = 0;
    m_cells.clear();
    m_roots.assign(n, glm::vec2(0.0f));
    m_boxes.resize(n);
    m_have_boxes.assign(n, false);
    const auto cellOf = [](const glm::vec2& p) {
        return std::pair<int, int>{static_cast<int>(std::floor(p.x / kCellM)),
                                   static_cast<int>(std::floor(p.y / kCellM))};
    };
    for (std::size_t i = 0; i < n; ++i) {
        const std::optional<world::MotionSample> s = world.sampleMotion(avatars[i], t_s);
        if (!s) {
            continue;
        }
        const motion::Clip& clip = world.library().clip(s->segment.clip);
        m_roots[i] =
            s->segment.placement.compose(clip.ground[static_cast<std::size_t>(s->frame)]).position;
        const auto [cx, cz] = cellOf(m_roots[i]);
        m_cells.push_back({cellKey(cx, cz), i});
    }
    // Sorted by cell: a cell's avatars are one run, found by binary search (no map to build).
    std::sort(m_cells.begin(), m_cells.end());
    const auto boxesOf = [&](std::size_t i) -> const motion::PartBoxes& {
        if (!m_have_boxes[i]) {
            world.partBoxesAt(avatars[i], t_s, m_boxes[i]);
            m_have_boxes[i] = true;
        }
        return m_boxes[i];
    };
    for (const auto& [key, i] : m_cells) {
        const auto [cx, cz] = cellOf(m_roots[i]);
        for (int dx = -1; dx <= 1; ++dx) {
            for (int dz = -1; dz <= 1; ++dz) {
                const std::int64_t k = cellKey(cx + dx, cz + dz);
                auto it = std::lower_bound(m_cells.begin(), m_cells.end(),
                                           std::pair<std::int64_t, std::size_t>{k, 0});
                for (; it != m_cells.end() && it->first == k; ++it) {
                    const std::size_t j = it->second;
                    // Each pair once (j > i), and only roots near enough to touch.
                    if (j <= i || glm::distance(m_roots[i], m_roots[j]) > kReachM) {
                        continue;
                    }
                    ++m_pairs;
                    const motion::PartBoxes& a = boxesOf(i);
                    const motion::PartBoxes& b = boxesOf(j);
                    bool touch = false;
                    for (std::size_t p = 0; p < a.size() && !touch; ++p) {
                        for (std::size_t q = 0; q < b.size() && !touch; ++q) {
                            touch = a[p].overlaps(b[q]);
                        }
                    }
                    if (touch) {
                        overlapping[i] = true;
                        overlapping[j] = true;
                    }
                }
            }
        }
    }
}

}  // namespace feint::sim
