#include "bot/BotRunner.h"

#include "bot/BotReport.h"
#include "bot/HttpGet.h"
#include "bot/RoleMix.h"

#include <csignal>
#include <iostream>
#include <sstream>

namespace feint::bot {
namespace {

constexpr double kTickMs = 20.0;

// The p-quantile's upper bound from a Prometheus histogram's cumulative buckets (every label
// set summed), in the histogram's unit; 0 when it has no samples.
double histogramQuantile(const std::string& text, const std::string& name, double p,
                         double& count_out) {
    std::map<double, double> cumulative;
    double count = 0.0;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind(name + "_bucket{", 0) == 0) {
            const std::size_t le = line.find("le=\"");
            const std::size_t close = line.find("\"", le + 4);
            const std::size_t space = line.rfind(' ');
            if (le == std::string::npos || close == std::string::npos ||
                space == std::string::npos) {
                continue;
            }
            const std::string bound = line.substr(le + 4, close - le - 4);
            const double b = bound == "+Inf" ? 1e30 : std::atof(bound.c_str());
            cumulative[b] += std::atof(line.c_str() + space + 1);
        } else if (line.rfind(name + "_count", 0) == 0) {
            const std::size_t space = line.rfind(' ');
            count += std::atof(line.c_str() + space + 1);
        }
    }
    count_out = count;
    if (count <= 0.0) {
        return 0.0;
    }
    for (const auto& [bound, n] : cumulative) {
        if (n >= p * count) {
            return bound;
        }
    }
    return 0.0;
}

}  // namespace

BotRunner::BotRunner(BotSettings settings) : m_settings(std::move(settings)) {}

double BotRunner::nowMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - m_epoch)
        .count();
}

int BotRunner::run(nlohmann::json& report) {
    const std::optional<ServerUrl> url = ServerUrl::parse(m_settings.url);
    if (!url) {
        std::cerr << "feint-bot: --url " << m_settings.url << ": expected ws://HOST:PORT/PATH\n";
        return 2;
    }
    m_server = *url;
    m_shared = std::make_unique<SharedData>(m_server);
    m_epoch = std::chrono::steady_clock::now();
    m_client.clear_access_channels(websocketpp::log::alevel::all);
    m_client.clear_error_channels(websocketpp::log::elevel::all);
    m_client.init_asio(&m_io);

    std::vector<BotMode> modes;
    if (m_settings.load) {
        modes = RoleMix::parse(m_settings.mix).assign(m_settings.connections);
    } else {
        modes = {m_settings.mode};
    }
    auto fatal = [this](const std::string& what) {
        m_fatal.push_back(what);
        std::cerr << "feint-bot: " << what << "\n";
        m_aborted = true;
    };
    for (std::size_t i = 0; i < modes.size(); ++i) {
        m_connections.push_back(std::make_unique<BotConnection>(
            m_client, *m_shared, m_settings, static_cast<int>(i), modes[i],
            m_settings.seed * 2654435761u + static_cast<std::uint32_t>(i), m_epoch, fatal));
        const double ramp_ms = m_settings.load ? m_settings.ramp_s * 1000.0 : 0.0;
        m_start_at_ms.push_back(modes.size() > 1 ? ramp_ms * static_cast<double>(i) /
                                                       static_cast<double>(modes.size())
                                                 : 0.0);
        m_started.push_back(false);
    }
    m_end_at_ms = m_settings.duration_s * 1000.0;
    m_next_progress_ms = m_settings.progress_s * 1000.0;

    m_signals = std::make_unique<asio::signal_set>(m_io, SIGINT, SIGTERM);
    std::function<void(const std::error_code&, int)> on_signal =
        [this, &on_signal](const std::error_code& ec, int) {
            if (ec) {
                return;
            }
            ++m_signals_seen;
            m_interrupted = true;
            if (m_signals_seen == 1) {
                m_end_at_ms = std::min(m_end_at_ms, nowMs());
            } else {
                m_aborted = true;
            }
            m_signals->async_wait(on_signal);
        };
    m_signals->async_wait(on_signal);
    m_timer = std::make_unique<asio::steady_timer>(m_io);
    schedule();
    m_io.run();

    ConnectionStats total;
    RunFacts facts;
    const double end_ms = nowMs();
    facts.wall_s = end_ms / 1000.0;
    facts.connections = static_cast<int>(m_connections.size());
    facts.interrupted = m_interrupted;
    for (auto& c : m_connections) {
        c->finish(end_ms);
        const ConnectionStats& s = c->stats();
        total.merge(s);
        ++facts.by_mode[std::string(modeName(c->mode()))];
        if (s.connected_s > 0.0) {
            facts.bytes_per_s.push_back(static_cast<double>(s.bytes_received) / s.connected_s);
            facts.messages_per_s.push_back(static_cast<double>(s.messages_received) /
                                           s.connected_s);
        }
    }
    facts.server = serverFigures();
    bool any_joined = false;
    for (auto& c : m_connections) {
        any_joined = any_joined || c->everJoined();
    }
    if (!any_joined) {
        m_fatal.push_back("no connection joined room '" + m_settings.room + "'");
    }
    facts.fatal = m_fatal;
    std::vector<std::string> failures;
    report = makeReport(m_settings, total, facts, failures);
    if (!any_joined) {
        return 2;
    }
    return failures.empty() ? 0 : 1;
}

nlohmann::json BotRunner::serverFigures() {
    try {
        const std::string text = httpGet(m_server, "/metrics");
        double ticks = 0.0;
        const double p99 = histogramQuantile(text, "feint_tick_seconds", 0.99, ticks);
        const double p50 = histogramQuantile(text, "feint_tick_seconds", 0.50, ticks);
        return {{"source", "/metrics feint_tick_seconds (bucket upper bounds)"},
                {"ticks", ticks},
                {"tick_p50_ms_le", p50 * 1000.0},
                {"tick_p99_ms_le", p99 * 1000.0}};
    } catch (const std::exception& e) {
        return {{"source", "/metrics"}, {"error", e.what()}};
    }
}

void BotRunner::schedule() {
    m_timer->expires_after(std::chrono::milliseconds(static_cast<int>(kTickMs)));
    m_timer->async_wait([this](const std::error_code& ec) {
        if (!ec) {
            onTick();
        }
    });
}

void BotRunner::progress(double now_ms) {
    long long joined = 0;
    ConnectionStats t;
    for (auto& c : m_connections) {
        t.merge(c->stats());
        joined += c->everJoined() ? 1 : 0;
    }
    std::cerr << "feint-bot: " << static_cast<int>(now_ms / 1000.0) << " s, " << joined << "/"
              << m_connections.size() << " joined, " << t.messages_received << " msgs, "
              << t.requested << " fired, " << t.accepted << " accepted, " << t.hit << " hit, "
              << t.knockouts << " knockouts, " << t.pose_checks << " poses checked, "
              << t.disconnects << " disconnects, " << t.protocol_errors << " protocol errors"
              << std::endl;
}

void BotRunner::onTick() {
    const double now = nowMs();
    if (m_aborted) {
        for (auto& c : m_connections) {
            c->abort();
        }
    }
    if (!m_draining && !m_aborted) {
        for (std::size_t i = 0; i < m_connections.size(); ++i) {
            if (!m_started[i] && now >= m_start_at_ms[i] && now < m_end_at_ms) {
                m_started[i] = true;
                m_connections[i]->start(now);
            }
        }
    }
    if (!m_draining && now >= m_end_at_ms) {
        m_draining = true;
        for (std::size_t i = 0; i < m_connections.size(); ++i) {
            if (!m_started[i]) {
                m_started[i] = true;
                m_connections[i]->beginDrain(now, now);
                m_connections[i]->abort();
            } else {
                m_connections[i]->beginDrain(now, now + m_settings.drain_max_s * 1000.0);
            }
        }
    }
    for (auto& c : m_connections) {
        c->tick(now);
    }
    if (m_settings.progress_s > 0.0 && now >= m_next_progress_ms) {
        progress(now);
        m_next_progress_ms = now + m_settings.progress_s * 1000.0;
    }
    const bool all_done = std::all_of(m_connections.begin(), m_connections.end(),
                                      [](const auto& c) { return c->done(); });
    // Close handshakes get a few seconds after the drain; then the run ends regardless.
    const double hard_end = m_end_at_ms + (m_settings.drain_max_s + 5.0) * 1000.0;
    if ((m_draining || m_aborted) && (all_done || now > hard_end)) {
        m_signals->cancel();
        m_io.stop();
        return;
    }
    schedule();
}

}  // namespace feint::bot
