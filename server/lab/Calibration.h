#pragma once

#include "lab/PointRunner.h"

#include <nlohmann/json.hpp>

namespace feint::lab {

/// Planner speed on this machine: node expansions per millisecond of plan phase, measured on a
/// short run of each application with a budget large enough that the planner never waits.
struct Calibration {
    double command_expansions_per_ms = 0.0;  ///< maze route, commands (6.2)
    double dodge_expansions_per_ms = 0.0;    ///< open field, random rockets (6.3)
    double expansions_per_ms = 0.0;          ///< both runs together
    double wall_s = 0.0;                     ///< how long the calibration took

    /// As recorded in the lab's output JSON.
    nlohmann::ordered_json toJson() const;
};

/// Measures the planner's speed (about a second or two); needs the scenes "maze" and
/// "open_field" in data.
Calibration calibrate(const LabData& data);

}  // namespace feint::lab
