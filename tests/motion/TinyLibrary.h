#pragma once

#include "motion/MotionLibrary.h"

#include <vector>

namespace feint::motion::test {

/// Clip 1 (5 frames): standing, the root moving 0.1 m forward and rising 0.01 m a frame.
/// Clip 2 (5 frames): standing 0.05 m lower, moving 0.2 m forward a frame. Each may follow
/// the other; blend overlap 2, 30 fps.
inline std::vector<Clip> tinyClips() {
    std::vector<Clip> clips(2);
    for (int k = 0; k < 5; ++k) {
        Pose a;
        a.root = {0.0f, 0.95f + 0.01f * k, 0.1f * k};
        clips[0].frames.push_back(a);
        Pose b;
        b.root = {0.0f, 0.90f, 0.2f * k};
        clips[1].frames.push_back(b);
    }
    clips[0].id = 1;
    clips[0].name = "one";
    clips[0].next = {2};
    clips[1].id = 2;
    clips[1].name = "two";
    clips[1].next = {1};
    return clips;
}

/// The tiny library of tinyClips().
inline MotionLibrary tinyLibrary() {
    return MotionLibrary(30.0f, 2, tinyClips());
}

}  // namespace feint::motion::test
