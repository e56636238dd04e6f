#include "bot/ClockSync.h"

#include <algorithm>

namespace feint::bot {

void ClockSync::addSample(double sent_ms, double received_ms, double server_ms) {
    m_samples.push_back({received_ms - sent_ms, server_ms - 0.5 * (sent_ms + received_ms)});
    while (m_samples.size() > m_window) {
        m_samples.pop_front();
    }
}

std::optional<double> ClockSync::offsetMs() const {
    if (m_samples.empty()) {
        return std::nullopt;
    }
    auto best =
        std::min_element(m_samples.begin(), m_samples.end(),
                         [](const Sample& a, const Sample& b) { return a.rtt_ms < b.rtt_ms; });
    return best->offset_ms;
}

double ClockSync::bestRttMs() const {
    if (m_samples.empty()) {
        return 0.0;
    }
    return std::min_element(m_samples.begin(), m_samples.end(),
                            [](const Sample& a, const Sample& b) { return a.rtt_ms < b.rtt_ms; })
        ->rtt_ms;
}

}  // namespace feint::bot
