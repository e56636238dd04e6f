#pragma once

#include "sim/TickProfile.h"

#include <memory>
#include <string>

namespace prometheus {
class Registry;
class Counter;
class Gauge;
class Histogram;
template <typename T>
class Family;
}  // namespace prometheus

namespace feint::net {

/// The server's metrics, exposed at /metrics in Prometheus text format. Every update is
/// thread-safe (the tick, the network thread and the planner workers all report here).
class Metrics {
  public:
    Metrics();
    ~Metrics();
    Metrics(const Metrics&) = delete;
    Metrics& operator=(const Metrics&) = delete;

    /// One tick of a room: phase times, expansions, commits, the budget's scale.
    void recordTick(const std::string& room, const sim::TickProfile& profile);
    void setAvatars(const std::string& room, double count);
    void setRockets(const std::string& room, double count);
    void setClients(double count);
    void addBytesIn(double bytes);
    void addBytesOut(double bytes);
    void addMessageIn();
    void addMessageOut(double count);
    /// A rocket ended: outcome is hit, obstacle or expired.
    void addRocketOutcome(const std::string& outcome);
    void addRocketLaunched(const std::string& source);
    /// A room's knockouts and respawns of the tick (the game, protocol version 4).
    void addKnockouts(const std::string& room, double knockouts, double respawns);
    /// A refused message or a fault, by kind (bad_json, unknown_type, rate_limited, ...).
    void addError(const std::string& kind);
    /// An input ignored for its seq (not above the last accepted of its type): cmd, cam.
    void addStaleInput(const std::string& type);
    /// A send skipped for a slow client, or a client closed for being too slow.
    void addSlowClient(const std::string& action);
    /// A client fault, by kind: malformed (a frame that does not decode, a binary or oversized
    /// frame), flood_closed, slow_client_closed, abrupt_disconnect (gone without a close).
    void addFault(const std::string& kind);
    /// A WebSocket session opened (reconnect storms show here).
    void addConnectionOpened();

    /// The exposition text.
    std::string serialize() const;

  private:
    std::shared_ptr<prometheus::Registry> m_registry;
    prometheus::Family<prometheus::Histogram>* m_phase = nullptr;
    prometheus::Family<prometheus::Histogram>* m_tick = nullptr;
    prometheus::Family<prometheus::Counter>* m_expansions = nullptr;
    prometheus::Family<prometheus::Counter>* m_commits = nullptr;
    prometheus::Family<prometheus::Counter>* m_loops = nullptr;
    prometheus::Family<prometheus::Counter>* m_warped_clips = nullptr;
    prometheus::Family<prometheus::Counter>* m_overlaps = nullptr;
    prometheus::Family<prometheus::Counter>* m_knockouts = nullptr;
    prometheus::Family<prometheus::Counter>* m_respawns = nullptr;
    prometheus::Family<prometheus::Counter>* m_ticks = nullptr;
    prometheus::Family<prometheus::Gauge>* m_budget_scale = nullptr;
    prometheus::Family<prometheus::Gauge>* m_tree_bytes = nullptr;
    prometheus::Family<prometheus::Gauge>* m_avatars = nullptr;
    prometheus::Family<prometheus::Gauge>* m_rockets_live = nullptr;
    prometheus::Family<prometheus::Counter>* m_rockets = nullptr;
    prometheus::Family<prometheus::Counter>* m_launched = nullptr;
    prometheus::Family<prometheus::Counter>* m_errors = nullptr;
    prometheus::Family<prometheus::Counter>* m_stale = nullptr;
    prometheus::Family<prometheus::Counter>* m_slow = nullptr;
    prometheus::Family<prometheus::Counter>* m_faults = nullptr;
    prometheus::Gauge* m_clients = nullptr;
    prometheus::Counter* m_bytes_in = nullptr;
    prometheus::Counter* m_bytes_out = nullptr;
    prometheus::Counter* m_messages_in = nullptr;
    prometheus::Counter* m_messages_out = nullptr;
    prometheus::Counter* m_connections_opened = nullptr;
};

}  // namespace feint::net
