#pragma once

#include <chrono>
#include <cstddef>

namespace feint::net {

/// What the server does with one client whose send queue grows (websocketpp's queue is
/// unbounded): past `limit_bytes` queued, its state updates are skipped, and all of them until
/// it has a fresh keyframe (a client that missed one cannot apply the next); once its queue has
/// drained to half the limit it is resynchronised with a keyframe, and one still over the limit
/// `close_after_s` after it first fell behind is cut. Control messages (acks, errors) are never
/// skipped. Pure logic: the caller reads the queue's size and does the sending and closing.
class SlowConsumer {
  public:
    using Clock = std::chrono::steady_clock;

    SlowConsumer(std::size_t limit_bytes, double close_after_s)
        : m_limit_bytes(limit_bytes), m_close_after_s(close_after_s) {}

    /// Before a state update (droppable) with `queued_bytes` in the client's queue: whether it
    /// is sent. A skip while caught up makes the client behind, from `now`.
    bool sendUpdate(std::size_t queued_bytes, Clock::time_point now);
    /// A keyframe is on its way to the client: its next state updates follow it.
    void keyframeSent() { m_skipped = false; }

    enum class Verdict {
        Nothing,  ///< not behind, or behind and within its time
        Resync,   ///< caught up: send it a keyframe
        Close,    ///< over the limit for longer than close_after_s: cut it
    };
    /// The periodic look at a client (the server's housekeeping).
    Verdict check(std::size_t queued_bytes, Clock::time_point now);

    /// Skipped updates wait for a keyframe it has not been sent yet.
    bool behind() const { return m_behind; }

  private:
    std::size_t m_limit_bytes;
    double m_close_after_s;
    bool m_behind = false;   // skipped updates: needs a keyframe when it catches up
    bool m_skipped = false;  // an update was skipped since its last keyframe: skip them all
    Clock::time_point m_behind_since{};
};

}  // namespace feint::net
