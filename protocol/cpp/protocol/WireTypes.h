#pragma once

#include <glm/vec2.hpp>

#include <array>
#include <cstdint>
#include <string_view>

namespace feint::protocol {

/// Identifier of an avatar, a player or a rocket within one room.
using AvatarId = std::uint16_t;
/// Identifier of a player (connection) within one room; 0 is the server itself.
using PlayerId = std::uint16_t;
/// Identifier of a rocket within one room.
using RocketId = std::uint32_t;

/// What a connection is allowed to do (ARCHITECTURE.md, "Roles and authority").
enum class Role : std::uint8_t { Shooter, Pilot, Spectator, Bot, Operator };
/// Wire names of the roles, in enum order.
inline constexpr std::array<std::string_view, 5> kRoleNames = {"shooter", "pilot", "spectator",
                                                               "bot", "operator"};

/// A pilot's command: one of the thesis' four scene directions, or none (stand still).
enum class Command : std::uint8_t { None, Forward, Left, Right, Back };
/// Wire names of the commands, in enum order.
inline constexpr std::array<std::string_view, 5> kCommandNames = {"none", "forward", "left",
                                                                  "right", "back"};

/// How a rocket's flight ended.
enum class RocketOutcome : std::uint8_t { Hit, Obstacle, Expired };
/// Wire names of the outcomes, in enum order.
inline constexpr std::array<std::string_view, 3> kRocketOutcomeNames = {"hit", "obstacle",
                                                                        "expired"};

/// Number of body parts of an avatar (the 16 collision boxes).
inline constexpr std::size_t kPartCount = 16;
/// The body parts by index: the same order and snake_case names as the simulation's BodyPart.
inline constexpr std::array<std::string_view, kPartCount> kPartNames = {
    "pelvis",    "abdomen",         "chest",         "head",       "upper_arm_left", "forearm_left",
    "hand_left", "upper_arm_right", "forearm_right", "hand_right", "thigh_left",     "shin_left",
    "foot_left", "thigh_right",     "shin_right",    "foot_right"};

/// Where an avatar stands on the ground, like the simulation's Placement: Y is up, yaw 0 faces
/// +Z and a positive yaw turns left (counter-clockwise seen from above).
struct GroundTransform {
    glm::vec2 position_m{0.0f};  ///< (x, z) on the ground (metres)
    float yaw_rad = 0.0f;        ///< heading (radians), in [-pi, pi]
};

}  // namespace feint::protocol
