// feint-bot: a command-line client of feint-server for checks, experiments and load (see
// BotRunner.h). Prints a JSON report; the exit code says whether every check passed.
#include "bot/BotRunner.h"
#include "bot/PilotRoute.h"
#include "bot/RoleMix.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
    using feint::bot::BotSettings;
    BotSettings s;
    std::string mode;
    std::string pitch = "0";
    CLI::App app{
        "feint-bot: connects to a feint-server room and runs one mode, then prints a JSON "
        "report.\n"
        "  fire   shooter: the random rockets of Figure 6.23 aimed at predicted positions\n"
        "  aim    shooter standing --dist away, turning its camera to the target, firing at its\n"
        "         current position (6.3.2); the rocket speed is the room's\n"
        "  pilot  steers an avatar along --route, counting its collisions with static boxes\n"
        "  watch  spectator: evaluates poses locally and checks them against sampled poses\n"
        "  load   --connections connections of the --mix of modes, started over --ramp\n"
        "Exit code: 0 passed; 1 a protocol error, a lost rocket outcome or a failed pose check;\n"
        "2 the run could not be made (bad flags, no server, no room)."};
    app.add_option("mode", mode, "fire, aim, pilot, watch or load")
        ->required()
        ->check(CLI::IsMember({"fire", "aim", "pilot", "watch", "load"}));
    app.add_option("--url", s.url, "Server WebSocket URL, ws://HOST:PORT/ws")->required();
    app.add_option("--room", s.room, "Room to join (the scenario's name)")->capture_default_str();
    app.add_option("--name", s.name, "Display name (the connection index is appended)")
        ->capture_default_str();
    app.add_option("--duration", s.duration_s,
                   "Seconds to act (then outstanding rockets are awaited)")
        ->check(CLI::Range(0.1, 1e6))
        ->capture_default_str();
    app.add_option("--seed", s.seed, "Seed of every random choice")->capture_default_str();
    app.add_option("--out", s.out_file, "Write the JSON report here (default: stdout)");
    app.add_option("--ping-hz", s.ping_hz, "Ping rate per connection (RTT and clock offset)")
        ->check(CLI::Range(0.0, 10.0))
        ->capture_default_str();
    app.add_option("--progress", s.progress_s, "Seconds between progress lines on stderr (0: none)")
        ->check(CLI::Range(0.0, 3600.0))
        ->capture_default_str();
    app.add_option("--drain-max", s.drain_max_s,
                   "Longest wait at the end for outstanding rocket outcomes (seconds)")
        ->check(CLI::Range(0.0, 120.0))
        ->capture_default_str();
    app.add_option("--target", s.target, "fire/aim: avatar id to aim at (-1: round-robin)")
        ->check(CLI::Range(-1, 65535))
        ->capture_default_str();
    app.add_option("--pitch", pitch, "fire: launch elevation in degrees, 0..90, or 'random'")
        ->capture_default_str();
    app.add_option("--dist", s.dist_m, "fire: launch distance; aim: standing distance (metres)")
        ->check(CLI::Range(0.5, 500.0))
        ->capture_default_str();
    app.add_option("--speed", s.speed_mps,
                   "fire: rocket speed to predict with, m/s (0: the room's, learnt from launches; "
                   "the server fixes the real speed per room)")
        ->check(CLI::Range(0.0, 1000.0))
        ->capture_default_str();
    app.add_option("--max-alive", s.max_alive,
                   "fire/aim: own rockets in flight at most (the server allows 5)")
        ->check(CLI::Range(1, 5))
        ->capture_default_str();
    app.add_option("--interval", s.interval_s, "fire/aim: seconds between fires, at least 0.1")
        ->check(CLI::Range(0.1, 60.0))
        ->capture_default_str();
    app.add_flag("--lead", s.lead,
                 "fire: aim where the avatar's committed motion has it when the rocket arrives "
                 "(default: where it is at launch, as the thesis' random rockets)");
    app.add_option("--part", s.aim_part, "fire/aim: body part index aimed at (2: chest)")
        ->check(CLI::Range(0, 15))
        ->capture_default_str();
    app.add_option("--route", s.route,
                   "pilot: command:seconds,... (none/forward/left/right/back) or 'random'")
        ->capture_default_str();
    app.add_option("--view-yaw", s.view_yaw_deg,
                   "pilot: view heading the commands are relative to (degrees)")
        ->check(CLI::Range(-180.0, 180.0))
        ->capture_default_str();
    app.add_option("--avatar", s.avatar, "pilot: avatar id to steer (-1: any free one)")
        ->check(CLI::Range(-1, 65535))
        ->capture_default_str();
    app.add_option("--pose-hz", s.pose_hz, "watch: sampled-pose rate to check against (0: none)")
        ->check(CLI::Range(0, 30))
        ->capture_default_str();
    app.add_option("--pose-tolerance", s.pose_tolerance_m,
                   "watch: largest part position difference (metres)")
        ->check(CLI::Range(0.0, 10.0))
        ->capture_default_str();
    app.add_option("--connections", s.connections, "load: concurrent connections")
        ->check(CLI::Range(1, 10000))
        ->capture_default_str();
    app.add_option("--ramp", s.ramp_s, "load: seconds over which the connections start")
        ->check(CLI::Range(0.0, 3600.0))
        ->capture_default_str();
    app.add_option("--mix", s.mix, "load: mode:weight,... over fire, aim, pilot, watch")
        ->capture_default_str();
    app.add_option("--load-pose-hz", s.load_pose_hz,
                   "load: sampled-pose rate of the watchers (0: none)")
        ->check(CLI::Range(0, 30))
        ->capture_default_str();
    app.add_flag("--unsafe-flood", s.unsafe_flood,
                 "TEST ONLY: ignore the server's rate limits (flood it with pings) to be refused");
    CLI11_PARSE(app, argc, argv);

    if (mode == "load") {
        s.load = true;
    } else {
        s.mode = *feint::bot::modeFromName(mode);
    }
    if (pitch == "random") {
        s.pitch_deg.reset();
    } else {
        char* end = nullptr;
        const double p = std::strtod(pitch.c_str(), &end);
        if (pitch.empty() || *end != '\0' || !(p >= 0.0 && p <= 90.0)) {
            std::cerr << "feint-bot: --pitch " << pitch << ": expected 0..90 or 'random'\n";
            return 2;
        }
        s.pitch_deg = p;
    }
    try {
        feint::bot::PilotRoute::parse(s.route);
        feint::bot::RoleMix::parse(s.mix);
    } catch (const feint::bot::SpecError& e) {
        std::cerr << "feint-bot: " << e.what() << "\n";
        return 2;
    }

    feint::bot::BotRunner runner(s);
    nlohmann::json report;
    const int code = runner.run(report);
    if (report.is_null()) {
        return code;
    }
    if (s.out_file.empty()) {
        std::cout << report.dump(2) << std::endl;
    } else {
        std::ofstream out(s.out_file);
        out << report.dump(2) << "\n";
        if (!out) {
            std::cerr << "feint-bot: " << s.out_file << ": cannot be written\n";
            return 2;
        }
    }
    return code;
}
