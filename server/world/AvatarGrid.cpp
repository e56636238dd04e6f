#include "world/AvatarGrid.h"

#include <algorithm>
#include <cmath>

namespace feint::world {

int AvatarGrid::cellX(float x) const {
    const float c = std::floor((x - m_origin.x) / m_cell_m);
    return static_cast<int>(std::clamp(c, 0.0f, static_cast<float>(m_nx - 1)));
}

int AvatarGrid::cellZ(float z) const {
    const float c = std::floor((z - m_origin.y) / m_cell_m);
    return static_cast<int>(std::clamp(c, 0.0f, static_cast<float>(m_nz - 1)));
}

void AvatarGrid::build(const World& world, const std::vector<AvatarHandle>& avatars, double t_s,
                       const ParallelFor& each, const Sampled& sampled) {
    m_time_s = t_s;
    m_avatars = avatars;
    m_positions.assign(avatars.size(), glm::vec2(0.0f));
    m_placed.assign(avatars.size(), 0);
    m_order.clear();
    forEachIndex(each, avatars.size(), [&](std::size_t i) {
        const std::optional<MotionSample> s = world.sampleMotion(avatars[i], t_s);
        if (!s) {
            return;
        }
        const motion::Clip& clip = world.library().clip(s->segment.clip);
        m_positions[i] =
            s->segment.placement.compose(clip.ground[static_cast<std::size_t>(s->frame)]).position;
        m_placed[i] = 1;
        if (sampled) {
            sampled(i, *s);
        }
    });
    glm::vec2 lo(1e30f);
    glm::vec2 hi(-1e30f);
    for (std::size_t i = 0; i < avatars.size(); ++i) {
        if (m_placed[i] != 0) {
            lo = glm::min(lo, m_positions[i]);
            hi = glm::max(hi, m_positions[i]);
        }
    }
    const std::size_t placed =
        static_cast<std::size_t>(std::count(m_placed.begin(), m_placed.end(), 1));
    m_nx = 0;
    m_nz = 0;
    m_cell_start.clear();
    if (placed == 0) {
        return;
    }
    // Cells of kCellM, unless the table would hold more than a few cells an avatar: then
    // wider cells over the same box (a query looks at more avatars, never at more cells).
    m_origin = lo;
    const glm::vec2 extent = hi - lo;
    const double max_cells = 4.0 * static_cast<double>(placed) + 64.0;
    m_cell_m = kCellM;
    const double area = (extent.x / kCellM + 1.0) * (extent.y / kCellM + 1.0);
    if (area > max_cells) {
        m_cell_m = static_cast<float>(kCellM * std::sqrt(area / max_cells)) * 1.01f;
    }
    m_nx = static_cast<int>(extent.x / m_cell_m) + 1;
    m_nz = static_cast<int>(extent.y / m_cell_m) + 1;
    // A counting sort of the avatars by cell (row by row).
    const std::size_t cells = static_cast<std::size_t>(m_nx) * static_cast<std::size_t>(m_nz);
    m_cell_start.assign(cells + 1, 0);
    std::vector<std::uint32_t>& cell_of = m_cell_of;
    cell_of.assign(avatars.size(), 0);
    for (std::size_t i = 0; i < avatars.size(); ++i) {
        if (m_placed[i] != 0) {
            cell_of[i] = static_cast<std::uint32_t>(cellZ(m_positions[i].y) * m_nx +
                                                    cellX(m_positions[i].x));
            ++m_cell_start[cell_of[i] + 1];
        }
    }
    for (std::size_t c = 0; c < cells; ++c) {
        m_cell_start[c + 1] += m_cell_start[c];
    }
    m_order.assign(placed, 0);
    std::vector<std::uint32_t>& next = m_next;
    next.assign(m_cell_start.begin(), m_cell_start.end() - 1);
    for (std::size_t i = 0; i < avatars.size(); ++i) {
        if (m_placed[i] != 0) {
            m_order[next[cell_of[i]]++] = static_cast<std::uint32_t>(i);
        }
    }
}

}  // namespace feint::world
