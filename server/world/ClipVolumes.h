#pragma once

#include "motion/ForwardKinematics.h"
#include "motion/MotionLibrary.h"
#include "world/OrientedBox.h"

#include <array>
#include <vector>

namespace feint::world {

/// Precomputed collision volumes of a motion library: each clip's per-frame part boxes in the
/// clip's own frame (oriented boxes), plus rotation-invariant bounds (vertical cylinders) per
/// frame and per clip for early rejects. Built once per library; immutable, thread-safe.
/// Clip ids are the library's (1..N); frames index the clip's unblended frames.
class ClipVolumes {
  public:
    explicit ClipVolumes(const motion::MotionLibrary& library);

    /// The world axis-aligned boxes of the 16 parts at a frame of a clip placed in the world.
    void partBoxes(int clip, int frame, const motion::Placement& placement,
                   motion::PartBoxes& out) const;
    /// A box containing every part box of that frame (from the frame's cylinder).
    motion::Aabb frameBound(int clip, int frame, const motion::Placement& placement) const;
    /// A box containing every part box of frames [frame_begin, frame_end) of the clip.
    motion::Aabb clipBound(int clip, const motion::Placement& placement, int frame_begin,
                           int frame_end) const;

    /// The oriented box of a part at a frame, in the clip's own frame.
    const OrientedBox& orientedBox(int clip, int frame, motion::BodyPart part) const;
    /// The cylinder bounding a frame, in the clip's own frame.
    const VerticalCylinder& frameCylinder(int clip, int frame) const;
    /// The cylinder bounding the whole clip, in the clip's own frame.
    const VerticalCylinder& clipCylinder(int clip) const;
    /// Frames of a clip.
    int frameCount(int clip) const;
    /// Frames per second of the library.
    float fps() const { return m_fps; }

  private:
    struct ClipData {
        std::vector<std::array<OrientedBox, motion::kBodyPartCount>> frames;
        std::vector<VerticalCylinder> frame_bounds;
        VerticalCylinder bound;
    };
    const ClipData& data(int clip) const { return m_clips[static_cast<std::size_t>(clip - 1)]; }

    float m_fps = 30.0f;
    std::vector<ClipData> m_clips;
};

}  // namespace feint::world
