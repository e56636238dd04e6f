#pragma once

#include "motion/MotionLibrary.h"
#include "motion/MotionSegment.h"
#include "net/RoomInput.h"
#include "protocol/ContinuationCodec.h"
#include "protocol/RocketCodec.h"
#include "protocol/ServerMessages.h"
#include "world/World.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include <vector>

namespace feint::net {

/// Whether a client can tell `segment` from the one before it, so that a stream of protocol
/// version 2 leaves it out: its clip is the one its predecessor's clip goes on with (`goes_on`).
/// An appended segment always starts at its predecessor's start plus its advance, where the
/// predecessor's successors stand, so the clip alone decides.
bool predictable(const motion::MotionLibrary& library, const motion::MotionSegment& previous,
                 const motion::MotionSegment& segment);

/// The ids the stream gives avatars: `by_id[id]` is the world's avatar of protocol id `id`, and
/// `by_slot[i]` the id of the avatar in world slot i (-1: none). Both are the room's.
struct StreamIds {
    const std::vector<world::AvatarHandle>& by_id;
    const std::vector<int>& by_slot;

    /// The id of a live avatar of the room; none for a handle it does not know (or a stale one).
    std::optional<protocol::AvatarId> of(world::AvatarHandle h) const;
};

/// A segment as the protocol sends it in a message of time `now_ms` (its start as an offset).
protocol::SegmentEvent segmentEvent(protocol::AvatarId id, const motion::MotionSegment& s,
                                    std::int64_t now_ms);

/// A rocket as players learn of it: where it is at `now_s`, its velocity, its life left.
protocol::RocketLaunched launchedMessage(const world::Rocket& r, double now_s);

/// The outcome's name of a rocket's end event ("hit", "obstacle", "expired").
const char* rocketOutcomeName(world::WorldEventKind kind);

/// One of a tick's segments, with what the stream's versions need to know of it.
struct TickSegment {
    protocol::SegmentEvent event;
    /// Its clip is the one its predecessor's goes on with: versions 2 and 3 leave it out.
    bool predictable = false;
    /// It follows a segment the clients hold (appended to an avatar of an earlier tick):
    /// version 3 sends it as a continuation.
    bool continuation = false;
};

/// What a tick sends to the sessions of one protocol version: its events (`seg` with the
/// segments that version sends as tuples), for version 3 and later the continuation frame that
/// goes before them (none when no segment continues), and for version 5 the rocket frame that
/// goes between the two with the launches, ends and health that the events then leave out
/// (none when the tick has none).
struct VersionedTick {
    protocol::Events events;
    std::optional<protocol::ContinuationFrame> continuations;
    std::optional<protocol::RocketFrame> rockets;
};

/// A tick's segments in the order clients apply them: first every segment of the avatars
/// spawned in it (`spawned`, ids; their spawn carries them), then those of the avatars whose
/// motion started over (MotionRestarted `events`: from that segment on, never continuations),
/// then for the others the segments the world appended (its SegmentAppended `events`), each
/// avatar's in the order of its queue.
std::vector<TickSegment> tickSegments(const world::World& world,
                                      const motion::MotionLibrary& library,
                                      const std::vector<world::WorldEvent>& events,
                                      const std::vector<protocol::AvatarId>& spawned,
                                      const StreamIds& ids, std::int64_t now_ms);

/// Appends to `out` a tick's rocket launches and ends (from the world's `events`, in their
/// order), and the health that the hits changed.
void addRocketEvents(protocol::Events& out, const world::World& world,
                     const std::vector<world::WorldEvent>& events, const StreamIds& ids);

/// Appends avatar `id` (world avatar `h`) as a keyframe lists it: its spawn (its health, its
/// pilot) to `avatars` and every segment it holds to `segments`, in a message of time `now_ms`.
/// Nothing for a handle the world does not know.
void addAvatarState(const world::World& world, world::AvatarHandle h, protocol::AvatarId id,
                    std::optional<protocol::PlayerId> pilot, std::int64_t now_ms,
                    std::vector<protocol::AvatarSpawned>& avatars,
                    std::vector<protocol::SegmentEvent>& segments);

/// The world's part of a keyframe at `now_ms`: every avatar (its health, `pilot_of` it) with
/// its segments, and the rockets in flight. The players are the room's to add.
protocol::Keyframe worldKeyframe(
    const world::World& world, const StreamIds& ids,
    const std::function<std::optional<protocol::PlayerId>(world::AvatarHandle)>& pilot_of,
    std::int64_t now_ms);

/// A tick for sessions of `version`: `events` has every list but `seg`, which `segments` gives
/// in the order the clients apply them. Version 1 gets every segment as a tuple; 2 leaves out
/// the predictable ones; 3 also sends the continuing ones as continuations, ordered by avatar
/// (a continuation whose start does not come after its avatar's previous one in the frame stays
/// a tuple). Versions before 4 get no knockouts, scores or round, and the spawns of
/// `respawned` avatars (which they hold already) as health changes. Version 5 gets the
/// launches, ends and health changes in a rocket frame instead of the events.
VersionedTick forVersion(const protocol::Events& events, const std::vector<TickSegment>& segments,
                         int version, const std::set<protocol::AvatarId>& respawned = {});

/// A tick's frames for `session` (0: every session of `version`), in the order they go out: its
/// continuation frame, its rocket frame, then its events messages split to fit the limits
/// (splitEvents). All droppable: a client that skips one waits for its next keyframe.
std::vector<RoomOutput> tickFrames(const VersionedTick& tick, std::uint64_t session, int version);

/// A tick's broadcasts to the sessions of each of `versions`, in the order they go out: for
/// each version (forVersion), its continuation frame, its rocket frame, then its events messages
/// split to fit the limits (splitEvents). All droppable: a client that skips one waits for its next
/// keyframe.
std::vector<RoomOutput> tickBroadcasts(const protocol::Events& events,
                                       const std::vector<TickSegment>& segments,
                                       const std::set<int>& versions,
                                       const std::set<protocol::AvatarId>& respawned = {});

/// A keyframe's frames for sessions of `version`: whole (1), in parts (2 and later:
/// splitKeyframe); before version 4 without the scores and the round.
std::vector<std::shared_ptr<const std::string>> keyframeFrames(protocol::Keyframe keyframe,
                                                               int version);

/// One tick's events as messages whose lists fit the protocol's limits, in order: applying them
/// one after the other is applying `events` (each list is cut where it fills a message, and the
/// lists after it go on in the next one). One message when everything fits, none when empty.
std::vector<protocol::Events> splitEvents(const protocol::Events& events);

/// A keyframe as parts whose lists fit the protocol's limits, each avatar in one part with its
/// segments, rockets and players in the first parts; several parts carry `part` and `parts`.
std::vector<protocol::Keyframe> splitKeyframe(const protocol::Keyframe& keyframe);

}  // namespace feint::net
