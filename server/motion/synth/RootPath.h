#pragma once

#include <glm/vec2.hpp>

#include <functional>
#include <vector>

namespace feint::motion::synth {

/// The ground track of a synthesized clip's root: a heading and a travel speed per frame,
/// integrated into positions (x, z) with position(0) at the origin. Frames outside the
/// integrated range continue in a straight line at the speed and heading of its ends.
class RootPath {
  public:
    /// A function of the (fractional) frame.
    using Curve = std::function<double(double)>;

    /// speed: metres per frame; yaw: heading (radians); travel: direction of travel relative
    /// to the heading (0 forward, +pi/2 to the left). Integrated over [from, to] (frames).
    RootPath(Curve speed, Curve yaw, Curve travel, double from, double to);

    /// A path that stays at the origin facing +Z.
    static RootPath still();

    /// Root position on the ground at a frame (x, z in metres).
    glm::vec2 position(double frame) const;
    /// Heading at a frame (radians).
    float yaw(double frame) const;
    /// Speed at a frame (metres per frame).
    double speed(double frame) const { return m_speed(frame); }
    /// A point given relative to the root's placement at a frame (forward and left, metres).
    glm::vec2 offset(double frame, float forward_m, float left_m) const;

  private:
    Curve m_speed;
    Curve m_yaw;
    Curve m_travel;
    double m_from;
    double m_step;
    std::vector<glm::vec2> m_samples;
};

}  // namespace feint::motion::synth
