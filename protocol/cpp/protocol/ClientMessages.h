#pragma once

#include "protocol/WireTypes.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace feint::protocol {

/// First message of every connection: which versions the client speaks, as whom it joins
/// which room. Answered by Welcome or by an Error (e.g. `unsupported_version`).
struct Hello {
    static constexpr std::string_view kType = "hello";
    std::vector<int> versions{1};      ///< protocol versions the client speaks
    Role role = Role::Spectator;       ///< the role asked for
    std::string room;                  ///< room name
    std::optional<std::string> name;   ///< display name
    std::optional<AvatarId> avatar;    ///< pilot: the avatar to steer (none: any free one)
    std::optional<std::string> token;  ///< operator: the server's operator token
};

/// Time sync request; the server answers with Pong at once.
struct Ping {
    static constexpr std::string_view kType = "ping";
    std::uint32_t id = 0;             ///< chosen by the client, echoed
    std::int64_t client_time_ms = 0;  ///< the client's clock when sent (milliseconds), echoed
};

/// A shooter's first-person camera, sent when it changes (at most 20 Hz).
struct CameraPose {
    static constexpr std::string_view kType = "cam";
    std::uint32_t seq = 0;       ///< increases with every input message of the connection
    glm::vec3 position_m{0.0f};  ///< eye position (metres)
    float yaw_rad = 0.0f;        ///< view heading (radians; 0 faces +Z, positive turns left)
    float pitch_rad = 0.0f;      ///< view elevation (radians; positive looks up)
};

/// A shooter's request to fire one rocket from `origin_m` along (yaw, pitch).
struct FireRequest {
    static constexpr std::string_view kType = "fire";
    std::uint32_t seq = 0;     ///< increases with every input message of the connection
    glm::vec3 origin_m{0.0f};  ///< launch point (metres); must be near the known camera
    float yaw_rad = 0.0f;      ///< direction heading (radians)
    float pitch_rad = 0.0f;    ///< direction elevation (radians)
};

/// A pilot's command for its avatar and the yaw it looks along.
struct PilotInput {
    static constexpr std::string_view kType = "cmd";
    std::uint32_t seq = 0;            ///< increases with every input message of the connection
    Command command = Command::None;  ///< scene direction to go, or none
    float view_yaw_rad = 0.0f;        ///< the pilot's camera heading (radians)
};

/// Subscribes to sampled poses (binary frames) at a rate; rate 0 unsubscribes.
struct SubscribePoses {
    static constexpr std::string_view kType = "sub_pose";
    int rate_hz = 0;                ///< snapshots per second, 0..30
    std::vector<AvatarId> avatars;  ///< which avatars; empty: all
};

/// Subscribes to one avatar's motion tree for the debug overlay; rate 0 unsubscribes.
struct SubscribeTree {
    static constexpr std::string_view kType = "sub_tree";
    AvatarId avatar = 0;  ///< the avatar whose tree to send
    int rate_hz = 0;      ///< messages per second, 0..10
    int max_nodes = 256;  ///< cap on nodes per message, 1..512
};

/// Operator: creates a room running a scene.
struct CreateRoom {
    static constexpr std::string_view kType = "op_create";
    std::string token;  ///< the operator token
    std::string room;   ///< new room name
    std::string scene;  ///< scene name (as in the scenarios)
};

/// Operator: resets a room to its scene's initial state.
struct ResetRoom {
    static constexpr std::string_view kType = "op_reset";
    std::string token;  ///< the operator token
    std::string room;   ///< room name
};

/// Operator: spawns avatars at the scene's spawn points until the room holds `avatar_count`.
struct FillRoom {
    static constexpr std::string_view kType = "op_fill";
    std::string token;     ///< the operator token
    std::string room;      ///< room name
    int avatar_count = 0;  ///< target number of avatars, 0..10000
};

/// Operator: spawns one avatar at a given ground transform.
struct SpawnAvatar {
    static constexpr std::string_view kType = "op_spawn";
    std::string token;          ///< the operator token
    std::string room;           ///< room name
    GroundTransform placement;  ///< where it stands and faces
};

/// Any message a client sends.
using ClientMessage = std::variant<Hello, Ping, CameraPose, FireRequest, PilotInput, SubscribePoses,
                                   SubscribeTree, CreateRoom, ResetRoom, FillRoom, SpawnAvatar>;

}  // namespace feint::protocol
