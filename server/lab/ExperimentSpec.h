#pragma once

#include "lab/ExperimentPoint.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace feint::lab {

/// An experiment file that cannot be used; the message names the file and the field.
class ExperimentError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// What an experiment drives (scenarios/experiments/README.md).
enum class ExperimentKind {
    Scenes,         ///< 6.2.2: command forward through one scene per point
    Maze,           ///< 6.2.3: the route follower through the maze; remaining nodes
    RandomRockets,  ///< 6.3.3-6.3.5: Figure 6.23's launcher; hit rate
    Shooter,        ///< 6.3.2: the scripted shooter; hit rate
    Response,       ///< a pilot's new directions: command to the first clip serving it
    Crossing        ///< two groups walking through each other (sim::CrossingGroups)
};

/// How a thesis budget in milliseconds per frame becomes the planner's budget per tick.
struct BudgetSpec {
    bool wall_clock = false;     ///< true: wall-clock per tick; false: node counts (reproducible)
    double nodes_per_ms = 20.0;  ///< node budgets: expansions granted per thesis millisecond
    double thesis_fps = 86.0;    ///< the thesis' frame rate (6.2.2)
    double tick_hz = 60.0;       ///< our simulation tick

    /// Thinking time per tick (ms) for X ms per thesis frame: the same share of each second.
    double msPerTick(double ms_per_frame) const { return ms_per_frame * thesis_fps / tick_hz; }
    /// Node expansions per tick for X ms per thesis frame (at least 1).
    std::int64_t nodesPerTick(double ms_per_frame) const;
};

/// How long each point runs, in a full run or a --quick one.
struct SampleSpec {
    double duration_s = 60.0;  ///< simulated seconds per repeat (maze, scenes: a time limit)
    int repeats = 1;           ///< independent runs per point (seeds seed*1000 + repeat)
};

/// One swept parameter and its values.
struct SweepAxis {
    std::string param;
    std::vector<nlohmann::json> values;
};

/// An experiment file (scenarios/experiments/NAME.json, schema experiment.schema.json).
struct ExperimentSpec {
    std::string name;
    std::string title;
    std::string description;
    ExperimentKind kind = ExperimentKind::RandomRockets;
    BudgetSpec budget;
    SampleSpec full;
    SampleSpec quick;
    std::uint32_t seed = 1;
    std::vector<SweepAxis> sweep;
    std::vector<ExperimentPoint>
        points;  ///< the cartesian product of the sweep, first axis outermost
    nlohmann::ordered_json chart = nlohmann::ordered_json::object();  ///< x, x_label, metric, ...
    nlohmann::ordered_json thesis = nlohmann::ordered_json::array();  ///< the thesis' rows
    nlohmann::ordered_json thesis_claims = nlohmann::ordered_json::array();  ///< stated results
    nlohmann::ordered_json document;                                         ///< the file as read

    /// Reads and validates a file; throws ExperimentError naming the file and the field.
    static ExperimentSpec load(const std::string& path);
    /// Validates a parsed document; `origin` starts every error message.
    static ExperimentSpec parse(const nlohmann::ordered_json& document, const std::string& origin);
};

/// The name of a kind as written in files: scenes, maze, random_rockets, shooter.
std::string experimentKindName(ExperimentKind kind);

}  // namespace feint::lab
