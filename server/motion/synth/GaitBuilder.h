#pragma once

#include "motion/Pose.h"
#include "motion/synth/BodyState.h"
#include "motion/synth/PoseRig.h"
#include "motion/synth/RootPath.h"
#include "motion/synth/StepPlan.h"

#include <functional>

namespace feint::motion::synth {

/// How a biped gait carries its upper body: arm swing, trunk twist and lean.
struct GaitStyle {
    float root_height_m = 0.955f;     ///< wanted root height; the legs' reach may lower it
    float reach_m = 0.837f;           ///< most hip-to-ankle distance the IK may use (metres)
    float arm_swing_per_m = 1.0f;     ///< shoulder swing per metre of the opposite foot's lead
    float arm_spread = 0.07f;         ///< shoulder abduction (radians)
    float elbow_bend = 0.2f;          ///< elbow flexion at rest (radians)
    float chest_twist_per_m = 0.25f;  ///< chest counter-rotation per metre of foot lead
    float lean_at_speed = 0.05f;      ///< forward lean at `lean_speed` (radians)
    double lean_speed = 0.95 / 30.0;  ///< speed of full lean (metres per frame)
    float toe_lift = 0.2f;            ///< toes raised mid-swing (radians)
};

/// A walking figure: the root follows a RootPath, each foot follows its StepPlan (ankle
/// targets, feet level on the ground), the root height is the wanted height, lowered softly
/// where the legs cannot reach their feet, and the arms swing with the opposite leg.
class GaitBuilder {
  public:
    /// Tweaks a frame's state before the root height is fitted (frame, state).
    using Extra = std::function<void(double, BodyState&)>;

    GaitBuilder(const PoseRig& rig, RootPath path, StepPlan left, StepPlan right,
                GaitStyle style = {}, Extra extra = {});

    /// The body state at a frame.
    BodyState state(double frame) const;
    /// The pose at a frame.
    Pose pose(double frame) const { return m_rig.build(state(frame)); }

    /// The ground track the root follows.
    const RootPath& path() const { return m_path; }

  private:
    const PoseRig& m_rig;
    RootPath m_path;
    StepPlan m_feet[2];
    GaitStyle m_style;
    Extra m_extra;
};

}  // namespace feint::motion::synth
