#pragma once

#include "motion/MotionLibrary.h"
#include "protocol/PoseSnapshot.h"
#include "world/FieldBounds.h"
#include "world/World.h"

#include <cstdint>
#include <vector>

namespace feint::net {

/// The sampled poses of a room's avatars at the world's time (protocol/README.md, "Sampled
/// poses"): each avatar's segment playing then, blended with the one before it, as every client
/// evaluates the stream. `avatars` lists the ids asked for (empty: every avatar, by id); ids
/// with no avatar, or an avatar with no segment yet, are left out. The quantization box is the
/// field's bounds, from 1 m below the ground to 5 m above.
protocol::PoseSnapshot samplePoses(const motion::MotionLibrary& library, const world::World& world,
                                   const std::vector<world::AvatarHandle>& avatar_by_id,
                                   const std::vector<protocol::AvatarId>& avatars,
                                   const world::FieldBounds& bounds, std::uint32_t time_ms);

}  // namespace feint::net
