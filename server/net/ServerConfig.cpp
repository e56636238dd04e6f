#include "net/ServerConfig.h"

#include <CLI/CLI.hpp>

namespace feint::net {

void ServerConfig::addFlags(CLI::App& app) {
    app.add_option("--host", host, "Address to listen on")->capture_default_str();
    app.add_option("--port", port, "TCP port for HTTP and the WebSocket (0: pick a free one)")
        ->capture_default_str();
    app.add_option("--scenario", scenarios,
                   "Room scenario NAME (scenarios/rooms/NAME.json) or FILE; repeat for more rooms")
        ->capture_default_str();
    app.add_option("--tick-hz", tick_hz, "Tick rate (0: the scenario's, default 60)")
        ->check(CLI::Range(0.0, 240.0));
    app.add_option("--duration", duration_s, "Stop after this many seconds (0: run until a signal)")
        ->check(CLI::Range(0.0, 1e7));
    app.add_option("--seed", seed, "Seed of the rooms' random launchers")->capture_default_str();
    app.add_option("--budget-nodes", budget_nodes,
                   "Fixed node budget per avatar per tick (deterministic; turns the adaptive "
                   "budget off)")
        ->check(CLI::Range(static_cast<std::int64_t>(1), static_cast<std::int64_t>(1000000)));
    app.add_option("--motion-graph", motion_graph,
                   "Motion graph the avatars play: warps (the thesis' graph with bounded warps "
                   "of its walking clips), thesis (clips left only at their ends, as in the "
                   "thesis) or exits (transitions inside clips)")
        ->capture_default_str()
        ->check(CLI::IsMember({"exits", "thesis", "warps"}));
    app.add_option("--operator-token", operator_token,
                   "Token that operator requests must carry (empty: refuse them all)");
    app.add_option("--record", record_file, "Write the seed and every input with its tick here");
    app.add_option("--replay", replay_file,
                   "Re-simulate a recording headless and check each room's final world hash");
    app.add_option("--watch", watch_file,
                   "Serve a recording without inputs (feint-lab run --record) live: its rooms "
                   "run as recorded (seed, scenarios, graph and budget from its header) for "
                   "spectators, and print where to watch each")
        ->check(CLI::ExistingFile);
    app.add_option("--motion-log", motion_log_file,
                   "With --replay: write every avatar's committed motion here (a motion log, "
                   "for feint-motion quality --log)");
    app.add_option("--summary", summary_file, "Write a JSON summary here at exit");
    app.add_option("--scenarios-dir", scenarios_dir, "Data folder (motions/, scenes/, rooms/)");
    app.add_option("--motions", motions_file,
                   "Motion library file every room plays, served at /motions/default.json "
                   "(default: motions/default.json of the data folder)")
        ->check(CLI::ExistingFile);
    app.add_option("--web-dir", web_dir, "Folder of the browser client served at /");
    app.add_option("--protocol-js-dir", protocol_js_dir,
                   "Folder of the JS protocol codec served at /protocol/");
    app.add_option("--max-clients", max_clients, "Connection cap")->capture_default_str();
    app.add_option("--max-message-bytes", max_message_bytes,
                   "Largest client message accepted (bigger: closed with 1009)")
        ->check(CLI::Range(static_cast<std::size_t>(256), static_cast<std::size_t>(1 << 20)));
    app.add_option("--max-inputs-per-s", max_inputs_per_s, "Client messages per second, sustained")
        ->check(CLI::Range(1.0, 10000.0));
    app.add_option("--input-burst", input_burst, "Client messages allowed in a burst")
        ->check(CLI::Range(1.0, 100000.0));
    app.add_option("--send-backlog-bytes", send_backlog_bytes,
                   "Per-client send backlog above which state updates are skipped");
    app.add_option("--slow-close-s", slow_close_s,
                   "Seconds a client may stay over the backlog before it is closed");
    app.add_option("--socket-send-buffer-bytes", socket_send_buffer_bytes,
                   "Kernel send buffer per client socket (0: the system's, autotuned up to "
                   "megabytes); bounds what a client that stops reading takes before its "
                   "backlog grows")
        ->check(CLI::Range(static_cast<std::size_t>(0), static_cast<std::size_t>(1 << 26)));
    app.add_option("--allow-origin", allowed_origins,
                   "Browser Origin allowed to connect (repeatable; default: the server's own)");
    app.add_option("--planner-threads", planner_threads,
                   "Planner worker threads (0: hardware threads minus one)");
    app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off")
        ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
        ->capture_default_str();
}

}  // namespace feint::net
