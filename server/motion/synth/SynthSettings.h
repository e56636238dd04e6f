#pragma once

namespace feint::motion::synth {

/// What the procedural synthesizer of the default library is asked for.
struct SynthSettings {
    float fps = 30.0f;             ///< frames per second of every clip
    int blend_frames = 4;          ///< n of Figure 6.3; clips are cut to overlap by this much
    float walk_speed_mps = 0.95f;  ///< steady walking speed (metres per second)
};

}  // namespace feint::motion::synth
