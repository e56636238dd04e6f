#pragma once

#include "bot/BotSettings.h"
#include "bot/ConnectionStats.h"

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace feint::bot {

/// What a run adds to the connections' counts: who ran, how long, server-side figures.
struct RunFacts {
    double wall_s = 0.0;                 ///< the run's length (seconds)
    int connections = 0;                 ///< connections opened
    std::map<std::string, int> by_mode;  ///< connections per mode
    std::vector<double> bytes_per_s;     ///< per connection: bytes received per second
    std::vector<double> messages_per_s;  ///< per connection: messages received per second
    nlohmann::json server;               ///< figures read from the server's /metrics
    std::vector<std::string> fatal;      ///< conditions that stopped the run
    bool interrupted = false;            ///< ended by SIGINT/SIGTERM
};

/// The JSON summary of a run (format "feint-bot-report"), and whether it passed: no protocol
/// error, no lost rocket, no failed pose check, nothing fatal. `failures` lists why not.
nlohmann::json makeReport(const BotSettings& settings, const ConnectionStats& total,
                          const RunFacts& facts, std::vector<std::string>& failures);

}  // namespace feint::bot
