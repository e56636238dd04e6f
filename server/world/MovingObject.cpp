#include "world/MovingObject.h"

#include "world/SegmentHitsBox.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace feint::world {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

}  // namespace

MovingObject MovingObject::rotating(std::string name, std::vector<std::string> parts,
                                    std::vector<motion::Aabb> boxes, glm::vec2 pivot,
                                    double rate_rad_per_s, double phase_rad, float chunk_m) {
    MovingObject o;
    o.name = std::move(name);
    o.m_law = MotionLaw::Rotating;
    o.m_parts = std::move(parts);
    o.m_pivot = pivot;
    o.m_rate = rate_rad_per_s;
    o.m_phase = phase_rad;
    float radius = 0.0f;
    float y_min = 1e30f;
    float y_max = -1e30f;
    for (std::size_t b = 0; b < boxes.size(); ++b) {
        const motion::Aabb& box = boxes[b];
        const glm::vec3 e = box.extent();
        // Cut along the longer horizontal side.
        const int axis = e.x >= e.z ? 0 : 2;
        const int n = std::max(1, static_cast<int>(std::ceil(e[axis] / chunk_m - 1e-4f)));
        for (int k = 0; k < n; ++k) {
            motion::Aabb piece = box;
            piece.min[axis] = box.min[axis] + e[axis] * static_cast<float>(k) / n;
            piece.max[axis] = k + 1 == n ? box.max[axis]
                                         : box.min[axis] + e[axis] * static_cast<float>(k + 1) / n;
            o.m_pieces.push_back(piece);
            o.m_piece_part.push_back(static_cast<int>(b));
            const glm::vec3 c = piece.center();
            o.m_piece_reach.push_back(glm::length(glm::vec2(c.x - pivot.x, c.z - pivot.y)) +
                                      glm::length(piece.extent() * 0.5f));
        }
        for (float x : {box.min.x, box.max.x}) {
            for (float z : {box.min.z, box.max.z}) {
                radius = std::max(radius, std::hypot(x - pivot.x, z - pivot.y));
            }
        }
        y_min = std::min(y_min, box.min.y);
        y_max = std::max(y_max, box.max.y);
    }
    // Every piece, at any angle, stays within the disc around the pivot through the farthest
    // corner, so its axis-aligned bound stays within the square around that disc (a margin
    // covers rounding).
    const float r = radius + 1e-3f;
    o.m_swept = {{pivot.x - r, y_min, pivot.y - r}, {pivot.x + r, y_max, pivot.y + r}};
    return o;
}

MovingObject MovingObject::sliding(std::string name, std::vector<std::string> parts,
                                   std::vector<motion::Aabb> boxes, glm::vec3 offset,
                                   double period_s, double phase_s) {
    MovingObject o;
    o.name = std::move(name);
    o.m_law = MotionLaw::Sliding;
    o.m_parts = std::move(parts);
    o.m_offset = offset;
    o.m_period = period_s;
    o.m_phase = phase_s;
    for (std::size_t b = 0; b < boxes.size(); ++b) {
        o.m_pieces.push_back(boxes[b]);
        o.m_piece_part.push_back(static_cast<int>(b));
        // The law moves along a straight segment, so both ends bound the sweep.
        o.m_swept.merge(boxes[b]);
        o.m_swept.merge({boxes[b].min + offset, boxes[b].max + offset});
    }
    return o;
}

void MovingObject::transformAt(double t_s, float& c, float& s, glm::vec3& shift) const {
    if (m_law == MotionLaw::Rotating) {
        const double angle = std::fmod(m_phase + m_rate * t_s, kTwoPi);
        c = static_cast<float>(std::cos(angle));
        s = static_cast<float>(std::sin(angle));
        shift = glm::vec3(0.0f);
    } else {
        c = 1.0f;
        s = 0.0f;
        const double u = 0.5 * (1.0 - std::cos(kTwoPi * (t_s + m_phase) / m_period));
        shift = m_offset * static_cast<float>(u);
    }
}

motion::Aabb MovingObject::pieceAt(std::size_t i, float c, float s, const glm::vec3& shift) const {
    const motion::Aabb& p = m_pieces[i];
    if (m_law == MotionLaw::Sliding) {
        return {p.min + shift, p.max + shift};
    }
    const glm::vec3 center = p.center();
    const glm::vec3 half = p.extent() * 0.5f;
    const float dx = center.x - m_pivot.x;
    const float dz = center.z - m_pivot.y;
    // The yaw rotation of motion::Placement: +Z goes to (sin, cos), +X to (cos, -sin).
    const glm::vec3 rc{m_pivot.x + c * dx + s * dz, center.y, m_pivot.y - s * dx + c * dz};
    const float ac = std::fabs(c);
    const float as = std::fabs(s);
    const glm::vec3 rh{ac * half.x + as * half.z, half.y, as * half.x + ac * half.z};
    return motion::Aabb::fromCenterHalf(rc, rh);
}

void MovingObject::boxesAt(double t_s, std::vector<motion::Aabb>& out) const {
    float c = 1.0f;
    float s = 0.0f;
    glm::vec3 shift(0.0f);
    transformAt(t_s, c, s, shift);
    out.clear();
    out.reserve(m_pieces.size());
    for (std::size_t i = 0; i < m_pieces.size(); ++i) {
        out.push_back(pieceAt(i, c, s, shift));
    }
}

bool MovingObject::overlapsAt(const motion::Aabb& box, double t_s) const {
    if (!m_swept.overlaps(box)) {
        return false;
    }
    float c = 1.0f;
    float s = 0.0f;
    glm::vec3 shift(0.0f);
    transformAt(t_s, c, s, shift);
    for (std::size_t i = 0; i < m_pieces.size(); ++i) {
        if (pieceAt(i, c, s, shift).overlaps(box)) {
            return true;
        }
    }
    return false;
}

bool MovingObject::overlapsDuring(const motion::Aabb& box, double t0_s, double t1_s) const {
    if (!m_swept.overlaps(box)) {
        return false;
    }
    thread_local std::vector<motion::Aabb> during;
    boxesDuring(t0_s, t1_s, during);
    return std::any_of(during.begin(), during.end(),
                       [&](const motion::Aabb& b) { return b.overlaps(box); });
}

void MovingObject::boxesDuring(double t0_s, double t1_s, std::vector<motion::Aabb>& out) const {
    float c0 = 1.0f;
    float s0 = 0.0f;
    glm::vec3 shift0(0.0f);
    float c1 = 1.0f;
    float s1 = 0.0f;
    glm::vec3 shift1(0.0f);
    transformAt(t0_s, c0, s0, shift0);
    transformAt(t1_s, c1, s1, shift1);
    const double span_s = std::fabs(t1_s - t0_s);
    // How far a path strays from its chord over the span: at most its curvature's bound times
    // span^2 / 8. A point turning at radius r strays r * angle^2 / 8, and a turned box's
    // half extents (|cos| hx + |sin| hz) by at most |half| * angle^2 / 8. A slide's offset
    // follows (1 - cos(w t)) / 2, whose second derivative is at most w^2 / 2.
    glm::vec3 slide_margin(0.0f);
    double turn_factor = 0.0;
    if (m_law == MotionLaw::Rotating) {
        const double angle = std::fabs(m_rate) * span_s;
        turn_factor = angle * angle / 8.0;
    } else {
        const double w = kTwoPi / m_period;
        slide_margin = glm::abs(m_offset) * static_cast<float>(w * w * span_s * span_s / 16.0);
    }
    constexpr float kRounding = 1e-5f;  // metres
    out.clear();
    out.reserve(m_pieces.size());
    for (std::size_t i = 0; i < m_pieces.size(); ++i) {
        motion::Aabb b = pieceAt(i, c0, s0, shift0);
        b.merge(pieceAt(i, c1, s1, shift1));
        glm::vec3 margin = slide_margin + kRounding;
        if (turn_factor > 0.0) {
            margin += glm::vec3(static_cast<float>(m_piece_reach[i] * turn_factor));
        }
        b.min -= margin;
        b.max += margin;
        out.push_back(b);
    }
}

std::optional<std::pair<float, int>> MovingObject::firstHitAt(const glm::vec3& p0,
                                                              const glm::vec3& p1,
                                                              double t_s) const {
    if (!segmentHitsBox(p0, p1, m_swept)) {
        return std::nullopt;
    }
    float c = 1.0f;
    float s = 0.0f;
    glm::vec3 shift(0.0f);
    transformAt(t_s, c, s, shift);
    std::optional<std::pair<float, int>> best;
    for (std::size_t i = 0; i < m_pieces.size(); ++i) {
        const std::optional<float> f = segmentHitsBox(p0, p1, pieceAt(i, c, s, shift));
        if (f && (!best || *f < best->first)) {
            best = std::make_pair(*f, static_cast<int>(i));
        }
    }
    return best;
}

}  // namespace feint::world
