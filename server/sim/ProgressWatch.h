#pragma once

#include <glm/vec2.hpp>

namespace feint::sim {

/// Whether an avatar steered by a command makes its way along it: held up once it has gone
/// less than `progress_m` the way of its command over `held_s` (standing face to face with a
/// neighbour in a corridor, for example). What it did before a reset() counts for nothing (the
/// simulation resets it while a threat, not the command, steers the avatar).
class ProgressWatch {
  public:
    explicit ProgressWatch(float progress_m = 0.5f, double held_s = 3.0);

    /// Forgets the way so far: the command changed, or the avatar stood up elsewhere.
    void reset();
    /// The avatar stands at `position` at `time_s`, steered along `direction` (unit length).
    void observe(double time_s, const glm::vec2& position, const glm::vec2& direction);
    /// Whether, at the last observe(), it had gone less than progress_m its command's way
    /// over the last held_s.
    bool held() const { return m_held; }

  private:
    float m_progress_m;
    double m_held_s;
    bool m_started = false;
    double m_since_s = 0.0;  ///< when it last made progress_m its command's way
    glm::vec2 m_from{0.0f};  ///< where it stood then
    bool m_held = false;
};

}  // namespace feint::sim
