#include "world/BoxGrid.h"

#include <algorithm>
#include <cmath>

namespace feint::world {

BoxGrid::BoxGrid(const std::vector<motion::Aabb>& boxes, BoxGridSettings settings)
    : m_boxes(boxes) {
    m_linear = static_cast<int>(m_boxes.size()) <= settings.linear_max_boxes;
    if (m_boxes.empty()) {
        return;
    }
    motion::Aabb all = motion::Aabb::empty();
    for (const motion::Aabb& b : m_boxes) {
        all.merge(b);
    }
    const float span = std::max(all.max.x - all.min.x, all.max.z - all.min.z);
    m_cell =
        std::max({settings.cell_m, span / static_cast<float>(settings.max_cells_per_axis), 1e-3f});
    m_inv_cell = 1.0f / m_cell;
    m_origin_x = all.min.x;
    m_origin_z = all.min.z;
    m_nx = std::max(1, static_cast<int>(std::ceil((all.max.x - all.min.x) / m_cell)) + 1);
    m_nz = std::max(1, static_cast<int>(std::ceil((all.max.z - all.min.z) / m_cell)) + 1);
    m_nx = std::min(m_nx, settings.max_cells_per_axis + 1);
    m_nz = std::min(m_nz, settings.max_cells_per_axis + 1);
    const std::size_t cells = static_cast<std::size_t>(m_nx) * static_cast<std::size_t>(m_nz);
    std::vector<int> count(cells + 1, 0);
    auto forCells = [this](const motion::Aabb& b, auto&& f) {
        for (int cz = cellZ(b.min.z); cz <= cellZ(b.max.z); ++cz) {
            for (int cx = cellX(b.min.x); cx <= cellX(b.max.x); ++cx) {
                f(static_cast<std::size_t>(cz * m_nx + cx));
            }
        }
    };
    for (const motion::Aabb& b : m_boxes) {
        forCells(b, [&count](std::size_t c) { ++count[c + 1]; });
    }
    for (std::size_t c = 0; c < cells; ++c) {
        count[c + 1] += count[c];
    }
    m_cell_start = count;
    m_items.assign(static_cast<std::size_t>(count[cells]), 0);
    std::vector<int> fill(count.begin(), count.end() - 1);
    for (std::size_t i = 0; i < m_boxes.size(); ++i) {
        forCells(m_boxes[i], [&](std::size_t c) {
            m_items[static_cast<std::size_t>(fill[c]++)] = static_cast<int>(i);
        });
    }
}

int BoxGrid::cellX(float x) const {
    const float f = std::floor((x - m_origin_x) * m_inv_cell);
    if (!(f > 0.0f)) {
        return 0;  // also catches NaN
    }
    return f >= static_cast<float>(m_nx - 1) ? m_nx - 1 : static_cast<int>(f);
}

int BoxGrid::cellZ(float z) const {
    const float f = std::floor((z - m_origin_z) * m_inv_cell);
    if (!(f > 0.0f)) {
        return 0;
    }
    return f >= static_cast<float>(m_nz - 1) ? m_nz - 1 : static_cast<int>(f);
}

bool BoxGrid::overlapsAny(const motion::Aabb& q) const {
    if (m_boxes.empty()) {
        return false;
    }
    // No de-duplication needed: the first overlap answers.
    const int x0 = cellX(q.min.x);
    const int x1 = cellX(q.max.x);
    const int z0 = cellZ(q.min.z);
    const int z1 = cellZ(q.max.z);
    for (int cz = z0; cz <= z1; ++cz) {
        for (int cx = x0; cx <= x1; ++cx) {
            const std::size_t c = static_cast<std::size_t>(cz * m_nx + cx);
            for (int k = m_cell_start[c]; k < m_cell_start[c + 1]; ++k) {
                if (m_boxes[static_cast<std::size_t>(m_items[static_cast<std::size_t>(k)])]
                        .overlaps(q)) {
                    return true;
                }
            }
        }
    }
    return false;
}

void BoxGrid::query(const motion::Aabb& q, std::vector<int>& out) const {
    if (m_linear) {
        for (std::size_t i = 0; i < m_boxes.size(); ++i) {
            if (m_boxes[i].overlaps(q)) {
                out.push_back(static_cast<int>(i));
            }
        }
        return;
    }
    const std::size_t first = out.size();
    visit(q, [&](int b) {
        if (m_boxes[static_cast<std::size_t>(b)].overlaps(q)) {
            out.push_back(b);
        }
        return false;
    });
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

}  // namespace feint::world
