#include "lab/PilotProbe.h"

#include <glm/geometric.hpp>

namespace feint::lab {
namespace {

/// The walking cycles of the thesis' graph (Figure 6.1): forward (Walk forward 1 and 2) and
/// backward (their inverses, 16 and 17); 0 for any other clip.
int walkingCycle(int source_clip) {
    if (source_clip == 2 || source_clip == 3) {
        return 1;
    }
    return source_clip == 16 || source_clip == 17 ? -1 : 0;
}

}  // namespace

PilotProbe::PilotProbe(const Settings& settings, const motion::MotionGraph& graph, glm::vec2 first,
                       glm::vec2 centre)
    : m_settings(settings),
      m_graph(graph),
      m_direction(glm::normalize(first)),
      m_centre(centre),
      m_rng(settings.seed) {}

void PilotProbe::beforeTick(sim::Simulation& sim, world::AvatarHandle avatar) {
    const double now = sim.world().time();
    if (!m_started) {
        m_started = true;
        m_last_piece = sim.world().avatar(avatar)->segments.back().clip;
        sim.setCommandDirection(avatar, m_direction);
        return;
    }
    if (m_state == State::Settling && m_walking_since >= 0.0 &&
        now - m_walking_since >= m_settings.steady_s) {
        std::uniform_real_distribution<double> wait(0.0, m_settings.max_wait_s);
        m_command_s = now + wait(m_rng);
        m_state = State::Waiting;
    }
    if (m_state == State::Waiting && now >= m_command_s) {
        if (m_round % 2 == 0) {
            m_direction = -m_direction;
        } else {
            // A quarter turn to the side of the field's centre, so the pilot stays in the field.
            const glm::vec2 left{m_direction.y, -m_direction.x};
            const glm::vec2 to_centre = m_centre - sim.placementOf(avatar)->position;
            m_direction = glm::dot(left, to_centre) >= 0.0f ? left : -left;
        }
        sim.setCommandDirection(avatar, m_direction);
        m_command_s = now;
        m_state = State::Measuring;
    }
    if (m_state == State::Measuring && now - m_command_s > m_settings.timeout_s) {
        record(m_settings.timeout_s);
    }
}

void PilotProbe::afterTick(sim::Simulation& sim, world::AvatarHandle avatar) {
    for (const world::WorldEvent& e : sim.events()) {
        if (e.kind != world::WorldEventKind::SegmentAppended || e.avatar != avatar) {
            continue;
        }
        const bool goes_on = m_graph.continues(m_last_piece, e.clip);
        m_last_piece = e.clip;
        if (goes_on) {
            continue;  // the same clip plays on: nothing new starts
        }
        const int cycle = walkingCycle(m_graph.piece(e.clip).clip);
        if (cycle == 0 || cycle != m_cycle) {
            if (m_state == State::Measuring) {
                record(e.time_s - m_command_s);
            }
            m_cycle = cycle;
            m_walking_since = cycle == 0 ? -1.0 : e.time_s;
        }
    }
}

void PilotProbe::record(double seconds) {
    (m_round % 2 == 0 ? m_reversals : m_turns).push_back(seconds);
    ++m_round;
    m_state = State::Settling;
}

}  // namespace feint::lab
