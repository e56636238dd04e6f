#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

namespace feint::bot {

/// Estimates the server's room clock from ping/pong: for each pong, offset = t - (sent +
/// received) / 2 (client milliseconds); the estimate is the offset of the pong with the
/// smallest round trip among the last few, the least disturbed by queueing.
class ClockSync {
  public:
    /// Keeps the last `window` samples.
    explicit ClockSync(std::size_t window = 6) : m_window(window) {}

    /// Records a pong: client times of sending and receiving, the server's time (milliseconds).
    void addSample(double sent_ms, double received_ms, double server_ms);
    /// Offset server - client (milliseconds); none before the first pong.
    std::optional<double> offsetMs() const;
    /// The smallest round trip among the kept samples (milliseconds); 0 before any.
    double bestRttMs() const;
    /// Forgets every sample (e.g. after a reconnect: the room clock may differ).
    void reset() { m_samples.clear(); }

  private:
    struct Sample {
        double rtt_ms;
        double offset_ms;
    };
    std::size_t m_window;
    std::deque<Sample> m_samples;
};

}  // namespace feint::bot
