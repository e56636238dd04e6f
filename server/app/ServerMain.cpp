// feint-server: the authoritative simulation server (see server/net/Server.h).
#include "motion/MotionGraph.h"
#include "net/Server.h"

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <stdexcept>

namespace {

// A replay re-creates the recorded run: its seed, scenarios (a header line each, one per room),
// budget and motion library (unless --motions names another) come from the recording.
bool applyRecordingHeader(feint::net::ServerConfig& config) {
    std::ifstream in(config.replay_file);
    std::string line;
    if (!in) {
        std::cerr << "feint-server: " << config.replay_file << ": cannot be read\n";
        return false;
    }
    config.scenarios.clear();
    while (std::getline(in, line)) {
        const nlohmann::json h = nlohmann::json::parse(line, nullptr, false);
        if (h.is_discarded() || !h.is_object() || !h.contains("format")) {
            break;  // the headers come first
        }
        if (h.value("format", "") != "feint-recording" || !h.contains("seed") ||
            !h.contains("scenario")) {
            break;
        }
        config.seed = h["seed"].get<std::uint32_t>();
        config.scenarios.push_back(h["scenario"].get<std::string>());
        config.tick_hz = h.value("tick_hz", 0.0);
        // Recordings made before graphs were a setting played the thesis' graph.
        config.motion_graph = h.value("motion_graph", std::string("thesis"));
        try {
            feint::motion::parseMotionGraphKind(config.motion_graph);
        } catch (const std::invalid_argument& e) {
            std::cerr << "feint-server: " << config.replay_file << ": " << e.what() << "\n";
            return false;
        }
        if (config.motions_file.empty() && h.contains("motions") && h["motions"].is_string()) {
            config.motions_file = h["motions"].get<std::string>();
        }
        const std::int64_t nodes = h.value("budget_nodes", std::int64_t{0});
        if (nodes > 0) {
            config.budget_nodes = nodes;
        }
    }
    if (config.scenarios.empty()) {
        std::cerr << "feint-server: " << config.replay_file
                  << ":1: not a feint recording header (format, seed, scenario)\n";
        return false;
    }
    return true;
}

// A recording --watch can play live: its rooms take no inputs (a lab run's record), since a
// live room takes its inputs from clients.
bool watchable(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_object() && j.contains("tick")) {
            std::cerr << "feint-server: " << path << ":" << line_no
                      << ": an input: --watch plays recordings without inputs (feint-lab run "
                         "--record); check this one with --replay\n";
            return false;
        }
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    feint::net::ServerConfig config;
    config.scenarios_dir = FEINT_SCENARIOS_DIR;
    config.web_dir = FEINT_WEB_DIR;
    config.protocol_js_dir = FEINT_PROTOCOL_JS_DIR;
    CLI::App app{
        "feint-server: rooms of avatars that plan their own motion, streamed over WebSocket.\n"
        "HTTP and the WebSocket (/ws) share one port; /metrics, /healthz and /readyz too."};
    config.addFlags(app);
    CLI11_PARSE(app, argc, argv);
    spdlog::set_level(spdlog::level::from_str(config.log_level));
    if (!config.motion_log_file.empty() && config.replay_file.empty()) {
        std::cerr << "feint-server: --motion-log needs --replay\n";
        return 1;
    }
    if (!config.watch_file.empty()) {
        if (!config.replay_file.empty() || !config.record_file.empty()) {
            std::cerr << "feint-server: --watch plays a recording live: not with --replay or "
                         "--record\n";
            return 1;
        }
        if (!watchable(config.watch_file)) {
            return 1;
        }
        config.replay_file = config.watch_file;
        const bool read = applyRecordingHeader(config);
        config.replay_file.clear();
        if (!read) {
            return 1;
        }
    }
    if (!config.replay_file.empty()) {
        if (!applyRecordingHeader(config)) {
            return 1;
        }
    }
    config.deterministic =
        !config.record_file.empty() || !config.replay_file.empty() || !config.watch_file.empty();
    try {
        feint::net::Server server(config);
        return config.replay_file.empty() ? server.run() : server.replay();
    } catch (const std::exception& e) {
        std::cerr << "feint-server: " << e.what() << "\n";
        return 1;
    }
}
