#include "world/AvatarCollision.h"

#include <algorithm>
#include <vector>

namespace feint::world {

std::optional<int> firstCollidingFrame(const Scene& scene, const ClipVolumes& volumes, int clip,
                                       const motion::Placement& placement, double start_time_s,
                                       int frame_begin, int frame_end) {
    const int n = volumes.frameCount(clip);
    frame_begin = std::max(frame_begin, 0);
    frame_end = std::min(frame_end, n);
    if (frame_begin >= frame_end) {
        return std::nullopt;
    }
    const motion::Aabb clip_bound = volumes.clipBound(clip, placement, frame_begin, frame_end);
    // Candidates for the whole instance; scratch per thread (planners run in parallel).
    thread_local std::vector<int> statics;
    thread_local std::vector<int> movers;
    statics.clear();
    movers.clear();
    const std::vector<Box>& boxes = scene.staticBoxes();
    scene.broadphase().query(clip_bound, statics);
    const std::vector<MovingObject>& moving = scene.movingObjects();
    for (std::size_t i = 0; i < moving.size(); ++i) {
        if (moving[i].sweptBound().overlaps(clip_bound)) {
            movers.push_back(static_cast<int>(i));
        }
    }
    const bool may_leave = !scene.bounds().contains(clip_bound);
    if (statics.empty() && movers.empty() && !may_leave) {
        return std::nullopt;
    }
    const double fps = volumes.fps();
    motion::PartBoxes parts{};
    for (int f = frame_begin; f < frame_end; ++f) {
        const motion::Aabb fb = volumes.frameBound(clip, f, placement);
        const bool leave = may_leave && !scene.bounds().contains(fb);
        bool near = leave;
        for (std::size_t k = 0; !near && k < statics.size(); ++k) {
            near = boxes[static_cast<std::size_t>(statics[k])].box.overlaps(fb);
        }
        for (std::size_t k = 0; !near && k < movers.size(); ++k) {
            near = moving[static_cast<std::size_t>(movers[k])].sweptBound().overlaps(fb);
        }
        if (!near) {
            continue;
        }
        volumes.partBoxes(clip, f, placement, parts);
        const double t = start_time_s + f / fps;
        for (const motion::Aabb& part : parts) {
            if (leave && !scene.bounds().contains(part)) {
                return f;
            }
            for (int s : statics) {
                if (boxes[static_cast<std::size_t>(s)].box.overlaps(part)) {
                    return f;
                }
            }
            for (int m : movers) {
                if (moving[static_cast<std::size_t>(m)].overlapsAt(part, t)) {
                    return f;
                }
            }
        }
    }
    return std::nullopt;
}

std::optional<int> firstCollidingFrameBruteForce(const Scene& scene, const ClipVolumes& volumes,
                                                 int clip, const motion::Placement& placement,
                                                 double start_time_s, int frame_begin,
                                                 int frame_end) {
    const int n = volumes.frameCount(clip);
    frame_begin = std::max(frame_begin, 0);
    frame_end = std::min(frame_end, n);
    motion::PartBoxes parts{};
    std::vector<motion::Aabb> moving_boxes;
    for (int f = frame_begin; f < frame_end; ++f) {
        volumes.partBoxes(clip, f, placement, parts);
        const double t = start_time_s + f / static_cast<double>(volumes.fps());
        for (const motion::Aabb& part : parts) {
            if (!scene.bounds().contains(part)) {
                return f;
            }
            for (const Box& b : scene.staticBoxes()) {
                if (b.box.overlaps(part)) {
                    return f;
                }
            }
            for (const MovingObject& m : scene.movingObjects()) {
                m.boxesAt(t, moving_boxes);
                for (const motion::Aabb& mb : moving_boxes) {
                    if (mb.overlaps(part)) {
                        return f;
                    }
                }
            }
        }
    }
    return std::nullopt;
}

}  // namespace feint::world
