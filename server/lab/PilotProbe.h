#pragma once

#include "motion/MotionGraph.h"
#include "sim/Simulation.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <random>
#include <vector>

namespace feint::lab {

/// A pilot measuring how soon the avatar answers a new direction, the way an outside client
/// measures it. It steers in a direction until the avatar has started nothing but one walking
/// cycle (forward, or backward: the inverse clips) for `steady_s`; then, after a seeded wait
/// of up to `max_wait_s` (so that commands fall anywhere in the cycle), gives a new direction:
/// by turns the reverse, and a quarter turn (toward the field's centre). The response is the
/// time from the command to the first frame of a clip that is not of that cycle, which serves
/// neither; a command unanswered after `timeout_s` counts as that. Then it walks the new way
/// until steady again.
class PilotProbe {
  public:
    struct Settings {
        double steady_s = 1.5;
        double max_wait_s = 1.3;
        double timeout_s = 10.0;
        std::uint32_t seed = 1;
    };

    /// `first` is the first direction and `centre` the field's centre (both world x, z).
    PilotProbe(const Settings& settings, const motion::MotionGraph& graph, glm::vec2 first,
               glm::vec2 centre);

    /// Gives the command due now; call before each tick.
    void beforeTick(sim::Simulation& sim, world::AvatarHandle avatar);
    /// Reads the segments the tick appended; call after each tick.
    void afterTick(sim::Simulation& sim, world::AvatarHandle avatar);

    /// Seconds from each reversal's command to its response, in order.
    const std::vector<double>& reversals() const { return m_reversals; }
    /// The same for quarter turns.
    const std::vector<double>& turns() const { return m_turns; }

  private:
    enum class State { Settling, Waiting, Measuring };

    void record(double seconds);

    Settings m_settings;
    const motion::MotionGraph& m_graph;
    glm::vec2 m_direction;
    glm::vec2 m_centre;
    std::mt19937 m_rng;
    State m_state = State::Settling;
    bool m_started = false;
    int m_last_piece = 0;
    int m_cycle = 0;                ///< the walking cycle playing: 1 forward, -1 backward, 0 none
    double m_walking_since = -1.0;  ///< since when it plays, or < 0
    double m_command_s = 0.0;       ///< when the next (or measured) command is given
    int m_round = 0;                ///< even: reversal, odd: quarter turn
    std::vector<double> m_reversals;
    std::vector<double> m_turns;
};

}  // namespace feint::lab
