#include "net/SlowConsumer.h"

namespace feint::net {

bool SlowConsumer::sendUpdate(std::size_t queued_bytes, Clock::time_point now) {
    if (queued_bytes > m_limit_bytes) {
        m_skipped = true;
        if (!m_behind) {
            m_behind = true;
            m_behind_since = now;
        }
        return false;
    }
    return !m_skipped;  // caught up, but its keyframe is still on the way
}

SlowConsumer::Verdict SlowConsumer::check(std::size_t queued_bytes, Clock::time_point now) {
    if (!m_behind) {
        return Verdict::Nothing;
    }
    if (queued_bytes <= m_limit_bytes / 2) {
        m_behind = false;
        return Verdict::Resync;
    }
    if (std::chrono::duration<double>(now - m_behind_since).count() > m_close_after_s) {
        return Verdict::Close;
    }
    return Verdict::Nothing;
}

}  // namespace feint::net
