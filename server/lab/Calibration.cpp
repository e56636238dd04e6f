#include "lab/Calibration.h"

#include <chrono>

namespace feint::lab {
namespace {

// 2000 expansions per tick: more than either tree takes between commits, so every tick grows
// until its frontier or horizon is exhausted and the time measured is all expansion work.
constexpr double kCalibrationNodesPerTick = 2000.0;

RunTally measure(const LabData& data, ExperimentKind kind, const std::string& scene,
                 double duration_s) {
    ExperimentSpec spec;
    spec.kind = kind;
    spec.budget.nodes_per_ms = kCalibrationNodesPerTick / spec.budget.msPerTick(1.0);
    ExperimentPoint p;
    p.scene = scene;
    p.ms_per_frame = 1.0;
    p.max_alive = 7;
    return runPoint(spec, p, data, 1, duration_s);
}

double perMs(const RunTally& t) {
    return t.plan_s > 0.0 ? t.expansions / (t.plan_s * 1000.0) : 0.0;
}

}  // namespace

nlohmann::ordered_json Calibration::toJson() const {
    return {{"expansions_per_ms", expansions_per_ms},
            {"command_expansions_per_ms", command_expansions_per_ms},
            {"dodge_expansions_per_ms", dodge_expansions_per_ms},
            {"calibration_s", wall_s}};
}

Calibration calibrate(const LabData& data) {
    const auto start = std::chrono::steady_clock::now();
    const RunTally commands = measure(data, ExperimentKind::Maze, "maze", 8.0);
    const RunTally dodge = measure(data, ExperimentKind::RandomRockets, "open_field", 8.0);
    Calibration c;
    c.command_expansions_per_ms = perMs(commands);
    c.dodge_expansions_per_ms = perMs(dodge);
    RunTally both = commands;
    both.merge(dodge);
    c.expansions_per_ms = perMs(both);
    c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return c;
}

}  // namespace feint::lab
