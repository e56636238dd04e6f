#include "sim/RoomScenario.h"

#include "core/JsonSchema.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace feint::embedded {
extern const char* const kRoomSchema;
}

namespace feint::sim {
namespace {

/// The launcher's fields of a `launcher` or `script.crossing.rockets` object, over `l`'s.
void readLauncher(const nlohmann::json& j, world::RocketLauncherSettings& l) {
    if (j.contains("pitch_deg")) {
        l.pitch_deg = j["pitch_deg"].is_null()
                          ? std::nullopt
                          : std::optional<double>(j["pitch_deg"].get<double>());
    }
    l.dist_m = j.value("dist_m", l.dist_m);
    l.speed_mps = j.value("speed_mps", l.speed_mps);
    l.max_alive = j.value("max_alive", l.max_alive);
    l.max_alive_each = j.value("max_alive_each", l.max_alive_each);
    l.min_interval_s = j.value("min_interval_s", l.min_interval_s);
    l.lead = j.value("lead", l.lead);
    l.stagger = j.value("stagger", l.stagger);
}

/// Live rockets a launcher may have at once: its shooter's cap, or its own when lower.
std::size_t rocketsOf(const world::RocketLauncherSettings& l, std::size_t launchers) {
    const std::size_t shared = static_cast<std::size_t>(l.max_alive);
    if (l.max_alive_each <= 0) {
        return shared;
    }
    return std::min(shared, launchers * static_cast<std::size_t>(l.max_alive_each));
}

}  // namespace

RoomScenario RoomScenario::parse(const nlohmann::json& doc, const std::string& origin) {
    static const core::JsonSchema schema(embedded::kRoomSchema);
    const std::vector<std::string> errors = schema.validate(doc);
    if (!errors.empty()) {
        std::string message = origin + ": does not match the room schema";
        for (const std::string& e : errors) {
            message += "\n  " + e;
        }
        throw RoomScenarioError(message);
    }
    RoomScenario r;
    r.name = doc["name"].get<std::string>();
    r.description = doc.value("description", "");
    r.scene = doc["scene"].get<std::string>();
    if (doc.contains("scene_variant")) {
        r.scene_variant = doc["scene_variant"].get<std::uint32_t>();
    }
    r.simulation.tick_hz = doc.value("tick_hz", 60.0);
    r.simulation.count_collisions = false;
    if (doc.contains("avatars")) {
        const nlohmann::json& a = doc["avatars"];
        r.avatar_count = a.value("count", 0);
        r.avatar_spacing_m = a.value("spacing_m", 3.0);
        r.simulation.world.initial_health = a.value("health", 100.0);
        if (a.contains("command")) {
            r.avatar_command = world::commandFromName(a["command"].get<std::string>());
        }
    }
    if (doc.contains("launcher")) {
        const nlohmann::json& l = doc["launcher"];
        r.launcher_enabled = l.value("enabled", true);
        readLauncher(l, r.launcher);
        if (l.contains("seed")) {
            r.launcher_seed = l["seed"].get<std::uint32_t>();
        }
    }
    if (doc.contains("script")) {
        const nlohmann::json& sc = doc["script"];
        if (sc.contains("shooter")) {
            const nlohmann::json& sh = sc["shooter"];
            world::ShooterSettings shooter;
            shooter.distance_m = sh.value("distance_m", shooter.distance_m);
            shooter.speed_mps = sh.value("speed_mps", shooter.speed_mps);
            shooter.reload_s = sh.value("reload_s", shooter.reload_s);
            shooter.seed = sh.value("seed", shooter.seed);
            r.script_shooter = shooter;
        }
        if (sc.contains("route")) {
            r.script_route = sc["route"].get<std::string>();
        }
        if (sc.contains("probe")) {
            r.script_probe_seed = sc["probe"].value("seed", 1u);
        }
        if (sc.contains("crossing")) {
            const nlohmann::json& c = sc["crossing"];
            CrossingSettings crossing;
            crossing.size = c.value("size", crossing.size);
            crossing.abreast = c.value("abreast", crossing.abreast);
            crossing.spacing_m = c.value("spacing_m", crossing.spacing_m);
            crossing.gap_m = c.value("gap_m", crossing.gap_m);
            r.script_crossing = crossing;
            if (c.contains("rockets")) {
                world::RocketLauncherSettings rockets;
                readLauncher(c["rockets"], rockets);
                rockets.seed = c["rockets"].value("seed", rockets.seed);
                r.script_crossing_rockets = rockets;
            }
        }
    }
    if (doc.contains("wander")) {
        r.wander = doc["wander"].value("enabled", true);
        r.wander_change_s = doc["wander"].value("change_s", r.wander_change_s);
    }
    // The crossing's avatars are the room's, walked by it alone.
    const int crossing_avatars = r.script_crossing ? 2 * r.script_crossing->size : 0;
    if (r.script_crossing) {
        const auto refuse = [&](const std::string& field, const std::string& why) {
            throw RoomScenarioError(origin + ": field '" + field + "': " + why);
        };
        if (r.avatar_count != 0) {
            refuse("avatars/count",
                   "must be 0 or absent in a crossing room (script/crossing): its avatars are the "
                   "crossing's");
        }
        if (r.launcher_enabled) {
            refuse("launcher/enabled",
                   "a crossing room's launchers are script/crossing/rockets: the launcher is "
                   "not enabled");
        }
        if (r.wander) {
            refuse("wander/enabled", "the crossing walks its avatars: they do not wander");
        }
        if (r.script_route || r.script_probe_seed) {
            refuse("script/crossing",
                   "the crossing walks its avatars: no script/route or script/probe beside it");
        }
    }
    const int max_avatars = doc.contains("avatars") && doc["avatars"].contains("max")
                                ? doc["avatars"]["max"].get<int>()
                                : std::max({1024, r.avatar_count, crossing_avatars});
    if (max_avatars < r.avatar_count) {
        throw RoomScenarioError(origin + ": field 'avatars/max': below 'avatars/count'");
    }
    if (max_avatars < crossing_avatars) {
        throw RoomScenarioError(origin +
                                ": field 'avatars/max': below the crossing's two groups "
                                "(2 x script/crossing/size)");
    }
    r.simulation.world.max_avatars = static_cast<std::size_t>(max_avatars);
    if (doc.contains("budget")) {
        const nlohmann::json& b = doc["budget"];
        PlanBudgetSettings& s = r.simulation.budget;
        s.nodes_per_tick = b.value("nodes_per_tick", s.nodes_per_tick);
        s.total_nodes_per_tick = b.value("total_nodes_per_tick", s.total_nodes_per_tick);
        s.nodes_per_second = b.value("nodes_per_second", s.nodes_per_second);
        s.wall_clock_s = b.value("wall_clock_ms", 0.0) / 1000.0;
        s.adaptive = b.value("adaptive", false);
        s.tree_nodes_total = b.value("tree_nodes_total", s.tree_nodes_total);
    }
    if (doc.contains("planner")) {
        try {
            r.simulation.planner = planner::plannerSettingsFromJson(doc["planner"]);
        } catch (const std::invalid_argument& e) {
            throw RoomScenarioError(origin + ": field 'planner': " + e.what());
        }
    }
    if (doc.contains("game")) {
        const nlohmann::json& g = doc["game"];
        r.game.knockouts = g.value("knockouts", r.game.knockouts);
        r.game.respawn_s = g.value("respawn_s", r.game.respawn_s);
        r.game.round_s = g.value("round_s", r.game.round_s);
    }
    if (doc.contains("stream")) {
        const nlohmann::json& st = doc["stream"];
        r.stream.interest_m = st.value("interest_m", r.stream.interest_m);
        r.stream.interest_avatars = st.value("interest_avatars", r.stream.interest_avatars);
        r.stream.interest_bytes_per_s =
            st.value("interest_bytes_per_s", r.stream.interest_bytes_per_s);
    }
    if (doc.contains("fire")) {
        const nlohmann::json& f = doc["fire"];
        r.fire.min_interval_s = f.value("min_interval_s", r.fire.min_interval_s);
        r.fire.max_alive_per_shooter =
            f.value("max_alive_per_shooter", r.fire.max_alive_per_shooter);
        r.fire.speed_mps = f.value("speed_mps", r.fire.speed_mps);
        r.fire.lifetime_s = f.value("lifetime_s", r.fire.lifetime_s);
        r.fire.origin_tolerance_m = f.value("origin_tolerance_m", r.fire.origin_tolerance_m);
    }
    // Slots for the launchers' rockets (the room's cap, or every avatar's own when lower; the
    // crossing's launchers have a shooter each, so each its own cap), and for the players'.
    std::size_t launcher_rockets = rocketsOf(r.launcher, static_cast<std::size_t>(max_avatars));
    if (r.script_crossing_rockets) {
        launcher_rockets +=
            static_cast<std::size_t>(crossing_avatars) * rocketsOf(*r.script_crossing_rockets, 1);
    }
    r.simulation.world.max_rockets =
        launcher_rockets + static_cast<std::size_t>(max_avatars) + 1024;
    return r;
}

RoomScenario RoomScenario::load(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw RoomScenarioError(path + ": cannot be read");
    }
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text.str());
    } catch (const nlohmann::json::parse_error& e) {
        throw RoomScenarioError(path + ": not valid JSON: " + e.what());
    }
    return parse(doc, path);
}

}  // namespace feint::sim
