#pragma once

#include "sim/CrossingSettings.h"
#include "sim/SimulationSettings.h"
#include "world/Command.h"
#include "world/RocketLauncher.h"
#include "world/Shooter.h"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace feint::sim {

/// A room scenario that cannot be used; the message names the file and the field.
class RoomScenarioError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The rules for players' rockets in a room.
struct FireRules {
    double min_interval_s = 0.1;    ///< thesis: at least 0.1 s between a shooter's rockets
    int max_alive_per_shooter = 5;  ///< live rockets a shooter may have at once
    double speed_mps = 25.0;        ///< thesis 6.3.2: 25 m/s
    double lifetime_s = 4.0;
    double origin_tolerance_m = 1.0;  ///< a fire origin this far from the known camera is refused
};

/// The game a room plays (the room file's `game`).
struct GameRules {
    bool knockouts = true;   ///< an avatar whose health reaches 0 is knocked out
    double respawn_s = 5.0;  ///< how long a knocked-out avatar lies before it respawns
    double round_s = 0.0;    ///< length of a round (scores start again); 0: one endless round
};

/// What a room streams to its clients (the room file's `stream`): a pilot's or shooter's
/// interest in protocol 6 (protocol/README.md, "Interest").
struct StreamRules {
    double interest_m = 60.0;    ///< avatars this near its avatar or camera are in its interest
    int interest_avatars = 256;  ///< the nearest this many at most
    /// A client's stream's budget (bytes a second; 0: none): over it, its interest narrows.
    double interest_bytes_per_s = 0.0;
};

/// What a room starts with (scenarios/rooms/NAME.json, schema room.schema.json).
struct RoomScenario {
    std::string name;
    std::string description;
    std::string scene = "arena";  ///< a scene of scenarios/scenes/
    /// When set, the room plays the variant of its scene drawn from this seed
    /// (world::sceneVariant), as a lab run of scene variants did.
    std::optional<std::uint32_t> scene_variant;
    int avatar_count = 0;
    double avatar_spacing_m = 3.0;  ///< grid spacing of the crowd around the spawn points
    bool launcher_enabled = false;
    /// Avatars nobody pilots wander: each takes a random command (one of the four, or none)
    /// every wander_change_s seconds (staggered, seeded), so a crowd is alive between rockets.
    bool wander = false;
    double wander_change_s = 6.0;
    world::RocketLauncherSettings launcher;  ///< per avatar (its seed is derived per avatar)
    /// When set, avatar i's launcher is seeded launcher_seed + i instead of from the server's
    /// seed: a room that re-runs a lab run (feint-lab run --record) fires its rockets.
    std::optional<std::uint32_t> launcher_seed;
    /// When set, every avatar keeps this command from its spawn until a pilot steers it (a lab
    /// scene's "forward").
    std::optional<world::Command> avatar_command;
    /// The lab's scripted agents, for a room that re-runs a lab run: a shooter firing at the
    /// first avatar (fig6_21), the name of a scene route the first avatar follows by commands
    /// (the maze of fig6_15), and the pilot probe that steers it (the response experiment).
    std::optional<world::ShooterSettings> script_shooter;
    std::optional<std::string> script_route;
    /// The lab's pilot probe on the first avatar (the response experiment), seeded so.
    std::optional<std::uint32_t> script_probe_seed;
    /// The lab's crossing experiment (script.crossing): two groups of avatars walking through
    /// each other in the middle of the scene (sim::CrossingGroups), the room's only avatars
    /// (avatar_count is 0). Their ids are 0.. in CrossingGroups::avatars() order.
    std::optional<CrossingSettings> script_crossing;
    /// With script_crossing, its rockets: each crossing avatar k gets a launcher of its own,
    /// these settings seeded seed * 1000 + k (this seed is the lab run's) with shooter -2 - k
    /// (CrossingGroups::addLaunchers).
    std::optional<world::RocketLauncherSettings> script_crossing_rockets;
    SimulationSettings simulation;
    FireRules fire;
    GameRules game;
    StreamRules stream;

    /// Reads and validates a scenario file; throws RoomScenarioError naming the file and field.
    static RoomScenario load(const std::string& path);
    /// Validates a parsed document; `origin` starts every error message.
    static RoomScenario parse(const nlohmann::json& document, const std::string& origin);
};

}  // namespace feint::sim
