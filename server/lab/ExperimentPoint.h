#pragma once

#include "planner/PlannerSettings.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace feint::lab {

/// The parameters of one measured point of an experiment: the experiment's `base` with one
/// value of each swept parameter applied (field names as in the experiment file).
struct ExperimentPoint {
    std::string scene;           ///< a scene of scenarios/scenes/
    double ms_per_frame = 10.0;  ///< the thesis' thinking time per frame (ms)
    /// When set: the budget in expansions a second (PlanBudgetSettings::nodes_per_second)
    /// instead of ms_per_frame's, reaching below one a tick (the scarce-budget panels).
    std::optional<double> nodes_per_s;
    std::optional<planner::Strategy> strategy;  ///< the strategy under test (default: Feint's)
    planner::Analysis analysis = planner::Analysis::BestPath;
    int max_depth = 0;            ///< 0: unlimited
    int max_alive = 7;            ///< random rockets alive at once
    double speed_mps = 20.0;      ///< random rockets' speed (metres per second)
    double pitch_deg = 0.0;       ///< random rockets' elevation (degrees)
    double dist_m = 30.0;         ///< random rockets' launch distance (metres)
    double min_interval_s = 0.1;  ///< between two launches (seconds)
    /// Random rockets lead the avatar (aim where its committed motion takes it) instead of
    /// aiming where it is at launch (the thesis).
    bool lead = false;
    /// scenes: each repeat plays a variant of the scene drawn from its seed (world::sceneVariant)
    bool vary_scene = false;
    double fire_distance_m = 20.0;  ///< scripted shooter: distance it fires from (metres)
    double shot_speed_mps = 25.0;   ///< scripted shooter: rocket speed (metres per second)
    double reload_s = 0.5;          ///< scripted shooter: pause after a rocket ends (seconds)
    std::string route = "fixed";    ///< maze: the scene's route to follow
    int group_size = 20;            ///< crossing: avatars a group
    int abreast = 4;                ///< crossing: a group's width in avatars
    double spacing_m = 1.5;         ///< crossing: between neighbours of a group (metres)
    double gap_m = 12.0;            ///< crossing: between the groups' fronts (metres)
    /// crossing: every avatar has a random-rocket launcher of its own (the point's launcher
    /// settings, as random_rockets)
    bool rockets = false;
    /// Planner settings the experiment changes from Feint's defaults (fields of
    /// PlannerSettings as in scenario JSON, e.g. the thesis' tree without a horizon), applied
    /// before strategy, analysis and max_depth, which have parameters of their own.
    nlohmann::json planner = nlohmann::json::object();
    /// The swept parameters' values of this point, in sweep order (they open its row).
    nlohmann::ordered_json swept = nlohmann::ordered_json::object();
};

/// Applies one parameter (a field of `base` or a swept value) to a point; throws
/// std::invalid_argument saying what is wrong with the value. `planner.FIELD` sets one
/// planner setting (a scalar, as in `planner`), so that a sweep can vary it.
void applyParameter(ExperimentPoint& point, const std::string& name, const nlohmann::json& value);

}  // namespace feint::lab
