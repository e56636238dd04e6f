#include "motion/Clip.h"

#include "motion/PlacedPose.h"

#include <algorithm>
#include <cmath>

namespace feint::motion {

std::vector<Pose> rebasedFrames(const std::vector<Pose>& frames) {
    std::vector<Pose> out;
    if (frames.empty()) {
        return out;
    }
    const Placement base = groundOf(frames.front());
    out.reserve(frames.size());
    for (const Pose& pose : frames) {
        out.push_back(unplacePose(base, pose));
    }
    return out;
}

std::vector<Pose> reversedFrames(const std::vector<Pose>& frames) {
    std::vector<Pose> reversed(frames.rbegin(), frames.rend());
    return rebasedFrames(reversed);
}

Pose sampleClip(const Clip& clip, double frame) {
    const int last = clip.frameCount() - 1;
    const double f = std::clamp(frame, 0.0, static_cast<double>(last));
    const int i = std::min(static_cast<int>(std::floor(f)), last);
    const float t = static_cast<float>(f - i);
    if (i >= last || t <= 0.0f) {
        return clip.frames[static_cast<std::size_t>(i)];
    }
    return blendPoses(clip.frames[static_cast<std::size_t>(i)],
                      clip.frames[static_cast<std::size_t>(i + 1)], t);
}

}  // namespace feint::motion
