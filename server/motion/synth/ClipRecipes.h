#pragma once

#include "motion/Pose.h"
#include "motion/synth/SynthSettings.h"

#include <vector>

namespace feint::motion::synth {

/// The frames of one clip of Figure 6.1 (ids 1..22 except the inverse clips 15..18, which the
/// library derives) or of the knockout clips (23 Collapse, 24 Lie), in the clip's own frame
/// (frame 0 stands at the identity placement).
///
/// How they fit together: every clip of the standing group starts and ends in the same
/// neutral stance, held still for `blend_frames` frames; the walk clips are cut from one gait
/// whose phase 0 is the left heel strike and 0.5 the right one, so that a clip ending at a
/// phase ends with the very frames a clip starting at it begins with; the crawl clips start and
/// end in one crawl pose. The collapse starts in the neutral stance and ends in the lying pose
/// that Lie holds.
std::vector<Pose> clipFrames(int id, int frame_count, const SynthSettings& settings);

}  // namespace feint::motion::synth
