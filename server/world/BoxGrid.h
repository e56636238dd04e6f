#pragma once

#include "motion/Aabb.h"

#include <vector>

namespace feint::world {

/// Settings of the static broadphase.
struct BoxGridSettings {
    float cell_m = 2.0f;           ///< edge of a square cell on the ground plane (metres)
    int max_cells_per_axis = 256;  ///< the cell grows when the field would need more
    /// Up to this many boxes, query() scans them all instead of the cells (a room of a few dozen
    /// boxes answers faster so; the answer is the same).
    int linear_max_boxes = 32;
};

/// The broadphase over a scene's static boxes: a uniform grid on the ground plane (x, z), each
/// cell listing the boxes that overlap it. Immutable once built, so queries are safe from many
/// threads. Queries report exactly the boxes a linear scan would (tests check it).
class BoxGrid {
  public:
    BoxGrid() = default;
    /// Builds the grid over boxes (indices into this vector are what queries report).
    explicit BoxGrid(const std::vector<motion::Aabb>& boxes, BoxGridSettings settings = {});

    /// True when any box overlaps the query box (touching counts).
    bool overlapsAny(const motion::Aabb& query) const;

    /// Calls visit(index) once for each box whose grid cells the query touches (a superset of
    /// the boxes overlapping it); stops early when visit returns true. Each box at most once.
    template <typename Visit>
    void visit(const motion::Aabb& query, Visit&& visit_box) const;

    /// Appends to out the index of every box overlapping the query, each once, ascending.
    void query(const motion::Aabb& query, std::vector<int>& out) const;

    /// The boxes the grid was built over.
    const std::vector<motion::Aabb>& boxes() const { return m_boxes; }

  private:
    int cellX(float x) const;
    int cellZ(float z) const;

    std::vector<motion::Aabb> m_boxes;
    float m_origin_x = 0.0f;
    float m_origin_z = 0.0f;
    float m_cell = 1.0f;
    float m_inv_cell = 1.0f;
    int m_nx = 0;
    int m_nz = 0;
    bool m_linear = false;          // query() scans every box (settings.linear_max_boxes)
    std::vector<int> m_cell_start;  // CSR: boxes of cell c are m_items[start[c], start[c + 1])
    std::vector<int> m_items;
};

template <typename Visit>
void BoxGrid::visit(const motion::Aabb& q, Visit&& visit_box) const {
    if (m_boxes.empty()) {
        return;
    }
    const int x0 = cellX(q.min.x);
    const int x1 = cellX(q.max.x);
    const int z0 = cellZ(q.min.z);
    const int z1 = cellZ(q.max.z);
    for (int cz = z0; cz <= z1; ++cz) {
        for (int cx = x0; cx <= x1; ++cx) {
            const int c = cz * m_nx + cx;
            for (int k = m_cell_start[static_cast<std::size_t>(c)];
                 k < m_cell_start[static_cast<std::size_t>(c) + 1]; ++k) {
                const int b = m_items[static_cast<std::size_t>(k)];
                const motion::Aabb& box = m_boxes[static_cast<std::size_t>(b)];
                // Report a box only from the cell holding the lowest corner shared by the box
                // and the query, so a box spanning several cells comes once.
                const float rx = box.min.x > q.min.x ? box.min.x : q.min.x;
                const float rz = box.min.z > q.min.z ? box.min.z : q.min.z;
                if (cellX(rx) != cx || cellZ(rz) != cz) {
                    continue;
                }
                if (visit_box(b)) {
                    return;
                }
            }
        }
    }
}

}  // namespace feint::world
