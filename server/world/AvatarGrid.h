#pragma once

#include "world/World.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <utility>
#include <vector>

namespace feint::world {

/// Where every avatar stands at one time, on a grid over the ground, so that the avatars near
/// a point are found without looking at the crowd: a sorted list of (cell, avatar), cells
/// kCellM wide. Built once (a tick), then read by many threads.
class AvatarGrid {
  public:
    static constexpr float kCellM = 2.4f;

    /// Where `avatars` stand (their played frame's ground) at time t_s.
    void build(const World& world, const std::vector<AvatarHandle>& avatars, double t_s);

    std::size_t size() const { return m_avatars.size(); }
    /// The time it was built for (seconds).
    double time() const { return m_time_s; }
    AvatarHandle avatar(std::size_t i) const { return m_avatars[i]; }
    const glm::vec2& position(std::size_t i) const { return m_positions[i]; }

    /// Calls fn(i) for every avatar (its index in `avatars`) standing within radius_m of p.
    template <typename Fn>
    void forEachNear(const glm::vec2& p, float radius_m, Fn&& fn) const {
        const int reach = static_cast<int>(radius_m / kCellM) + 1;
        const auto [cx, cz] = cellOf(p);
        for (int dx = -reach; dx <= reach; ++dx) {
            for (int dz = -reach; dz <= reach; ++dz) {
                const std::int64_t k = key(cx + dx, cz + dz);
                for (auto it = lowerBound(k); it != m_cells.end() && it->first == k; ++it) {
                    const glm::vec2 d = m_positions[it->second] - p;
                    if (d.x * d.x + d.y * d.y <= radius_m * radius_m) {
                        fn(it->second);
                    }
                }
            }
        }
    }

  private:
    using Cells = std::vector<std::pair<std::int64_t, std::size_t>>;
    static std::pair<int, int> cellOf(const glm::vec2& p);
    static std::int64_t key(int x, int z) {
        return (static_cast<std::int64_t>(x) << 32) ^ static_cast<std::uint32_t>(z);
    }
    Cells::const_iterator lowerBound(std::int64_t k) const;

    double m_time_s = 0.0;
    std::vector<AvatarHandle> m_avatars;
    std::vector<glm::vec2> m_positions;
    Cells m_cells;  ///< (cell, avatar), sorted
};

}  // namespace feint::world
