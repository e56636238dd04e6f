#include "sim/ProgressWatch.h"

#include <glm/geometric.hpp>

namespace feint::sim {

ProgressWatch::ProgressWatch(float progress_m, double held_s)
    : m_progress_m(progress_m), m_held_s(held_s) {}

void ProgressWatch::reset() {
    m_started = false;
    m_held = false;
}

void ProgressWatch::observe(double time_s, const glm::vec2& position, const glm::vec2& direction) {
    if (!m_started || glm::dot(position - m_from, direction) >= m_progress_m) {
        m_started = true;
        m_since_s = time_s;
        m_from = position;
    }
    m_held = time_s - m_since_s >= m_held_s;
}

}  // namespace feint::sim
