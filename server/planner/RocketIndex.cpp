#include "planner/RocketIndex.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace feint::planner {

namespace {

constexpr float kWiden = 1e-3f;  // metres: flights and queries reach this far past their edges

glm::vec2 ground(const glm::vec3& p) {
    return {p.x, p.z};
}

}  // namespace

RocketIndex::RocketIndex(std::vector<RocketThreat> rockets) : m_rockets(std::move(rockets)) {
    m_by_id.reserve(m_rockets.size());
    for (std::size_t i = 0; i < m_rockets.size(); ++i) {
        m_by_id.emplace_back(m_rockets[i].id, static_cast<std::uint32_t>(i));
    }
    std::sort(m_by_id.begin(), m_by_id.end());
    m_bounds_by_id.reserve(m_by_id.size());
    for (const auto& [id, position] : m_by_id) {
        const RocketThreat& r = m_rockets[position];
        const glm::vec2 a = ground(r.origin);
        const glm::vec2 b = ground(r.positionAt(r.end_time_s));
        const glm::vec2 lo = glm::min(a, b) - glm::vec2(kWiden);
        const glm::vec2 hi = glm::max(a, b) + glm::vec2(kWiden);
        m_bounds_by_id.emplace_back(lo.x, lo.y, hi.x, hi.y);
    }
    if (!m_by_id.empty()) {
        const std::size_t span = std::size_t{m_by_id.back().first} - m_by_id.front().first + 1;
        if (span <= 16 * m_by_id.size() + 1024) {
            m_position_by_id.assign(span, 0);
            for (const auto& [id, position] : m_by_id) {
                m_position_by_id[id - m_by_id.front().first] = position + 1;
            }
        }
    }
    if (m_rockets.empty()) {
        m_first.assign(1, 0);
        return;
    }
    // The flights' ground bounds, a cell wider on every side.
    glm::vec2 lo = ground(m_rockets.front().origin);
    glm::vec2 hi = lo;
    std::vector<std::pair<glm::vec2, glm::vec2>> flights;
    flights.reserve(m_rockets.size());
    for (const RocketThreat& r : m_rockets) {
        const glm::vec2 a = ground(r.origin);
        const glm::vec2 b = ground(r.positionAt(r.end_time_s));
        flights.emplace_back(a, b);
        lo = glm::min(lo, glm::min(a, b));
        hi = glm::max(hi, glm::max(a, b));
    }
    const glm::vec2 extent = hi - lo;
    const double area = (static_cast<double>(extent.x) + 2.0 * kCellM) *
                        (static_cast<double>(extent.y) + 2.0 * kCellM);
    m_cell_m = std::max(
        kCellM, static_cast<float>(std::sqrt(area / static_cast<double>(kMaxCells))) * 1.01f);
    m_origin = lo - glm::vec2(m_cell_m);
    m_columns = static_cast<int>(std::floor(extent.x / m_cell_m)) + 3;
    m_rows = static_cast<int>(std::floor(extent.y / m_cell_m)) + 3;
    // Each flight's cells, column by column, then sorted by cell (a counting sort keeps the
    // rockets of a cell in increasing order).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> hits;  // (cell, rocket)
    const auto clampColumn = [&](float u) {
        return std::clamp(static_cast<int>(std::floor(u)), 0, m_columns - 1);
    };
    const auto clampRow = [&](float v) {
        return std::clamp(static_cast<int>(std::floor(v)), 0, m_rows - 1);
    };
    const float widen = kWiden / m_cell_m;
    for (std::size_t i = 0; i < flights.size(); ++i) {
        const glm::vec2 a = (flights[i].first - m_origin) / m_cell_m;
        const glm::vec2 b = (flights[i].second - m_origin) / m_cell_m;
        const glm::vec2 d = b - a;
        const int c0 = clampColumn(std::min(a.x, b.x) - widen);
        const int c1 = clampColumn(std::max(a.x, b.x) + widen);
        for (int c = c0; c <= c1; ++c) {
            // The flight's stretch over this column: its v at the column's u bounds.
            float v_lo = std::min(a.y, b.y);
            float v_hi = std::max(a.y, b.y);
            if (std::abs(d.x) > 1e-6f) {
                const float u0 = std::max(static_cast<float>(c) - widen, std::min(a.x, b.x));
                const float u1 = std::min(static_cast<float>(c + 1) + widen, std::max(a.x, b.x));
                const float va = a.y + d.y * std::clamp((u0 - a.x) / d.x, 0.0f, 1.0f);
                const float vb = a.y + d.y * std::clamp((u1 - a.x) / d.x, 0.0f, 1.0f);
                v_lo = std::min(va, vb);
                v_hi = std::max(va, vb);
            }
            const int r0 = clampRow(v_lo - widen);
            const int r1 = clampRow(v_hi + widen);
            for (int r = r0; r <= r1; ++r) {
                hits.emplace_back(static_cast<std::uint32_t>(r * m_columns + c),
                                  static_cast<std::uint32_t>(i));
            }
        }
    }
    const std::size_t cells =
        static_cast<std::size_t>(m_columns) * static_cast<std::size_t>(m_rows);
    m_first.assign(cells + 1, 0);
    for (const auto& h : hits) {
        ++m_first[h.first + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) {
        m_first[c + 1] += m_first[c];
    }
    m_entries.resize(hits.size());
    std::vector<std::uint32_t> fill(m_first.begin(), m_first.end() - 1);
    for (const auto& h : hits) {
        m_entries[fill[h.first]++] = h.second;
    }
}

void RocketIndex::near(const glm::vec2& lo, const glm::vec2& hi,
                       std::vector<std::uint32_t>& out) const {
    out.clear();
    if (m_rockets.empty()) {
        return;
    }
    const glm::vec2 a = (lo - m_origin) / m_cell_m;
    const glm::vec2 b = (hi - m_origin) / m_cell_m;
    const float widen = kWiden / m_cell_m;
    // Past the grid on a side: no flight crosses the rectangle (the grid holds them all).
    if (b.x + widen < 0.0f || b.y + widen < 0.0f || a.x - widen >= static_cast<float>(m_columns) ||
        a.y - widen >= static_cast<float>(m_rows)) {
        return;
    }
    const int c0 = std::max(0, static_cast<int>(std::floor(a.x - widen)));
    const int c1 = std::min(m_columns - 1, static_cast<int>(std::floor(b.x + widen)));
    const int r0 = std::max(0, static_cast<int>(std::floor(a.y - widen)));
    const int r1 = std::min(m_rows - 1, static_cast<int>(std::floor(b.y + widen)));
    // Each rocket once, in increasing order: marked in a bit set of all rockets, then read
    // out word by word (no sort, whatever the number of cells a flight crosses).
    const std::size_t words = (m_rockets.size() + 63) / 64;
    thread_local std::vector<std::uint64_t> marks;
    marks.assign(words, 0);
    for (int r = r0; r <= r1; ++r) {
        const std::size_t row = static_cast<std::size_t>(r) * static_cast<std::size_t>(m_columns);
        for (std::size_t cell = row + static_cast<std::size_t>(c0);
             cell <= row + static_cast<std::size_t>(c1); ++cell) {
            for (std::uint32_t e = m_first[cell]; e < m_first[cell + 1]; ++e) {
                const std::uint32_t i = m_entries[e];
                marks[i >> 6] |= std::uint64_t{1} << (i & 63u);
            }
        }
    }
    for (std::size_t w = 0; w < words; ++w) {
        for (std::uint64_t bits = marks[w]; bits != 0; bits &= bits - 1) {
            out.push_back(static_cast<std::uint32_t>(
                w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))));
        }
    }
}

std::int64_t RocketIndex::searchPosition(std::uint32_t id) const {
    const auto it = firstFrom(id);
    return it != m_by_id.end() && it->first == id ? static_cast<std::int64_t>(it->second) : -1;
}

RocketIndex::ById::const_iterator RocketIndex::firstFrom(std::uint32_t id) const {
    return std::lower_bound(m_by_id.begin(), m_by_id.end(),
                            std::pair<std::uint32_t, std::uint32_t>{id, 0});
}

std::size_t RocketIndex::countFrom(std::uint32_t id) const {
    return static_cast<std::size_t>(m_by_id.end() - firstFrom(id));
}

void RocketIndex::appendFrom(std::uint32_t id, std::vector<std::uint32_t>& out) const {
    for (auto it = firstFrom(id); it != m_by_id.end(); ++it) {
        out.push_back(it->second);
    }
}

void RocketIndex::appendNearFrom(std::uint32_t id, const glm::vec2& lo, const glm::vec2& hi,
                                 std::vector<std::uint32_t>& out) const {
    const std::size_t first = static_cast<std::size_t>(firstFrom(id) - m_by_id.begin());
    for (std::size_t k = first; k < m_by_id.size(); ++k) {
        const glm::vec4& b = m_bounds_by_id[k];
        if (b.x <= hi.x && b.z >= lo.x && b.y <= hi.y && b.w >= lo.y) {
            out.push_back(m_by_id[k].second);
        }
    }
}

std::shared_ptr<const RocketIndex> rocketIndexOf(const Threats& threats) {
    return threats.index ? threats.index : std::make_shared<const RocketIndex>(threats.rockets);
}

}  // namespace feint::planner
