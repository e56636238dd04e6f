#pragma once

#include <optional>
#include <string>

namespace feint::bot {

/// A server address taken from a WebSocket URL, ws://HOST:PORT/PATH.
struct ServerUrl {
    std::string host;          ///< host name or address
    std::string port = "80";   ///< TCP port
    std::string path = "/ws";  ///< WebSocket resource

    /// Parses ws://HOST[:PORT][/PATH]; none if it is not such a URL.
    static std::optional<ServerUrl> parse(const std::string& url);
    /// The WebSocket URL again.
    std::string webSocketUrl() const { return "ws://" + host + ":" + port + path; }
};

}  // namespace feint::bot
