#pragma once

#include "motion/MotionLog.h"
#include "world/World.h"

#include <cstdint>
#include <map>
#include <string>
#include <utility>

namespace feint::world {

/// Keeps every segment a world's avatars commit, for a motion log: call observe() after each
/// step (a world drops finished segments, so none may be missed between two calls while the
/// segments ahead of the played one last longer than a step). Avatars are numbered in the order
/// first seen; one that goes and comes back under a new handle is a new avatar.
class MotionLogRecorder {
  public:
    explicit MotionLogRecorder(std::string run) : m_run(std::move(run)) {}

    /// Takes the segments committed since the last call.
    void observe(const World& world);
    /// Moves what was kept into a log's avatars.
    void moveInto(motion::MotionLog& log);

  private:
    std::string m_run;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> m_index;  // handle -> avatar
    std::vector<motion::LoggedAvatar> m_avatars;
};

}  // namespace feint::world
