#pragma once

#include "motion/MotionLibrary.h"
#include "motion/synth/SynthSettings.h"

#include <string>

namespace feint::motion::synth {

/// The `source` string written into a synthesized library file.
inline constexpr const char* kSynthSource =
    "feint-motion synth: procedural keyframed gaits (no captured data)";

/// The default motion library: the 22 clips of Figure 6.1 (ids, names, frame counts and
/// successors as in the thesis) with their preferences mu_motion, then the two knockout clips
/// (23 Collapse into 24 Lie, which loops), synthesized procedurally.
/// Deterministic: the same settings give the same library, number for number.
MotionLibrary synthesizeMotionLibrary(const SynthSettings& settings = {});

}  // namespace feint::motion::synth
