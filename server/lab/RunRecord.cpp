#include "lab/RunRecord.h"

#include "lab/PointRunner.h"
#include "world/Command.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace feint::lab {
namespace {

namespace fs = std::filesystem;

// A launcher's settings as the room file writes them (`launcher`, script.crossing.rockets).
nlohmann::ordered_json launcherJson(const world::RocketLauncherSettings& l) {
    nlohmann::ordered_json pitch = nullptr;
    if (l.pitch_deg) {
        pitch = *l.pitch_deg;
    }
    return {{"pitch_deg", pitch},
            {"dist_m", l.dist_m},
            {"speed_mps", l.speed_mps},
            {"max_alive", l.max_alive},
            {"min_interval_s", l.min_interval_s},
            {"lead", l.lead},
            {"seed", l.seed}};
}

}  // namespace

std::optional<std::string> unrecordable(const ExperimentSpec& spec) {
    if (spec.budget.wall_clock) {
        return "a wall-clock budget does not run the same twice";
    }
    return std::nullopt;
}

RunRecord runRecord(const ExperimentSpec& spec, std::size_t index, std::uint32_t seed) {
    const ExperimentPoint& p = spec.points.at(index);
    RunRecord r;
    r.room = spec.name + "_p" + std::to_string(index);
    nlohmann::ordered_json& s = r.scenario;
    s["format"] = "feint-room";
    s["version"] = 1;
    s["name"] = r.room;
    s["description"] = "Point " + std::to_string(index) + " of the lab's " + spec.name + " (" +
                       p.swept.dump() + "), seed " + std::to_string(seed) +
                       ", as feint-lab run --record wrote it: " + spec.title;
    s["scene"] = p.scene;
    if (p.vary_scene) {
        s["scene_variant"] = seed;  // runPoint's variant of the repeat's seed
    }
    s["tick_hz"] = spec.budget.tick_hz;
    // The crossing's groups are its only avatars (script.crossing).
    const bool crossing = spec.kind == ExperimentKind::Crossing;
    nlohmann::ordered_json avatars = {{"count", crossing ? 0 : 1}, {"health", kLabHealth}};
    if (spec.kind == ExperimentKind::Scenes) {
        avatars["command"] = std::string(world::commandName(world::Command::Forward));
    }
    s["avatars"] = avatars;
    // The launcher and the shooter as runPoint sets them up, written field by field.
    if (spec.kind == ExperimentKind::Shooter) {
        const world::ShooterSettings sh = shooterFor(p, seed);
        s["script"] = {{"shooter",
                        {{"distance_m", sh.distance_m},
                         {"speed_mps", sh.speed_mps},
                         {"reload_s", sh.reload_s},
                         {"seed", sh.seed}}}};
    } else if (spec.kind == ExperimentKind::Maze) {
        s["script"] = {{"route", p.route}};
    } else if (spec.kind == ExperimentKind::Response) {
        s["script"] = {{"probe", {{"seed", seed}}}};
    } else if (crossing) {
        nlohmann::ordered_json c = {{"size", p.group_size},
                                    {"abreast", p.abreast},
                                    {"spacing_m", p.spacing_m},
                                    {"gap_m", p.gap_m}};
        if (p.rockets) {
            // Each avatar k's launcher is seeded seed * 1000 + k, as runPoint's.
            c["rockets"] = launcherJson(launcherFor(p, seed));
        }
        s["script"] = {{"crossing", c}};
    }
    if (spec.kind == ExperimentKind::RandomRockets) {
        nlohmann::ordered_json l = {{"enabled", true}};
        l.update(launcherJson(launcherFor(p, seed)));
        s["launcher"] = l;
    } else {
        s["launcher"] = {{"enabled", false}};
    }
    // The lab knocks nobody out (its avatars' health is kLabHealth): nor does the room.
    s["game"] = {{"knockouts", false}};
    if (p.nodes_per_s) {
        s["budget"] = {{"nodes_per_second", *p.nodes_per_s}, {"adaptive", false}};
    } else {
        s["budget"] = {{"nodes_per_tick", spec.budget.nodesPerTick(p.ms_per_frame)},
                       {"adaptive", false}};
    }
    nlohmann::ordered_json planner = nlohmann::ordered_json::parse(p.planner.dump());
    if (p.strategy) {
        planner[followsCommand(spec.kind) ? "command_strategy" : "dodge_strategy"] =
            planner::strategyName(*p.strategy);
    }
    planner["analysis"] = planner::analysisName(p.analysis);
    planner["max_depth"] = p.max_depth;
    s["planner"] = planner;
    return r;
}

void writeRunRecord(const std::string& dir, const RunRecord& record, const RunTally& tally,
                    motion::MotionGraphKind graph, double tick_hz) {
    fs::create_directories(dir);
    const fs::path scenario = fs::absolute(fs::path(dir) / (record.room + ".json"));
    const fs::path recording = fs::path(dir) / (record.room + ".recording");
    {
        std::ofstream out(scenario);
        out << record.scenario.dump(2) << "\n";
        if (!out.flush()) {
            throw std::runtime_error(scenario.string() + ": cannot be written");
        }
    }
    std::ofstream out(recording);
    // The server's recording format (net::Server): a header a room, then the end lines. The
    // budget is the scenario's (budget_nodes 0), the seed only names the run.
    out << nlohmann::json({{"format", "feint-recording"},
                           {"version", 1},
                           {"seed", 0},
                           {"scenario", scenario.string()},
                           {"tick_hz", tick_hz},
                           {"motion_graph", motion::motionGraphKindName(graph)},
                           {"budget_nodes", 0}})
               .dump()
        << "\n";
    out << nlohmann::json({{"end", true},
                           {"room", record.room},
                           {"ticks", tally.ticks},
                           {"world_hash", tally.world_hash}})
               .dump()
        << "\n";
    if (!out.flush()) {
        throw std::runtime_error(recording.string() + ": cannot be written");
    }
}

}  // namespace feint::lab
