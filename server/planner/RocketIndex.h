#pragma once

#include "planner/Threats.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace feint::planner {

/// One tick's live rockets with a grid over the ground their flights cross, so that a tree
/// looks only at the rockets that pass near it: taking the threats costs what flies near an
/// avatar, not what flies in the whole room (a crowd's sky holds a rocket an avatar).
///
/// A rocket's flight is the segment from its launch to its predicted end, on the ground plane
/// (x, z), as MotionTree's reach test takes it. The grid is a dense array of square cells over
/// the flights' bounds, each cell listing the rockets whose flight may cross it (every column
/// a flight spans, with the rows its stretch over that column covers, widened by a millimetre:
/// a superset, never one left out). Built once, then read by any thread.
class RocketIndex {
  public:
    explicit RocketIndex(std::vector<RocketThreat> rockets);

    const std::vector<RocketThreat>& rockets() const { return m_rockets; }
    /// Replaces `out` with the positions in rockets(), in increasing order and each once, of
    /// every rocket whose flight crosses the ground rectangle [lo, hi] (x, z), and perhaps of
    /// some that pass near it.
    void near(const glm::vec2& lo, const glm::vec2& hi, std::vector<std::uint32_t>& out) const;
    /// Whether a rocket with this id is among rockets().
    bool contains(std::uint32_t id) const { return positionOf(id) >= 0; }
    /// The position in rockets() of the rocket with this id, or -1. Inline: every tree asks it
    /// for each rocket it tracks or leaves waiting, every tick.
    std::int64_t positionOf(std::uint32_t id) const {
        if (m_by_id.empty() || id < m_by_id.front().first || id > m_by_id.back().first) {
            return -1;
        }
        if (!m_position_by_id.empty()) {
            return static_cast<std::int64_t>(m_position_by_id[id - m_by_id.front().first]) - 1;
        }
        return searchPosition(id);
    }
    /// How many rockets have an id at or above `id`: the ones launched since, as ids grow with
    /// launches (world::World numbers them so).
    std::size_t countFrom(std::uint32_t id) const;
    /// Appends the positions in rockets() of the rockets with an id at or above `id`.
    void appendFrom(std::uint32_t id, std::vector<std::uint32_t>& out) const;
    /// Appends the positions in rockets(), by id, of the rockets with an id at or above `id`
    /// whose flight's ground bounds meet the rectangle [lo, hi]: as near() does for those
    /// launched since a tree last looked, by a scan of their bounds instead of the grid (a few
    /// compares a rocket, the bounds side by side).
    void appendNearFrom(std::uint32_t id, const glm::vec2& lo, const glm::vec2& hi,
                        std::vector<std::uint32_t>& out) const;
    /// One past the largest id held (0 when empty).
    std::uint32_t endId() const { return m_by_id.empty() ? 0 : m_by_id.back().first + 1; }

    /// The side of a cell (metres): about a tree's reach across, so that a query reads a few.
    static constexpr float kCellM = 4.0f;
    /// At most this many cells: a wider sky gets larger cells.
    static constexpr std::size_t kMaxCells = std::size_t{1} << 16;

  private:
    std::vector<RocketThreat> m_rockets;
    using ById = std::vector<std::pair<std::uint32_t, std::uint32_t>>;
    /// The first entry of m_by_id with an id at or above `id`.
    ById::const_iterator firstFrom(std::uint32_t id) const;
    /// positionOf by a search of m_by_id, for ids spread too thin for the table.
    std::int64_t searchPosition(std::uint32_t id) const;

    /// (id, position in m_rockets), by id.
    ById m_by_id;
    /// The ground bounds of each flight, widened a millimetre, in m_by_id's order: (lo.x,
    /// lo.z, hi.x, hi.z).
    std::vector<glm::vec4> m_bounds_by_id;
    /// Position + 1 by id - m_first_id (0: none), when the ids span a few times their count;
    /// else empty, and positionOf searches m_by_id.
    std::vector<std::uint32_t> m_position_by_id;
    glm::vec2 m_origin{0.0f};  ///< the corner of cell (0, 0)
    float m_cell_m = kCellM;
    int m_columns = 0;  ///< along x
    int m_rows = 0;     ///< along z
    /// Cell c = row * m_columns + column lists m_entries[m_first[c] .. m_first[c + 1]).
    std::vector<std::uint32_t> m_first;
    std::vector<std::uint32_t> m_entries;
};

/// The threats' rocket index, or one built from their rockets when they carry none (threats
/// made by hand; sim::Simulation gives every tick's one).
std::shared_ptr<const RocketIndex> rocketIndexOf(const Threats& threats);

}  // namespace feint::planner
