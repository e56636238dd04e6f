#pragma once

#include "protocol/ClientMessages.h"
#include "protocol/DecodeLimits.h"
#include "protocol/ProtocolError.h"
#include "protocol/ServerMessages.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <string_view>
#include <variant>

namespace feint::protocol {

/// A decoded client message, or why the frame was refused.
using ClientDecodeResult = std::variant<ClientMessage, ProtocolError>;
/// A decoded server message, or why the frame was refused.
using ServerDecodeResult = std::variant<ServerMessage, ProtocolError>;

/// Encodes a message as one JSON text frame. Values are rounded to the wire's resolution
/// (millimetres, 1e-4 rad, milliseconds, ...) and clamped to the wire's ranges.
std::string encode(const ClientMessage& message);
/// Encodes a server message as one JSON text frame (see the client overload).
std::string encode(const ServerMessage& message);

/// Decodes and validates a client-to-server text frame. Never throws.
ClientDecodeResult decodeClientMessage(std::string_view text,
                                       const DecodeLimits& limits = kClientLimits);
/// Decodes and validates a server-to-client text frame. Never throws.
ServerDecodeResult decodeServerMessage(std::string_view text,
                                       const DecodeLimits& limits = kServerLimits);

/// The plain-JSON meaning of a message (snake_case names, SI units, every list present), as
/// written in the "decoded" field of protocol/vectors/ and useful in logs.
nlohmann::json toMeaning(const ClientMessage& message);
/// The plain-JSON meaning of a server message (see the client overload).
nlohmann::json toMeaning(const ServerMessage& message);

/// A client message from its meaning (the inverse of toMeaning). Never throws.
ClientDecodeResult clientMessageFromMeaning(const nlohmann::json& meaning);
/// A server message from its meaning (the inverse of toMeaning). Never throws.
ServerDecodeResult serverMessageFromMeaning(const nlohmann::json& meaning);

/// The `type` string of a message.
std::string_view typeOf(const ClientMessage& message);
/// The `type` string of a server message.
std::string_view typeOf(const ServerMessage& message);

}  // namespace feint::protocol
