#pragma once

#include "motion/ForwardKinematics.h"
#include "motion/MotionLibrary.h"
#include "world/OrientedBox.h"
#include "world/PlacedParts.h"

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
    // The same three for a placement prepared once (one sine and cosine for many queries); the
    // answers are identical.
    void partBoxes(int clip, int frame, const motion::PlacementTransform& placement,
                   motion::PartBoxes& out) const;
    motion::Aabb frameBound(int clip, int frame, const motion::PlacementTransform& placement) const;
    motion::Aabb clipBound(int clip, const motion::PlacementTransform& placement, int frame_begin,
                           int frame_end) const;
    /// The 16 part boxes of a frame placed in the world, by coordinate: the same boxes as
    /// partBoxes, computed for all parts at once.
    void placedParts(int clip, int frame, const motion::PlacementTransform& placement,
                     PlacedParts& out) const;
    // Tighter bounds for early rejects: each frame's own box in the clip's frame (around every
    // part), turned with the placement. Unlike the cylinders they depend on the yaw, so they
    // are placed anew for every instance.
    /// A box containing every part box of a frame (its local box, placed).
    motion::Aabb frameBox(int clip, int frame, const motion::PlacementTransform& placement) const {
        return data(clip).frame_boxes[static_cast<std::size_t>(frame)].placedBound(placement);
    }
    /// Frames per chunk: a chunk's box contains the boxes of its frames, so a test against it
    /// can pass over all of them at once.
    static constexpr int kChunkFrames = 8;
    /// A box containing every part box of frames [chunk * kChunkFrames, (chunk + 1) *
    /// kChunkFrames) of the clip (those that exist).
    motion::Aabb chunkBox(int clip, int chunk, const motion::PlacementTransform& placement) const {
        return data(clip).chunk_boxes[static_cast<std::size_t>(chunk)].placedBound(placement);
    }
    /// A box containing every part box of frames [frame_begin, frame_end) of the clip.
    motion::Aabb clipBox(int clip, const motion::PlacementTransform& placement, int frame_begin,
                         int frame_end) const;
    /// The world box of one part at a frame of a clip placed in the world (one of partBoxes).
    motion::Aabb partBox(int clip, int frame, std::size_t part,
                         const motion::PlacementTransform& placement) const {
        return data(clip).frames[static_cast<std::size_t>(frame)][part].placedBound(placement);
    }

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
    /// One frame's oriented boxes by coordinate: centers, and half axis a of part p as
    /// (ax[a][p], ay[a][p], az[a][p]).
    struct FrameParts {
        PlacedParts::Lanes cx{}, cy{}, cz{};
        std::array<PlacedParts::Lanes, 3> ax{}, ay{}, az{};
    };
    struct ClipData {
        std::vector<std::array<OrientedBox, motion::kBodyPartCount>> frames;
        std::vector<FrameParts> frame_parts;  // the same boxes by coordinate
        std::vector<VerticalCylinder> frame_bounds;
        VerticalCylinder bound;
        std::vector<LocalBox> frame_boxes;  // see frameBox
        std::vector<LocalBox> chunk_boxes;  // kChunkFrames frames each
        LocalBox clip_box;
    };
    const ClipData& data(int clip) const { return m_clips[static_cast<std::size_t>(clip - 1)]; }

    float m_fps = 30.0f;
    std::vector<ClipData> m_clips;
};

}  // namespace feint::world
