#include "world/AvatarCollision.h"

#include <algorithm>
#include <vector>

namespace feint::world {
namespace {

// Frame by frame against the candidates (every static box and moving object that may touch the
// clip's bound): a frame whose bound touches none of them, and stays within the field, cannot
// collide; the others are checked part by part. Chunks of frames whose bound touches nothing
// are passed over whole (a chunk's bound contains its frames' bounds).
std::optional<int> framesAgainst(const Scene& scene, const ClipVolumes& volumes, int clip,
                                 const motion::PlacementTransform& placement, double start_time_s,
                                 int frame_begin, int frame_end, bool may_leave,
                                 const std::vector<int>& statics, const std::vector<int>& movers) {
    const std::vector<Box>& boxes = scene.staticBoxes();
    const std::vector<MovingObject>& moving = scene.movingObjects();
    const double fps = volumes.fps();
    const auto near = [&](const motion::Aabb& bound, bool& leave) {
        leave = may_leave && !scene.bounds().contains(bound);
        bool touches = leave;
        for (std::size_t k = 0; !touches && k < statics.size(); ++k) {
            touches = boxes[static_cast<std::size_t>(statics[k])].box.overlaps(bound);
        }
        for (std::size_t k = 0; !touches && k < movers.size(); ++k) {
            touches = moving[static_cast<std::size_t>(movers[k])].sweptBound().overlaps(bound);
        }
        return touches;
    };
    PlacedParts parts;
    thread_local std::vector<motion::Aabb> during;  // a mover's boxes over a frame's span
    for (int f = frame_begin; f < frame_end;) {
        const int chunk = f / ClipVolumes::kChunkFrames;
        const int chunk_end = std::min(frame_end, (chunk + 1) * ClipVolumes::kChunkFrames);
        bool leave = false;
        if (!near(volumes.chunkBox(clip, chunk, placement), leave)) {
            f = chunk_end;
            continue;
        }
        for (; f < chunk_end; ++f) {
            if (!near(volumes.frameBox(clip, f, placement), leave)) {
                continue;
            }
            volumes.placedParts(clip, f, placement, parts);
            if (leave) {
                for (std::size_t p = 0; p < motion::kBodyPartCount; ++p) {
                    if (!scene.bounds().contains(parts.box(p))) {
                        return f;
                    }
                }
            }
            for (int s : statics) {
                if (parts.anyOverlaps(boxes[static_cast<std::size_t>(s)].box)) {
                    return f;
                }
            }
            // The frame is held until the next one: the world may sample it at any time of
            // that span (its ticks need not fall on frames), and the object moves meanwhile.
            const double t = start_time_s + f / fps;
            const double t_next = start_time_s + (f + 1) / fps;
            for (int m : movers) {
                moving[static_cast<std::size_t>(m)].boxesDuring(t, t_next, during);
                for (const motion::Aabb& b : during) {
                    if (parts.anyOverlaps(b)) {
                        return f;
                    }
                }
            }
        }
    }
    return std::nullopt;
}

}  // namespace

std::optional<int> firstCollidingFrame(const Scene& scene, const ClipVolumes& volumes, int clip,
                                       const motion::Placement& placement, double start_time_s,
                                       int frame_begin, int frame_end) {
    const int n = volumes.frameCount(clip);
    frame_begin = std::max(frame_begin, 0);
    frame_end = std::min(frame_end, n);
    if (frame_begin >= frame_end) {
        return std::nullopt;
    }
    const motion::PlacementTransform transform(placement);
    const motion::Aabb clip_bound = volumes.clipBox(clip, transform, frame_begin, frame_end);
    // Candidates for the whole instance; scratch per thread (planners run in parallel).
    thread_local std::vector<int> statics;
    thread_local std::vector<int> movers;
    statics.clear();
    movers.clear();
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
    return framesAgainst(scene, volumes, clip, transform, start_time_s, frame_begin, frame_end,
                         may_leave, statics, movers);
}

std::optional<int> firstCollidingFrame(const Scene& scene, const ClipVolumes& volumes,
                                       const NearbyObstacles& near, int clip,
                                       const motion::PlacementTransform& placement,
                                       double start_time_s, int frame_begin, int frame_end) {
    const int n = volumes.frameCount(clip);
    frame_begin = std::max(frame_begin, 0);
    frame_end = std::min(frame_end, n);
    if (frame_begin >= frame_end) {
        return std::nullopt;
    }
    const motion::Aabb clip_bound = volumes.clipBox(clip, placement, frame_begin, frame_end);
    const bool may_leave = !scene.bounds().contains(clip_bound);
    // The region's candidates that touch this instance's bound: what a query for it would give.
    thread_local std::vector<int> statics;
    thread_local std::vector<int> movers;
    statics.clear();
    movers.clear();
    const std::vector<Box>& boxes = scene.staticBoxes();
    for (int s : near.statics()) {
        if (boxes[static_cast<std::size_t>(s)].box.overlaps(clip_bound)) {
            statics.push_back(s);
        }
    }
    const std::vector<MovingObject>& moving = scene.movingObjects();
    for (int m : near.movers()) {
        if (moving[static_cast<std::size_t>(m)].sweptBound().overlaps(clip_bound)) {
            movers.push_back(m);
        }
    }
    if (statics.empty() && movers.empty() && !may_leave) {
        return std::nullopt;
    }
    return framesAgainst(scene, volumes, clip, placement, start_time_s, frame_begin, frame_end,
                         may_leave, statics, movers);
}

std::optional<int> firstCollidingFrameBruteForce(const Scene& scene, const ClipVolumes& volumes,
                                                 int clip, const motion::Placement& placement,
                                                 double start_time_s, int frame_begin,
                                                 int frame_end) {
    const int n = volumes.frameCount(clip);
    frame_begin = std::max(frame_begin, 0);
    frame_end = std::min(frame_end, n);
    motion::PartBoxes parts{};
    for (int f = frame_begin; f < frame_end; ++f) {
        volumes.partBoxes(clip, f, placement, parts);
        const double t = start_time_s + f / static_cast<double>(volumes.fps());
        const double t_next = start_time_s + (f + 1) / static_cast<double>(volumes.fps());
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
                if (m.overlapsDuring(part, t, t_next)) {
                    return f;
                }
            }
        }
    }
    return std::nullopt;
}

}  // namespace feint::world
