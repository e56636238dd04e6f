#include "lab/RunRecord.h"

#include "world/Command.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace feint::lab {
namespace {

namespace fs = std::filesystem;

// The lab's avatar health (PointRunner): no run ends it.
constexpr double kLabHealth = 100000.0;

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
    nlohmann::ordered_json avatars = {{"count", 1}, {"health", kLabHealth}};
    // As PointRunner: the strategy under test is the command strategy where a command is
    // followed (a scene's forward, the maze's route), else the dodge strategy.
    const bool commands = spec.kind == ExperimentKind::Scenes || spec.kind == ExperimentKind::Maze;
    if (spec.kind == ExperimentKind::Scenes) {
        avatars["command"] = std::string(world::commandName(world::Command::Forward));
    }
    s["avatars"] = avatars;
    if (spec.kind == ExperimentKind::Shooter) {
        s["script"] = {{"shooter",
                        {{"distance_m", p.fire_distance_m},
                         {"speed_mps", p.shot_speed_mps},
                         {"reload_s", p.reload_s},
                         {"seed", seed}}}};
    } else if (spec.kind == ExperimentKind::Maze) {
        s["script"] = {{"route", p.route}};
    } else if (spec.kind == ExperimentKind::Response) {
        s["script"] = {{"probe", {{"seed", seed}}}};
    }
    if (spec.kind == ExperimentKind::RandomRockets) {
        s["launcher"] = {{"enabled", true},          {"pitch_deg", p.pitch_deg},
                         {"dist_m", p.dist_m},       {"speed_mps", p.speed_mps},
                         {"max_alive", p.max_alive}, {"min_interval_s", p.min_interval_s},
                         {"lead", p.lead},           {"seed", seed}};
    } else {
        s["launcher"] = {{"enabled", false}};
    }
    if (p.nodes_per_s) {
        s["budget"] = {{"nodes_per_second", *p.nodes_per_s}, {"adaptive", false}};
    } else {
        s["budget"] = {{"nodes_per_tick", spec.budget.nodesPerTick(p.ms_per_frame)},
                       {"adaptive", false}};
    }
    nlohmann::ordered_json planner = nlohmann::ordered_json::parse(p.planner.dump());
    if (p.strategy) {
        planner[commands ? "command_strategy" : "dodge_strategy"] =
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
