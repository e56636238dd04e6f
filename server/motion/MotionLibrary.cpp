#include "motion/MotionLibrary.h"

#include "motion/PlacedPose.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace feint::motion {
namespace {

[[noreturn]] void fail(const Clip& clip, const std::string& field, const std::string& what) {
    throw MotionLibraryError("clip " + std::to_string(clip.id) + " (" + clip.name + "), field '" +
                             field + "': " + what);
}

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void checkFrames(const Clip& clip) {
    for (std::size_t f = 0; f < clip.frames.size(); ++f) {
        const Pose& pose = clip.frames[f];
        if (!finite(pose.root)) {
            fail(clip, "poses[" + std::to_string(f) + "]", "root position is not finite");
        }
        for (std::size_t p = 0; p < kBodyPartCount; ++p) {
            const glm::quat& q = pose.rotations[p];
            const float len = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
            if (!std::isfinite(len) || std::fabs(len - 1.0f) > 1e-3f) {
                fail(clip, "poses[" + std::to_string(f) + "]",
                     "rotation of " + std::string(bodyPartName(kAllBodyParts[p])) +
                         " is not a unit quaternion");
            }
        }
    }
}

}  // namespace

MotionLibrary::MotionLibrary(float fps, int blend_frames, std::vector<Clip> clips)
    : m_fps(fps), m_blend_frames(blend_frames) {
    if (!(fps > 0.0f) || !std::isfinite(fps)) {
        throw MotionLibraryError("field 'fps': must be a positive number");
    }
    if (blend_frames < 1) {
        throw MotionLibraryError("field 'blend_frames': must be 1 or more");
    }
    if (clips.empty()) {
        throw MotionLibraryError("field 'clips': the library holds no clip");
    }
    const int count = static_cast<int>(clips.size());
    for (int i = 0; i < count; ++i) {
        Clip& clip = clips[static_cast<std::size_t>(i)];
        if (clip.id != i + 1) {
            fail(clip, "id", "expected " + std::to_string(i + 1) + " (ids run 1..N in order)");
        }
        if (clip.name.empty()) {
            fail(clip, "name", "is empty");
        }
        if (!(clip.preference >= 0.0f && clip.preference <= 1.0f)) {
            fail(clip, "preference", "must lie in [0, 1]");
        }
        if (clip.next.empty()) {
            fail(clip, "next", "a clip needs at least one successor");
        }
        for (int n : clip.next) {
            if (n < 1 || n > count) {
                fail(clip, "next", "unknown successor id " + std::to_string(n));
            }
        }
        if (clip.goes_on != 0 &&
            std::find(clip.next.begin(), clip.next.end(), clip.goes_on) == clip.next.end()) {
            fail(clip, "goes_on", "must be one of 'next'");
        }
    }
    // Knockout clips form a graph of their own: entered only by the server, never left.
    const auto named = [&](int id) {
        const Clip& other = clips[static_cast<std::size_t>(id - 1)];
        return "clip " + std::to_string(id) + " (" + other.name + ")";
    };
    const auto knockout = [&](int id) { return clips[static_cast<std::size_t>(id - 1)].knockout; };
    for (const Clip& clip : clips) {
        if (clip.goes_on != 0 && knockout(clip.goes_on) != clip.knockout) {
            fail(clip, "goes_on",
                 clip.knockout ? "a knockout clip goes on only into a knockout clip; " +
                                     named(clip.goes_on) + " is not one"
                               : named(clip.goes_on) +
                                     " is a knockout clip: only a knockout clip goes on into one");
        }
        for (int n : clip.next) {
            if (clip.knockout && !knockout(n)) {
                fail(clip, "next",
                     "a knockout clip is followed only by knockout clips; " + named(n) +
                         " is not one");
            }
            if (!clip.knockout && knockout(n)) {
                fail(clip, "next",
                     named(n) +
                         " is a knockout clip: only the server starts one, and only a "
                         "knockout clip may follow one");
            }
        }
    }
    // Inverse clips take their source's frames, backwards; their own frame count must match.
    for (Clip& clip : clips) {
        if (clip.inverse_of == 0) {
            continue;
        }
        if (clip.inverse_of < 1 || clip.inverse_of > count) {
            fail(clip, "inverse_of", "unknown clip id " + std::to_string(clip.inverse_of));
        }
        const Clip& source = clips[static_cast<std::size_t>(clip.inverse_of - 1)];
        if (source.inverse_of != 0) {
            fail(clip, "inverse_of", "the source clip is itself an inverse");
        }
        const std::size_t expected = clip.frames.size();
        clip.frames = reversedFrames(source.frames);
        if (expected != 0 && expected != clip.frames.size()) {
            fail(clip, "frames",
                 "declares " + std::to_string(expected) + " frames but its source has " +
                     std::to_string(clip.frames.size()));
        }
    }
    for (Clip& clip : clips) {
        if (clip.frameCount() <= blend_frames || clip.frameCount() < 2) {
            fail(clip, "frames",
                 "a clip needs more frames than the blend overlap (" +
                     std::to_string(blend_frames) + ")");
        }
        checkFrames(clip);
        clip.ground.clear();
        for (const Pose& pose : clip.frames) {
            clip.ground.push_back(groundOf(pose));
        }
    }
    m_clips = std::move(clips);
    for (const Clip& clip : m_clips) {
        m_successor_placement.push_back(
            clip.ground[static_cast<std::size_t>(clip.frameCount() - m_blend_frames)]);
    }
}

}  // namespace feint::motion
