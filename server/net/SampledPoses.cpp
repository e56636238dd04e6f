#include "net/SampledPoses.h"

#include "motion/SegmentPlayback.h"

namespace feint::net {

SampledPoses::SampledPoses(const motion::MotionLibrary& library, const world::World& world,
                           const std::vector<world::AvatarHandle>& avatar_by_id,
                           const world::FieldBounds& bounds, std::uint32_t time_ms)
    : m_library(library),
      m_world(world),
      m_avatar_by_id(avatar_by_id),
      m_poses(avatar_by_id.size()),
      m_tried(avatar_by_id.size(), 0) {
    m_header.time_ms = time_ms;
    m_header.bounds_min_m = {bounds.min.x, -1.0f, bounds.min.y};
    m_header.bounds_max_m = {bounds.max.x, 5.0f, bounds.max.y};
}

const protocol::AvatarPose* SampledPoses::pose(protocol::AvatarId id) {
    if (id >= m_avatar_by_id.size()) {
        return nullptr;
    }
    if (m_tried[id] == 0) {
        m_tried[id] = 1;
        ++m_sampled;
        const world::Avatar* a = m_world.avatar(m_avatar_by_id[id]);
        if (a != nullptr && !a->segments.empty()) {
            // The segment playing now is the last one that has started; blend with the one
            // before.
            const double now = m_world.time();
            std::size_t cur = 0;
            for (std::size_t i = 0; i < a->segments.size(); ++i) {
                if (a->segments[i].start_time_s <= now + 1e-9) {
                    cur = i;
                }
            }
            const motion::MotionSegment* prev = cur > 0 ? &a->segments[cur - 1] : nullptr;
            const motion::Pose pose = motion::segmentPose(m_library, a->segments[cur], prev, now);
            protocol::AvatarPose ap;
            ap.avatar = id;
            ap.root_m = pose.root;
            for (std::size_t p = 0; p < protocol::kPartCount; ++p) {
                ap.rotations[p] = pose.rotations[p];
            }
            m_poses[id] = ap;
        }
    }
    return m_poses[id] ? &*m_poses[id] : nullptr;
}

protocol::PoseSnapshot SampledPoses::snapshot(const std::vector<protocol::AvatarId>& avatars) {
    protocol::PoseSnapshot snap = m_header;
    const auto add = [&](protocol::AvatarId id) {
        if (const protocol::AvatarPose* p = pose(id)) {
            snap.avatars.push_back(*p);
        }
    };
    if (avatars.empty()) {
        snap.avatars.reserve(m_avatar_by_id.size());
        for (std::size_t i = 0; i < m_avatar_by_id.size(); ++i) {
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
