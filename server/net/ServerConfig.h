#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace feint::net {

/// Everything feint-server is started with; every field is a flag (see --help).
struct ServerConfig {
    std::string host = "127.0.0.1";
    std::uint16_t port = 8080;  ///< 0 picks a free port (printed at start)
    std::vector<std::string> scenarios = {"arena_crowd"};  ///< one room per scenario
    double tick_hz = 0.0;                                  ///< 0: the scenario's rate
    double duration_s = 0.0;                               ///< 0: run until SIGINT/SIGTERM
    std::uint32_t seed = 1;
    std::optional<std::int64_t>
        budget_nodes;                    ///< fixed node budget per avatar per tick (deterministic)
    std::string operator_token;          ///< empty: operator requests are refused
    std::string motion_graph = "warps";  ///< thesis, exits (transitions inside clips) or warps
    std::string record_file;
    std::string replay_file;
    /// --watch: a recording without inputs (feint-lab run --record) whose rooms are served live
    /// as recorded, for spectators; set by main from the recording's header.
    std::string watch_file;
    std::string motion_log_file;  ///< --replay: write what the avatars played here
    std::string summary_file;
    std::string scenarios_dir;  ///< data root (motions/, scenes/, rooms/)
    /// The motion library every room plays; empty: scenarios_dir/motions/default.json.
    std::string motions_file;
    std::string web_dir;          ///< the browser client's files
    std::string protocol_js_dir;  ///< the JS protocol codec, served at /protocol/
    std::size_t max_clients = 4096;
    std::size_t max_message_bytes = 4096;
    double max_inputs_per_s = 60.0;               ///< sustained client messages per second
    double input_burst = 120.0;                   ///< token bucket size
    std::size_t send_backlog_bytes = 512 * 1024;  ///< over it, state updates are skipped
    double slow_close_s = 5.0;                    ///< this long over the backlog: closed
    std::size_t socket_send_buffer_bytes = 0;     ///< kernel send buffer per client (0: system's)
    std::vector<std::string> allowed_origins;     ///< empty: the server's own page only
    std::size_t planner_threads = 0;              ///< 0: hardware threads - 1
    std::string log_level = "warn";
    /// Fixed node budgets, no adaptive shrinking (set for --record and --replay).
    bool deterministic = false;

    /// Adds every flag to a CLI11 app, bound to this config.
    void addFlags(CLI::App& app);
};

}  // namespace feint::net
