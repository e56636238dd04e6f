#pragma once

#include "net/Metrics.h"
#include "net/Room.h"
#include "net/ServerConfig.h"
#include "net/StaticFiles.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>

namespace feint::net {

/// The authoritative server: one port serves the browser client's files, the motion library
/// and scenes, /metrics, /healthz and /readyz over HTTP, and the WebSocket at /ws; every room
/// ticks on its own thread. The network thread (the one that calls run) owns the sessions and
/// never blocks on a room; rooms hand it encoded frames.
class Server {
  public:
    /// Loads the motion library, the scenes and the rooms' scenarios; throws std::runtime_error
    /// with a message naming the file and field when any is bad.
    explicit Server(ServerConfig config);
    ~Server();
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;

    /// Listens, prints the URL, and serves until SIGINT/SIGTERM or --duration; then closes every
    /// client with 1001, stops the rooms and writes the summary. Returns the exit code.
    int run();

    /// A headless re-simulation of a recording (--replay): returns 0 when the final world hash
    /// matches the recorded one.
    int replay();

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace feint::net
