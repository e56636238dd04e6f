#pragma once

#include "motion/Aabb.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace feint::world {

/// How a moving object moves: a function of time only, so it can be evaluated at any t.
enum class MotionLaw {
    Rotating,  ///< turns about a vertical axis at a constant rate (a revolving door)
    Sliding,   ///< travels back and forth along an offset, smoothly (cosine easing)
};

/// An obstacle whose boxes move with a kinematic law. The boxes are authored as placed at
/// t = 0. A box turned about a vertical axis is no longer axis aligned, so a rotating object's
/// boxes are cut at load time into pieces no longer than `chunk_m` along their longer
/// horizontal side, and each piece's axis-aligned bound is re-derived at t: a chain of small
/// boxes along each wing that always contains the true (turned) wing.
class MovingObject {
  public:
    /// A rotating object: pivot (x, z) in metres, rate in radians per second (positive is
    /// counter-clockwise seen from above, the yaw convention of motion::Placement), phase in
    /// radians at t = 0, pieces at most chunk_m long.
    static MovingObject rotating(std::string name, std::vector<std::string> parts,
                                 std::vector<motion::Aabb> boxes, glm::vec2 pivot,
                                 double rate_rad_per_s, double phase_rad, float chunk_m);
    /// A sliding object: at time t its boxes are displaced by offset * (1 - cos(2 pi (t +
    /// phase_s) / period_s)) / 2, so it travels from its authored place to place + offset and
    /// back once per period.
    static MovingObject sliding(std::string name, std::vector<std::string> parts,
                                std::vector<motion::Aabb> boxes, glm::vec3 offset, double period_s,
                                double phase_s);

    std::string name;  ///< the object's name in the scene file

    /// How it moves.
    MotionLaw law() const { return m_law; }
    /// Replaces `out` with the object's boxes at time t_s (world space); box i belongs to the
    /// part partOfBox(i).
    void boxesAt(double t_s, std::vector<motion::Aabb>& out) const;
    /// A box containing every box of the object at every time.
    motion::Aabb sweptBound() const { return m_swept; }
    /// True when any of the object's boxes at time t_s overlaps the box (touching counts).
    bool overlapsAt(const motion::Aabb& box, double t_s) const;
    /// True when any of the object's boxes at some time in [t0_s, t1_s] may overlap the box
    /// (conservative: each box's bounds at both ends, merged, and widened by the most its path
    /// strays from the straight line between them). A frame held over that span is checked
    /// against everywhere the object goes meanwhile, at whatever times the world samples it.
    bool overlapsDuring(const motion::Aabb& box, double t0_s, double t1_s) const;
    /// Replaces `out` with the boxes overlapsDuring tests, one for each box of boxesAt: what
    /// many boxes checked against one span share.
    void boxesDuring(double t0_s, double t1_s, std::vector<motion::Aabb>& out) const;
    /// First contact of the segment p0 -> p1 with the object's boxes at time t_s: the entry
    /// fraction in [0, 1] and the index of the box hit (see partOfBox).
    std::optional<std::pair<float, int>> firstHitAt(const glm::vec3& p0, const glm::vec3& p1,
                                                    double t_s) const;
    /// Number of boxes boxesAt produces.
    std::size_t boxCount() const { return m_pieces.size(); }
    /// The part name of box i of boxesAt.
    const std::string& partOfBox(std::size_t i) const {
        return m_parts[static_cast<std::size_t>(m_piece_part[i])];
    }
    /// The part names as authored, in order.
    const std::vector<std::string>& parts() const { return m_parts; }
    /// Turn rate (radians per second) of a rotating object; 0 for a sliding one.
    double rateRadPerS() const { return m_rate; }
    /// The pivot (x, z) of a rotating object.
    glm::vec2 pivot() const { return m_pivot; }

  private:
    motion::Aabb pieceAt(std::size_t i, float c, float s, const glm::vec3& shift) const;
    void transformAt(double t_s, float& c, float& s, glm::vec3& shift) const;

    MotionLaw m_law = MotionLaw::Sliding;
    std::vector<std::string> m_parts;
    std::vector<motion::Aabb> m_pieces;  // at t = 0
    std::vector<int> m_piece_part;
    /// A rotating object's pieces: the farthest any point of one's bound lies from the pivot
    /// (its centre's distance plus its half diagonal).
    std::vector<float> m_piece_reach;
    glm::vec2 m_pivot{0.0f};
    double m_rate = 0.0;
    double m_phase = 0.0;
    glm::vec3 m_offset{0.0f};
    double m_period = 1.0;
    motion::Aabb m_swept = motion::Aabb::empty();
};

}  // namespace feint::world
