#pragma once

#include "motion/MotionLibrary.h"
#include "protocol/PoseSnapshot.h"
#include "world/FieldBounds.h"
#include "world/World.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace feint::net {

/// The sampled poses of a room's avatars at the world's time (protocol/README.md, "Sampled
/// poses"): each avatar's segment playing then, blended with the one before it, as every client
/// evaluates the stream. Each avatar is sampled once, when first asked for, however many
/// sessions' snapshots hold it: one sampler serves a tick. The quantization box of its
/// snapshots is the field's bounds, from 1 m below the ground to 5 m above.
class SampledPoses {
  public:
    SampledPoses(const motion::MotionLibrary& library, const world::World& world,
                 const std::vector<world::AvatarHandle>& avatar_by_id,
                 const world::FieldBounds& bounds, std::uint32_t time_ms);

    /// A snapshot of the avatars asked for, in that order (empty: every avatar, by id); ids with
    /// no avatar, or an avatar with no segment yet, are left out.
    protocol::PoseSnapshot snapshot(const std::vector<protocol::AvatarId>& avatars);
    /// Avatars sampled so far (the work a test can bound).
    std::size_t sampled() const { return m_sampled; }

  private:
    const protocol::AvatarPose* pose(protocol::AvatarId id);

    const motion::MotionLibrary& m_library;
    const world::World& m_world;
    const std::vector<world::AvatarHandle>& m_avatar_by_id;
    protocol::PoseSnapshot m_header;                           // time and bounds, no avatar
    std::vector<std::optional<protocol::AvatarPose>> m_poses;  // by id, once sampled
    std::vector<char> m_tried;                                 // by id: 1 once sampled
    std::size_t m_sampled = 0;
};

}  // namespace feint::net
