#pragma once

#include "motion/BodyPart.h"
#include "world/Handle.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>

namespace feint::world {

struct AvatarTag;
struct RocketTag;
/// A handle of an avatar in a World.
using AvatarHandle = Handle<AvatarTag>;
/// A handle of a rocket in a World.
using RocketHandle = Handle<RocketTag>;

/// What happened. Every launched rocket ends in exactly one of RocketHit, RocketExploded and
/// RocketExpired.
enum class WorldEventKind {
    RocketLaunched,   ///< a rocket left its launch point
    RocketHit,        ///< a rocket hit an avatar's part and exploded
    RocketExploded,   ///< a rocket hit an obstacle (static or moving) and exploded
    RocketExpired,    ///< a rocket outlived its lifetime without hitting anything
    SegmentAppended,  ///< an avatar committed its next motion segment
    /// An avatar's motion was started over (World::restartMotion, World::respawnAvatar): the
    /// segment does not follow the one before it, so it says where it stands.
    MotionRestarted,
};

/// The name of an event kind ("rocket_hit", ...), for logs and JSON.
const char* worldEventKindName(WorldEventKind kind);

/// One event of a world step; the caller drains them (World::drainEvents).
struct WorldEvent {
    WorldEventKind kind = WorldEventKind::RocketLaunched;
    double time_s = 0.0;          ///< when it happened (seconds)
    std::uint32_t rocket_id = 0;  ///< the rocket's id (rocket events)
    RocketHandle rocket;          ///< the rocket's handle (stale once it ended)
    AvatarHandle
        avatar;  ///< the avatar hit (RocketHit) or moving (SegmentAppended, MotionRestarted)
    motion::BodyPart part = motion::BodyPart::Pelvis;  ///< the part hit (RocketHit)
    std::string object;                                ///< the obstacle hit (RocketExploded)
    std::string object_part;                           ///< the obstacle's part hit (RocketExploded)
    glm::vec3 position{0.0f};                          ///< where (metres)
    double damage = 0.0;                               ///< health taken (RocketHit)
    double health_after = 0.0;  ///< the avatar's health after the hit (RocketHit)
    int shooter = -1;           ///< who fired (rocket events)
    int clip = 0;               ///< the clip appended (SegmentAppended, MotionRestarted)
};

}  // namespace feint::world
