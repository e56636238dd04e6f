#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace feint::net {

/// How the server talks to the Agones SDK sidecar; read from the environment by
/// AgonesSdk::fromEnvironment (the variables are named beside each field).
struct AgonesSettings {
    std::uint16_t sdk_http_port = 0;  ///< AGONES_SDK_HTTP_PORT: the sidecar's REST port
    std::string sdk_host = "127.0.0.1";
    double health_period_s = 2.0;    ///< FEINT_AGONES_HEALTH_PERIOD_S: must beat the fleet's check
    bool shutdown_at_end = true;     ///< FEINT_AGONES_SHUTDOWN_AT_END=0: leave shutdown to Agones
    bool player_tracking = true;     ///< FEINT_AGONES_PLAYER_TRACKING=0: no /alpha/player calls
    bool player_label = true;        ///< FEINT_AGONES_PLAYER_LABEL=0: no "feint-players" label
    double retry_initial_s = 0.1;    ///< first backoff after a refused call (seconds)
    double retry_max_s = 2.0;        ///< the backoff doubles up to this (seconds)
    double request_timeout_s = 2.0;  ///< one call's send/receive timeout (seconds)
    double drain_timeout_s = 5.0;    ///< how long the destructor keeps retrying queued calls
};

/// The Agones SDK client over the sidecar's local HTTP REST API (the contract of Agones 1.38:
/// POST /ready, POST /health, POST /shutdown with body {}, POST /alpha/player/connect and
/// /alpha/player/disconnect with {"playerID": "..."}, PUT /metadata/label with
/// {"key": "...", "value": "..."}). Every call runs on a thread of its own, as blocking
/// HTTP/1.1 over a loopback socket: the caller's methods only queue intent and never block.
/// Ready is retried with backoff until the sidecar accepts it (it may start after the server);
/// player calls wait behind ready, in order; health pings run on their period from start()
/// until shutdown has been sent.
class AgonesSdk {
  public:
    /// A client when AGONES_SDK_HTTP_PORT names a port, nullptr otherwise (then the server
    /// does none of this). Throws std::runtime_error naming the variable when one is malformed.
    static std::unique_ptr<AgonesSdk> fromEnvironment();

    explicit AgonesSdk(AgonesSettings settings);
    /// Sends what is still queued (shutdown included) for up to drain_timeout_s, then stops.
    ~AgonesSdk();
    AgonesSdk(const AgonesSdk&) = delete;
    AgonesSdk& operator=(const AgonesSdk&) = delete;

    /// The server serves: begins health pings and retries POST /ready until it is accepted.
    void start();
    /// A client connected (id: the session id, unique in this process).
    void playerConnected(std::uint64_t id);
    /// That client left.
    void playerDisconnected(std::uint64_t id);
    /// The match ended: POST /shutdown after every queued call (unless shutdown_at_end is off);
    /// health pings stop once it is sent.
    void shutdown();

    const AgonesSettings& settings() const { return m_settings; }

  private:
    struct Call {
        std::string method;
        std::string path;
        std::string body;
        int attempts_left = 0;  ///< <0: until accepted (or the drain ends)
    };
    using Clock = std::chrono::steady_clock;

    void run();
    int post(const Call& call) const;  // the HTTP status, 0 when the sidecar is unreachable
    void enqueue(Call call);

    AgonesSettings m_settings;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::deque<Call> m_queue;
    bool m_started = false;
    bool m_stopping = false;
    bool m_shutdown_queued = false;
    std::int64_t m_players = 0;  // connected now, for the label
    std::thread m_thread;
};

}  // namespace feint::net
