#pragma once

#include "motion/Pose.h"
#include "motion/synth/BodyState.h"
#include "motion/synth/PoseRig.h"
#include "motion/synth/RootPath.h"
#include "motion/synth/StepPlan.h"

#include <array>
#include <functional>

namespace feint::motion::synth {

/// The four contacts of a crawl, in StepPlan order.
enum class CrawlLimb { HandLeft, HandRight, KneeLeft, KneeRight };

/// A figure on hands and knees: trunk near horizontal, thighs down to planted knees, shins
/// and the tops of the feet on the ground behind, arms down to flat hands. The root follows a
/// RootPath; each hand and knee its StepPlan; the pose is then set on the ground.
class CrawlBuilder {
  public:
    /// Tweaks a frame's state (frame, state) before it is posed.
    using Extra = std::function<void(double, BodyState&)>;

    CrawlBuilder(const PoseRig& rig, RootPath path, std::array<StepPlan, 4> limbs,
                 Extra extra = {});

    /// Where a limb rests relative to the root's placement (forward, left; metres).
    static glm::vec2 restOffset(const PoseRig& rig, CrawlLimb limb);

    /// The plant of a limb at rest for a root placement on a path at a frame.
    static glm::vec2 restPosition(const PoseRig& rig, const RootPath& path, double frame,
                                  CrawlLimb limb);

    /// The body state at a frame (before it is set on the ground).
    BodyState state(double frame) const;
    /// The grounded pose at a frame.
    Pose pose(double frame) const;

  private:
    const PoseRig& m_rig;
    RootPath m_path;
    std::array<StepPlan, 4> m_limbs;
    Extra m_extra;
};

}  // namespace feint::motion::synth
