#pragma once

#include "world/ParallelFor.h"
#include "world/World.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace feint::world {

/// Where every avatar stands at one time, on a grid over the ground, so that the avatars near
/// a point are found without looking at the crowd: the avatars sorted by cell, and a dense
/// table of where each cell's run begins over the box the avatars stand in (cells kCellM wide,
/// wider when the crowd is spread so thin that the table would outgrow it). Built once (a
/// tick), then read by many threads.
class AvatarGrid {
  public:
    static constexpr float kCellM = 2.4f;

    /// Called with each avatar's sample as the grid takes it (on the thread that took it).
    using Sampled = std::function<void(std::size_t i, const MotionSample& sample)>;

    /// Where `avatars` stand (their played frame's ground) at time t_s, each avatar sampled
    /// through `each` (on a worker pool's threads when given); `sampled`, when given, is told
    /// every avatar's sample, so that a caller needing it too does not take it again.
    void build(const World& world, const std::vector<AvatarHandle>& avatars, double t_s,
               const ParallelFor& each = {}, const Sampled& sampled = {});

    std::size_t size() const { return m_avatars.size(); }
    /// The time it was built for (seconds).
    double time() const { return m_time_s; }
    AvatarHandle avatar(std::size_t i) const { return m_avatars[i]; }
    const glm::vec2& position(std::size_t i) const { return m_positions[i]; }
    /// The width of a cell (kCellM or more).
    float cellSize() const { return m_cell_m; }

    /// Calls fn(i) for every avatar (its index in `avatars`) standing within radius_m of p.
    template <typename Fn>
    void forEachNear(const glm::vec2& p, float radius_m, Fn&& fn) const {
        if (m_order.empty()) {
            return;
        }
        const int x0 = cellX(p.x - radius_m);
        const int x1 = cellX(p.x + radius_m);
        const int z0 = cellZ(p.y - radius_m);
        const int z1 = cellZ(p.y + radius_m);
        for (int z = z0; z <= z1; ++z) {
            const std::size_t row = static_cast<std::size_t>(z) * static_cast<std::size_t>(m_nx);
            const std::uint32_t begin = m_cell_start[row + static_cast<std::size_t>(x0)];
            const std::uint32_t end = m_cell_start[row + static_cast<std::size_t>(x1) + 1];
            for (std::uint32_t k = begin; k < end; ++k) {
                const std::uint32_t i = m_order[k];
                const glm::vec2 d = m_positions[i] - p;
                if (d.x * d.x + d.y * d.y <= radius_m * radius_m) {
                    fn(static_cast<std::size_t>(i));
                }
            }
        }
    }

  private:
    int cellX(float x) const;
    int cellZ(float z) const;

    double m_time_s = 0.0;
    std::vector<AvatarHandle> m_avatars;
    std::vector<glm::vec2> m_positions;
    std::vector<std::uint8_t> m_placed;  ///< avatar i was sampled (not stale)
    glm::vec2 m_origin{0.0f};            ///< the table's corner (least x and z)
    float m_cell_m = kCellM;
    int m_nx = 0;
    int m_nz = 0;
    /// Cell (x, z)'s avatars: m_order[m_cell_start[z * m_nx + x] .. m_cell_start[.. + 1]);
    /// the cells of a row are consecutive, so a row's span of cells is one run.
    std::vector<std::uint32_t> m_cell_start;
    std::vector<std::uint32_t> m_order;
    std::vector<std::uint32_t> m_cell_of;  ///< build()'s scratch, kept from tick to tick
    std::vector<std::uint32_t> m_next;     ///< build()'s scratch
};

}  // namespace feint::world
