#pragma once

#include "protocol/WireTypes.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace feint::protocol {

/// The server's answer to Hello: the chosen version, who the client is and where the data is.
struct Welcome {
    static constexpr std::string_view kType = "welcome";
    int version = 1;                  ///< the protocol version of this connection
    Role role = Role::Spectator;      ///< the role granted
    std::string room;                 ///< room joined
    PlayerId player = 0;              ///< the client's player id
    std::optional<AvatarId> avatar;   ///< pilot: the avatar it steers
    std::int64_t server_time_ms = 0;  ///< room clock when sent (milliseconds)
    int tick_hz = 60;                 ///< simulation ticks per second
    std::string library_url;          ///< where to GET the motion library (JSON)
    std::string scene_url;            ///< where to GET the scene (JSON)
    glm::vec3 bounds_min_m{0.0f};     ///< field bounds, low corner (metres)
    glm::vec3 bounds_max_m{0.0f};     ///< field bounds, high corner (metres)
};

/// Answer to Ping.
struct Pong {
    static constexpr std::string_view kType = "pong";
    std::uint32_t id = 0;             ///< the ping's id
    std::int64_t client_time_ms = 0;  ///< the ping's client time, echoed (milliseconds)
    std::int64_t server_time_ms = 0;  ///< room clock when answered (milliseconds)
};

/// The longest lists of one message (longer ones are refused as `out_of_range`): a server
/// splits what does not fit into several messages (protocol/README.md).
inline constexpr std::size_t kMaxEventPlayers = 256;       ///< events `join`, `left`, `score`
inline constexpr std::size_t kMaxEventList = 1024;         ///< every other events list
inline constexpr std::size_t kMaxKeyframeAvatars = 1024;   ///< keyframe `avatars`
inline constexpr std::size_t kMaxKeyframeSegments = 4096;  ///< keyframe `seg`
inline constexpr std::size_t kMaxKeyframeRockets = 4096;   ///< keyframe `rockets`
inline constexpr std::size_t kMaxKeyframePlayers = 1024;   ///< keyframe `players`, `scores`

/// One committed motion segment (clip instance) of an avatar.
struct SegmentEvent {
    AvatarId avatar = 0;              ///< whose
    int clip = 0;                     ///< clip id in the motion library
    int start_offset_ms = 0;          ///< frame 0 plays at the message's time plus this (ms)
    GroundTransform start;            ///< where frame 0 stands
    std::optional<int> blend_frames;  ///< blend with the previous clip; none: library's
};

/// An avatar entered the world (its first segment follows in the same message).
struct AvatarSpawned {
    AvatarId avatar = 0;            ///< its id
    float health = 100.0f;          ///< hit points (resolution 0.1)
    std::optional<PlayerId> pilot;  ///< the player steering it, if any
};

/// A rocket was launched at the message's time.
struct RocketLaunched {
    RocketId rocket = 0;           ///< its id
    PlayerId shooter = 0;          ///< who fired (0: the server's random launcher)
    glm::vec3 position_m{0.0f};    ///< where it is at the message's time (metres)
    glm::vec3 velocity_mps{0.0f};  ///< constant velocity (metres per second)
    int life_ms = 0;               ///< it expires this long after the message's time
};

/// A rocket ended at the message's time.
struct RocketEnded {
    RocketId rocket = 0;                             ///< its id
    RocketOutcome outcome = RocketOutcome::Expired;  ///< why
    glm::vec3 position_m{0.0f};                      ///< where (metres)
    std::optional<AvatarId> avatar;                  ///< hit: the avatar hit
    std::optional<int> part;      ///< hit: the body part hit (index, see kPartNames)
    std::optional<float> damage;  ///< hit: hit points taken (resolution 0.1)
};

/// An avatar's health changed.
struct HealthChanged {
    AvatarId avatar = 0;  ///< whose
    float health = 0.0f;  ///< new hit points (resolution 0.1)
};

/// An avatar was knocked out at the message's time: its health reached 0 (protocol version 4).
/// Its collapse segment is in the same message's segments; it lies until it respawns (a
/// `spawn` of the same avatar).
struct KnockedOut {
    AvatarId avatar = 0;  ///< whose
    PlayerId by = 0;      ///< who fired the rocket (0: the server's random launcher)
};

/// A player's score in the current round, totals (protocol version 4).
struct PlayerScore {
    PlayerId player = 0;
    std::int64_t shots = 0;      ///< rockets fired (accepted)
    std::int64_t hits = 0;       ///< of them, rockets that hit an avatar standing
    std::int64_t knockouts = 0;  ///< of those hits, the ones that knocked it out
};

/// A player joined the room.
struct PlayerJoined {
    PlayerId player = 0;          ///< its id
    Role role = Role::Spectator;  ///< its role
    std::string name;             ///< display name
};

/// Everything that happened in one tick, batched. Clients apply the lists in this order:
/// joined, spawned, segments, launched, ended, health, knockouts, scores, removed, far, left, and a
/// new round (round, round_end_ms) resets every score before this message's scores.
struct Events {
    static constexpr std::string_view kType = "events";
    std::int64_t time_ms = 0;              ///< room clock of the tick (milliseconds)
    std::vector<PlayerJoined> joined;      ///< players who joined
    std::vector<AvatarSpawned> spawned;    ///< avatars that appeared
    std::vector<SegmentEvent> segments;    ///< segments committed
    std::vector<RocketLaunched> launched;  ///< rockets launched
    std::vector<RocketEnded> ended;        ///< rockets ended
    std::vector<HealthChanged> health;     ///< health changes
    std::vector<KnockedOut> knockouts;     ///< avatars knocked out (version 4)
    std::vector<PlayerScore> scores;       ///< scores that changed (version 4)
    std::vector<AvatarId> removed;         ///< avatars removed
    std::vector<AvatarId> far;          ///< avatars gone beyond this client's interest (version 6)
    std::vector<PlayerId> left;         ///< players who left
    std::optional<std::int64_t> round;  ///< a round began at time_ms: its number (version 4)
    std::optional<std::int64_t> round_end_ms;  ///< with round: when it ends (room clock, ms)
};

/// The whole state for a client that joins (or resynchronises): sent right after Welcome. A
/// state larger than one message's lists is split into `parts` keyframes of the same time, sent
/// one after the other: part 0 replaces the client's state, the others add to it, and the state
/// is whole with part parts - 1. An avatar's segments are in the part that lists the avatar.
struct Keyframe {
    static constexpr std::string_view kType = "keyframe";
    std::int64_t time_ms = 0;             ///< room clock (milliseconds)
    std::vector<AvatarSpawned> avatars;   ///< every avatar, with its current health
    std::vector<SegmentEvent> segments;   ///< every avatar's playing and queued segments
    std::vector<RocketLaunched> rockets;  ///< live rockets, as of time_ms
    std::vector<PlayerJoined> players;    ///< players in the room
    std::vector<PlayerScore> scores;      ///< the round's scores, every player who has one (v4)
    std::optional<std::int64_t> round;    ///< the round playing (version 4; none: no rounds)
    std::optional<std::int64_t> round_end_ms;  ///< with round: when it ends (room clock, ms)
    std::optional<int> part;                   ///< split: this part's index (0-based); none: whole
    std::optional<int> parts;                  ///< split: how many parts (2 or more); none: whole
};

/// A refused request or a broken frame.
struct ErrorMessage {
    static constexpr std::string_view kType = "error";
    std::string code;                     ///< see protocol/README.md, "Errors"
    std::string message;                  ///< for humans
    std::string field;                    ///< JSON Pointer of the offending field, or ""
    std::vector<int> supported_versions;  ///< unsupported_version: the server's versions
};

/// One node of a debug tree.
struct TreeNode {
    int parent = -1;          ///< index of the parent node in the message; -1 for the root
    int clip = 0;             ///< clip id
    glm::vec2 position_m{0};  ///< (x, z) of the node's start (metres)
    int start_offset_ms = 0;  ///< start time relative to the message's time (milliseconds)
    double priority = 0.0;    ///< expansion priority (resolution 1e-4)
    bool dead = false;        ///< in collision
};

/// A capped view of one avatar's feasible motion tree, for the browser's overlay.
struct TreeDebug {
    static constexpr std::string_view kType = "tree";
    std::int64_t time_ms = 0;     ///< room clock (milliseconds)
    AvatarId avatar = 0;          ///< whose tree
    int total_nodes = 0;          ///< nodes in the whole tree (the message may hold fewer)
    std::vector<TreeNode> nodes;  ///< root first, every parent before its children
    std::vector<int> best_path;   ///< node indices from the root along the best path
    // The tree's counters (optional: a server may leave them out).
    std::optional<std::int64_t> last_remaining;   ///< nodes kept at the last commit
    std::optional<std::int64_t> last_deleted;     ///< nodes freed at the last commit
    std::optional<std::int64_t> last_expansions;  ///< expansions between the last two commits
    std::optional<std::int64_t> expansions_since_commit;  ///< budget used since the last commit
    std::optional<std::int64_t> budget_nodes;             ///< the avatar's node budget per tick
};

/// An operator request succeeded.
struct OperatorResult {
    static constexpr std::string_view kType = "op_ok";
    std::string op;                 ///< the request's type (e.g. "op_fill")
    std::string room;               ///< room concerned
    std::vector<AvatarId> avatars;  ///< avatars spawned by the request
};

/// The server's answer to a shooter's fire request: accepted (the rocket's id; its launch
/// follows in the events) or refused (why: fire_too_soon, too_many_rockets, bad_origin,
/// no_camera, rockets_full).
struct FireResult {
    static constexpr std::string_view kType = "fire_ack";
    std::uint32_t seq = 0;              ///< the fire request's seq
    bool accepted = false;              ///< the rocket flies
    std::optional<RocketId> rocket;     ///< accepted: its id
    std::optional<std::string> reason;  ///< refused: why (an error code)
};

/// Any JSON message the server sends (sampled poses are binary, see PoseCodec.h).
using ServerMessage = std::variant<Welcome, Pong, Events, Keyframe, ErrorMessage, TreeDebug,
                                   OperatorResult, FireResult>;

}  // namespace feint::protocol
