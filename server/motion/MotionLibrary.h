#pragma once

#include "motion/Clip.h"
#include "motion/Skeleton.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace feint::motion {

/// A library that cannot be used, with a message naming the clip and the field at fault.
class MotionLibraryError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The validated motion library: the clips of the motion graph, their frame rate and the blend
/// overlap. Immutable once built; shared read-only by every avatar, planner and client.
class MotionLibrary {
  public:
    /// Validates and takes the clips (ids must be 1..N in order; every successor id must exist;
    /// a knockout clip is followed and goes on only into knockout clips, and no other clip
    /// lists one; inverse clips get their frames from their source). Throws MotionLibraryError
    /// naming the clip and field at fault; nothing is kept of a library that fails.
    MotionLibrary(float fps, int blend_frames, std::vector<Clip> clips);

    float fps() const { return m_fps; }
    /// n of Figure 6.3: how many frames at the end of a clip cross-fade with the next (at
    /// least 1; with 1 the last frame of a clip and the first of the next coincide).
    int blendFrames() const { return m_blend_frames; }
    const std::vector<Clip>& clips() const { return m_clips; }
    bool hasClip(int id) const { return id >= 1 && id <= static_cast<int>(m_clips.size()); }
    /// The clip of an id; the id must exist (hasClip).
    const Clip& clip(int id) const { return m_clips[static_cast<std::size_t>(id - 1)]; }
    const Skeleton& skeleton() const { return Skeleton::standard(); }

    /// Frames a clip plays before its successor starts: frames - blend (its successor's frame 0
    /// is aligned with this clip's frame `advanceFrames`).
    int advanceFrames(int id) const { return clip(id).frameCount() - m_blend_frames; }
    /// Seconds a clip plays before its successor starts.
    double advanceSeconds(int id) const { return advanceFrames(id) / static_cast<double>(m_fps); }
    /// Where a successor of this clip starts, in this clip's own frame.
    const Placement& successorPlacement(int id) const {
        return m_successor_placement[static_cast<std::size_t>(id - 1)];
    }

  private:
    float m_fps;
    int m_blend_frames;
    std::vector<Clip> m_clips;
    std::vector<Placement> m_successor_placement;
};

}  // namespace feint::motion
