#pragma once

#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>

namespace feint::bot {

/// The bot's WebSocket endpoint: websocketpp's plain asio client; one io thread runs every
/// connection of the process.
using WsClient = websocketpp::client<websocketpp::config::asio_client>;

}  // namespace feint::bot
