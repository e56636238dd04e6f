#pragma once

#include "bot/BotConnection.h"
#include "bot/BotSettings.h"
#include "bot/SharedData.h"
#include "bot/WsClient.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace feint::bot {

/// Runs the bot: one io thread, one connection (or, in load mode, many with a ramp-up), a
/// duration, then a drain that waits for the outcomes of own rockets; SIGINT/SIGTERM start
/// the drain early (a second signal stops at once). Prints a progress line on stderr.
class BotRunner {
  public:
    /// A run with these settings (validated by the caller).
    explicit BotRunner(BotSettings settings);

    /// Runs to the end; fills `report` and returns the exit code (0: passed, 1: a check failed,
    /// 2: the run could not be made).
    int run(nlohmann::json& report);

  private:
    void schedule();
    void onTick();
    void progress(double now_ms);
    double nowMs() const;
    nlohmann::json serverFigures();

    BotSettings m_settings;
    ServerUrl m_server;
    asio::io_context m_io;
    WsClient m_client;
    std::unique_ptr<SharedData> m_shared;
    std::vector<std::unique_ptr<BotConnection>> m_connections;
    std::vector<double> m_start_at_ms;
    std::vector<bool> m_started;
    std::unique_ptr<asio::steady_timer> m_timer;
    std::unique_ptr<asio::signal_set> m_signals;
    std::chrono::steady_clock::time_point m_epoch;
    double m_end_at_ms = 0.0;
    double m_next_progress_ms = 0.0;
    bool m_draining = false;
    bool m_aborted = false;
    bool m_interrupted = false;
    int m_signals_seen = 0;
    std::vector<std::string> m_fatal;
};

}  // namespace feint::bot
