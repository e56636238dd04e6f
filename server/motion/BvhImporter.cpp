#include "motion/BvhImporter.h"

#include "motion/BvhError.h"
#include "motion/BvhRetargeter.h"
#include "motion/PlacedPose.h"

#include <cmath>
#include <optional>
#include <sstream>

namespace feint::motion {
namespace {

bool finitePose(const Pose& pose) {
    if (!std::isfinite(pose.root.x) || !std::isfinite(pose.root.y) || !std::isfinite(pose.root.z)) {
        return false;
    }
    for (const glm::quat& q : pose.rotations) {
        if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) ||
            !std::isfinite(q.z)) {
            return false;
        }
    }
    return true;
}

std::string number(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

std::string seconds(double s) {
    std::ostringstream out;
    out.precision(4);
    out << s << " s";
    return out.str();
}

}  // namespace

BvhImport importBvh(const BvhFile& file, const BvhSkeletonMap& map,
                    const BvhImportSettings& settings, const std::string& origin) {
    if (!(settings.fps >= 1.0 && settings.fps <= 240.0)) {
        throw BvhError(origin, 0, "the target frame rate must lie in [1, 240] fps");
    }
    const int last_source = file.frame_count - 1;
    if (settings.first_frame < 0 || settings.first_frame > last_source) {
        throw BvhError(origin, 0,
                       "first frame " + std::to_string(settings.first_frame) +
                           " is outside the file's frames 0.." + std::to_string(last_source));
    }
    if (settings.last_frame != -1 &&
        (settings.last_frame <= settings.first_frame || settings.last_frame > last_source)) {
        throw BvhError(origin, 0,
                       "last frame " + std::to_string(settings.last_frame) + " must lie in " +
                           std::to_string(settings.first_frame + 1) + ".." +
                           std::to_string(last_source));
    }
    if (settings.frame_count < 0 || settings.frame_count == 1) {
        throw BvhError(origin, 0, "a clip needs at least 2 frames");
    }
    const double dt = file.frame_time_s;
    const double step = 1.0 / settings.fps;
    const double first_s = settings.first_frame * dt;
    const int last = settings.last_frame == -1 ? last_source : settings.last_frame;
    // Frames that fit into [first, last] at the target rate (a hair of slack for rounding).
    const auto fitting = [&](double span_s) {
        return static_cast<int>(std::floor(span_s / step + 1e-6)) + 1;
    };

    BvhImport result;
    result.first_time_s = first_s;
    int count = 0;
    double sample_step = step;
    if (settings.frame_count == 0) {
        count = fitting((last - settings.first_frame) * dt);
    } else if (settings.stretch) {
        if (last <= settings.first_frame) {
            throw BvhError(origin, 0, "nothing to stretch: the range holds one frame");
        }
        count = settings.frame_count;
        sample_step = (last - settings.first_frame) * dt / (count - 1);
        result.speed = sample_step / step;
    } else {
        count = settings.frame_count;
        const double needed_s = (count - 1) * step;
        if (settings.last_frame == -1) {
            if (first_s + needed_s > last_source * dt + 1e-9) {
                throw BvhError(origin, 0,
                               std::to_string(count) + " frames at " + number(settings.fps) +
                                   " fps need " + seconds(needed_s) + " from frame " +
                                   std::to_string(settings.first_frame) + ", the file holds " +
                                   seconds(last_source * dt - first_s) +
                                   " after it (start earlier, or stretch)");
            }
        } else {
            const int fits = fitting((last - settings.first_frame) * dt);
            if (fits != count) {
                throw BvhError(origin, 0,
                               "frames " + std::to_string(settings.first_frame) + ":" +
                                   std::to_string(last) + " give " + std::to_string(fits) +
                                   " frames at the target " + "rate, the clip needs " +
                                   std::to_string(count) +
                                   " (give only the first frame, or stretch)");
            }
        }
    }
    if (count < 2) {
        throw BvhError(origin, 0, "the range holds fewer than 2 frames at the target rate");
    }

    const BvhRetargeter retargeter(file, map, origin, settings.units_to_metres,
                                   settings.scale_to_figure);
    result.root_scale = retargeter.rootScale();
    std::vector<std::optional<Pose>> cache(static_cast<std::size_t>(file.frame_count));
    const auto sourcePose = [&](int f) -> const Pose& {
        std::optional<Pose>& slot = cache[static_cast<std::size_t>(f)];
        if (!slot) {
            slot = retargeter.pose(f);
        }
        return *slot;
    };
    std::vector<Pose> world;
    world.reserve(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k) {
        const double t = first_s + k * sample_step;
        double f = t / dt;
        if (std::fabs(f - std::round(f)) < 1e-4) {
            f = std::round(f);  // on a source frame: no blend from rounding noise
        }
        f = std::min(std::max(f, 0.0), static_cast<double>(last_source));
        const int i = static_cast<int>(std::floor(f));
        const float w = static_cast<float>(f - i);
        Pose pose = (i >= last_source || w <= 0.0f)
                        ? sourcePose(i)
                        : blendPoses(sourcePose(i), sourcePose(i + 1), w);
        if (!finitePose(pose)) {
            throw BvhError(origin, file.first_motion_line + i,
                           "frame " + std::to_string(i) + " gives a pose that is not finite");
        }
        world.push_back(pose);
        result.last_time_s = t;
    }
    result.frames = rebasedFrames(world);
    return result;
}

MotionLibrary replaceClipFrames(const MotionLibrary& library, int clip_id,
                                std::vector<Pose> frames) {
    if (!library.hasClip(clip_id)) {
        throw MotionLibraryError("clip " + std::to_string(clip_id) +
                                 ": no such clip in the library");
    }
    std::vector<Clip> clips = library.clips();
    Clip& clip = clips[static_cast<std::size_t>(clip_id - 1)];
    const std::string where = "clip " + std::to_string(clip.id) + " (" + clip.name + ")";
    if (clip.inverse_of != 0) {
        throw MotionLibraryError(where + ": is the inverse of clip " +
                                 std::to_string(clip.inverse_of) + "; replace that one");
    }
    if (static_cast<int>(frames.size()) != clip.frameCount()) {
        throw MotionLibraryError(where + ", field 'frames': declares " +
                                 std::to_string(clip.frameCount()) + " frames, the import has " +
                                 std::to_string(frames.size()));
    }
    clip.frames = std::move(frames);
    return MotionLibrary(library.fps(), library.blendFrames(), std::move(clips));
}

}  // namespace feint::motion
