#pragma once

#include "motion/MotionLibrary.h"
#include "net/Interest.h"
#include "net/RoomInput.h"
#include "net/Stream.h"
#include "net/Subscriptions.h"
#include "protocol/ProtocolVersion.h"
#include "protocol/ServerMessages.h"
#include "sim/RoomScenario.h"
#include "world/FieldBounds.h"
#include "world/World.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace feint::sim {
class Simulation;
}

namespace feint::net {

/// One session's side of a room's stream: the protocol version it speaks, what it subscribed
/// to, and for a pilot or shooter of version 6 and later its interest (its own stream).
struct StreamSession {
    protocol::PlayerId player = 0;
    int version = protocol::kProtocolVersion;
    Subscriptions subscriptions;  // sampled poses, the debug tree
    bool has_interest = false;
    Interest interest;
    double next_interest_s = 0.0;
};

/// What a room sends its sessions (protocol/README.md): each tick's broadcast to every protocol
/// version spoken (Stream.h), an own stream for each session with an interest, the keyframes
/// asked for, and the sampled poses and trees subscribed to. The room owns the players and
/// orders the tick's phases; this builds what the phases publish and queues it, in order, for
/// the server to deliver (take()), which skips or closes the slow consumers (SlowConsumer).
///
/// Keyframes asked for in a tick go out at its flush, one of each version for every session
/// that asked (a crowd's costs milliseconds to build and encode). A session that gets one
/// starts its pose chain over, and with an interest holds the whole room until its next
/// publish drops what is far.
class RoomStream {
  public:
    /// The player piloting an avatar, if any.
    using PilotOf = std::function<std::optional<protocol::PlayerId>(world::AvatarHandle)>;
    /// Where a session with an interest looks from now: its avatar, else its camera.
    using CentreOf = std::function<std::optional<glm::vec2>(std::uint64_t session)>;

    RoomStream(const motion::MotionLibrary& library, const world::FieldBounds& bounds,
               const sim::StreamRules& rules);

    /// A session that joined, speaking `version`; with an interest (a pilot or shooter of
    /// version 6 and later) it gets a stream of its own rather than the broadcasts.
    StreamSession& open(std::uint64_t session, protocol::PlayerId player, int version,
                        bool has_interest);
    void close(std::uint64_t session);
    /// nullptr for a session not open.
    StreamSession* find(std::uint64_t session);

    /// Queues a message for one session.
    void toSession(std::uint64_t session, std::string payload, bool binary = false);
    void push(RoomOutput out) { m_out.push_back(std::move(out)); }
    /// Everything queued since the last take, in order.
    std::vector<RoomOutput> take();

    /// A keyframe for `session` at the next flush; with `joined`, its first frame marks the
    /// session joined.
    void keyframeDue(std::uint64_t session, bool joined);
    /// A keyframe for every open session at the next flush (after the room's reset).
    void keyframeAll();
    /// Sends the keyframes due: `keyframe()` (the room's state now) once a version asked for,
    /// nothing for a session closed since it asked.
    void flushKeyframes(const world::World& world, const StreamIds& ids,
                        const std::function<protocol::Keyframe()>& keyframe);

    /// One tick's stream at `now_ms`: `events` (the room's phases' lists; this adds the
    /// segments and the rockets of the world's `world_events`) to every version spoken, and
    /// each interest session its own part of it. `spawned`: the avatars spawned in the tick,
    /// whose spawns carry their segments; `respawned`: those that stood again (older versions
    /// get them as health changes).
    void publishTick(const world::World& world, protocol::Events events,
                     const std::vector<world::WorldEvent>& world_events,
                     const std::vector<protocol::AvatarId>& spawned,
                     const std::set<protocol::AvatarId>& respawned, const StreamIds& ids,
                     const PilotOf& pilot_of, const CentreOf& centre_of, std::int64_t now_ms);
    /// The sampled poses due, every avatar sampled once for all (SampledPoses).
    void sendPoses(const world::World& world, const StreamIds& ids, std::int64_t now_ms);
    /// The debug trees due; a subscription whose avatar is gone (a reset) ends.
    void sendTrees(const sim::Simulation& sim, const StreamIds& ids, std::int64_t now_ms);

  private:
    struct KeyframeDue {
        std::uint64_t session = 0;
        bool joined = false;
    };
    /// Where every avatar stands now, by id (nullopt: no avatar of that id).
    std::vector<std::optional<glm::vec2>> avatarPositions(const world::World& world,
                                                          const StreamIds& ids) const;
    void publishInterest(const world::World& world, const VersionedTick& tick,
                         const std::vector<std::pair<std::uint64_t, StreamSession*>>& own,
                         const StreamIds& ids, const PilotOf& pilot_of, const CentreOf& centre_of,
                         std::int64_t now_ms);

    const motion::MotionLibrary& m_library;
    world::FieldBounds m_bounds;
    InterestRules m_rules;
    std::map<std::uint64_t, StreamSession> m_sessions;  // by session
    std::vector<KeyframeDue> m_keyframes_due;
    std::vector<RoomOutput> m_out;
};

}  // namespace feint::net
