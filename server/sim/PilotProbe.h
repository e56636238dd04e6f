#pragma once

#include "motion/MotionGraph.h"
#include "sim/Simulation.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <deque>
#include <random>
#include <utility>
#include <vector>

namespace feint::sim {

/// A pilot measuring how soon the avatar answers a new direction, the way an outside client
/// measures it. It steers in a direction until the avatar walks on: over the last `steady_s`
/// it made its way at 0.7 m/s or more, within 15 degrees of the direction (whichever clips it
/// played: with exits inside clips a walk passes through the walking frames of other clips, or
/// goes backwards). Then, after a
/// seeded wait of up to `max_wait_s` (so that commands fall anywhere in the stride), it gives
/// a new direction: by turns the reverse, and a quarter turn (toward the field's centre). The
/// response is the time from the command to the first frame of the first clip started that
/// does not walk on the old way (its motion from the frame it is entered at to its end slows,
/// turns or steps aside: it serves the command; a clip going on starts nothing); a command
/// unanswered after `timeout_s` counts as that. Then it walks the new way until steady again.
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
    void beforeTick(Simulation& sim, world::AvatarHandle avatar);
    /// Reads the segments the tick appended; call after each tick.
    void afterTick(Simulation& sim, world::AvatarHandle avatar);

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
    int m_last_piece = 0;             ///< the last segment's clip (a piece of the graph)
    glm::vec2 m_old_direction{0.0f};  ///< the direction before the measured command
    std::deque<std::pair<double, glm::vec2>> m_track;  ///< (time, ground position), steady_s
    double m_command_s = 0.0;  ///< when the next (or measured) command is given
    int m_round = 0;           ///< even: reversal, odd: quarter turn
    std::vector<double> m_reversals;
    std::vector<double> m_turns;
};

}  // namespace feint::sim
