#pragma once

#include "bot/BotMode.h"

#include <cstdint>
#include <optional>
#include <string>

namespace feint::bot {

/// Everything feint-bot runs with; every field is a flag (see --help). Units in the names.
struct BotSettings {
    BotMode mode = BotMode::Watch;  ///< the mode of a single-connection run
    bool load = false;              ///< the load mode: many connections of a mix of modes
    std::string url;                ///< ws://HOST:PORT/ws
    std::string room = "arena_crowd";
    std::string name = "feint-bot";  ///< display name (the connection index is appended)
    double duration_s = 10.0;        ///< how long to act; then outstanding rockets are awaited
    std::uint32_t seed = 1;          ///< seeds every random choice
    std::string out_file;            ///< the JSON report; empty: stdout
    double ping_hz = 2.0;            ///< ping/pong rate per connection (RTT, clock offset)
    double progress_s = 5.0;         ///< a progress line on stderr this often (0: none)
    double drain_max_s = 10.0;       ///< longest wait for outstanding outcomes at the end

    // fire and aim
    int target = -1;                        ///< avatar aimed at; -1: round-robin over all
    std::optional<double> pitch_deg = 0.0;  ///< fire: launch elevation; none: drawn (random)
    double dist_m = 30.0;                   ///< fire: launch distance; aim: standing distance
    double speed_mps = 0.0;                 ///< rocket speed to predict with; 0: the room's
    int max_alive = 5;                      ///< own rockets in flight at most (server: 5)
    double interval_s = 0.1;                ///< between fires at least (server: 0.1 s)
    int aim_part = 2;                       ///< part index aimed at (2: chest)
    /// fire: aim where the avatar's committed motion takes it by the rocket's arrival (a
    /// leading shooter); false: where it is at launch, as the thesis' Figure 6.23 and the
    /// server's random launchers do.
    bool lead = false;

    // pilot
    std::string route = "random";  ///< command:seconds,... or "random"
    double view_yaw_deg = 0.0;     ///< the pilot's view heading
    int avatar = -1;               ///< avatar to steer; -1: any free one

    // watch
    int pose_hz = 10;                ///< sampled-pose subscription (0: none)
    double pose_tolerance_m = 0.02;  ///< part positions after forward kinematics, at most

    // load
    int connections = 200;                                     ///< concurrent connections
    double ramp_s = 5.0;                                       ///< connections start over this
    std::string mix = "watch:0.7,fire:0.1,aim:0.1,pilot:0.1";  ///< share of each mode
    int load_pose_hz = 0;  ///< sampled poses for load watchers (0: segment stream only)

    /// Test only: ignore the server's rate limits (send pings as fast as possible).
    bool unsafe_flood = false;
};

}  // namespace feint::bot
