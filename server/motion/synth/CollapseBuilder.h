#pragma once

#include "motion/Pose.h"
#include "motion/synth/BodyState.h"
#include "motion/synth/PoseRig.h"

namespace feint::motion::synth {

/// A knockout: from the neutral stance the knees buckle, the feet roll over onto their tops,
/// the figure drops onto its knees and topples forward to lie face down, its head turned to
/// the side and its arms beside it. Keyframed joint angles set on the ground (the lowest box
/// touches it in every frame); the root goes where the toes, and once the knees are down the
/// knees, stay where they touch the floor.
class CollapseBuilder {
  public:
    /// A collapse from `stance` (the neutral standing pose, at the identity placement), the
    /// pose its frame 0 is and that it cross-fades from over its first frames.
    CollapseBuilder(const PoseRig& rig, Pose stance);

    /// The first frame of the lying pose, which every later frame holds (30 fps).
    static constexpr double kLyingFrame = 37.0;

    /// The body state at a frame before the root is placed (root at the origin's height).
    BodyState state(double frame) const;
    /// The grounded pose at a frame: the stance at frame 0, the lying pose from kLyingFrame on.
    Pose pose(double frame) const;
    /// The pose the collapse ends in, held still (where it lies, in the collapse's frame).
    Pose lying() const { return pose(kLyingFrame); }

  private:
    /// The keyed body at a frame, its root placed by the contacts and set on the ground.
    Pose body(double frame) const;

    const PoseRig& m_rig;
    Pose m_stance;
};

}  // namespace feint::motion::synth
