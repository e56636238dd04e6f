#pragma once

#include "protocol/DecodeLimits.h"
#include "protocol/ProtocolError.h"
#include "protocol/ServerMessages.h"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace feint::protocol {

/// One tick's rocket launches, rocket ends and health changes: a binary frame of kind 3
/// (protocol/README.md, "Rocket events"), sent to sessions of version 5 after the tick's
/// continuation frame and before its `events`, whose `launch`, `end` and `hp` it replaces.
struct RocketFrame {
    std::uint32_t time_ms = 0;             ///< the tick's server time (the `t` of its events)
    std::vector<RocketLaunched> launched;  ///< by rocket id, strictly increasing
    std::vector<RocketEnded> ended;        ///< by rocket id, strictly increasing
    std::vector<HealthChanged> health;     ///< by avatar id, strictly increasing: one an avatar
};

/// Bytes of a rocket frame's fixed header (magic, kind, format, flags, time).
inline constexpr std::size_t kRocketHeaderBytes = 8;
/// The format version of rocket frames (byte 2).
inline constexpr int kRocketFrameVersion = 1;

using RocketDecodeResult = std::variant<RocketFrame, ProtocolError>;

/// A tick's `launched`, `ended` and `health` lists (an `events` message's, in any order, with
/// several health changes of one avatar) as a frame: each list by id, the last health change
/// of each avatar.
RocketFrame rocketFrame(std::uint32_t time_ms, std::vector<RocketLaunched> launched,
                        std::vector<RocketEnded> ended, const std::vector<HealthChanged>& health);

/// Encodes a frame; its lists must be in the frame's order (rocketFrame gives it). Values are
/// rounded to the wire's units and clamped to its ranges, as JSON messages are.
std::string encodeRockets(const RocketFrame& frame);

/// Decodes and validates a rocket frame. Never throws.
RocketDecodeResult decodeRockets(std::string_view bytes,
                                 const DecodeLimits& limits = kServerLimits);

/// The plain-JSON meaning of a frame, as in protocol/vectors/rockets.json: the lists as an
/// `events` message's meaning gives them.
nlohmann::json toMeaning(const RocketFrame& frame);
/// A frame from its meaning (the inverse of toMeaning). Never throws.
RocketDecodeResult rocketsFromMeaning(const nlohmann::json& meaning);

/// The frame's lists as an `events` message of its time (every other list empty): what a
/// client applies in its place.
Events asEvents(const RocketFrame& frame);

}  // namespace feint::protocol
