#include "net/SampledPoses.h"

#include "motion/SegmentPlayback.h"

namespace feint::net {

protocol::PoseSnapshot samplePoses(const motion::MotionLibrary& library, const world::World& world,
                                   const std::vector<world::AvatarHandle>& avatar_by_id,
                                   const std::vector<protocol::AvatarId>& avatars,
                                   const world::FieldBounds& bounds, std::uint32_t time_ms) {
    const double now = world.time();
    protocol::PoseSnapshot snap;
    snap.time_ms = time_ms;
    snap.bounds_min_m = {bounds.min.x, -1.0f, bounds.min.y};
    snap.bounds_max_m = {bounds.max.x, 5.0f, bounds.max.y};
    const auto add = [&](protocol::AvatarId id) {
        if (id >= avatar_by_id.size()) {
            return;
        }
        const world::Avatar* a = world.avatar(avatar_by_id[id]);
        if (a == nullptr || a->segments.empty()) {
            return;
        }
        // The segment playing now is the last one that has started; blend with the one before.
        std::size_t cur = 0;
        for (std::size_t i = 0; i < a->segments.size(); ++i) {
            if (a->segments[i].start_time_s <= now + 1e-9) {
                cur = i;
            }
        }
        const motion::MotionSegment* prev = cur > 0 ? &a->segments[cur - 1] : nullptr;
        const motion::Pose pose = motion::segmentPose(library, a->segments[cur], prev, now);
        protocol::AvatarPose ap;
        ap.avatar = id;
        ap.root_m = pose.root;
        for (std::size_t p = 0; p < protocol::kPartCount; ++p) {
            ap.rotations[p] = pose.rotations[p];
        }
        snap.avatars.push_back(ap);
    };
    if (avatars.empty()) {
        snap.avatars.reserve(avatar_by_id.size());
        for (std::size_t i = 0; i < avatar_by_id.size(); ++i) {
            add(static_cast<protocol::AvatarId>(i));
        }
    } else {
        for (const protocol::AvatarId id : avatars) {
            add(id);
        }
    }
    return snap;
}

}  // namespace feint::net
