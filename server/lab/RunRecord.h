#pragma once

#include "lab/ExperimentSpec.h"
#include "lab/RunTally.h"
#include "motion/MotionGraph.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace feint::lab {

/// A lab run that the server can play again (`feint-lab run --record DIR`): a room scenario
/// that sets up the point as the lab did (its scene, one avatar with the lab's health and
/// command, or the crossing's two groups with their launchers, its scene variant, the point's
/// launcher or scripted shooter, route or pilot probe with its seed, no knockouts, the budget
/// and the planner settings) and a
/// recording of the server's format with no inputs, whose end line is the lab run's tick count
/// and world hash. `feint-server --replay DIR/NAME_pK.recording` re-runs it headless and
/// checks the hash; `feint-server --watch DIR/NAME_pK.recording` runs it live for the browser,
/// trees and all.
struct RunRecord {
    std::string room;                 ///< NAME_pK: the room's name
    nlohmann::ordered_json scenario;  ///< a feint-room document
};

/// Why an experiment's runs cannot be played again by a room (a wall-clock budget does not run
/// the same twice), or nothing when they can. Every kind can: scenes (and their variants),
/// the maze's route, random rockets, the scripted shooter, the pilot probe and the crossing.
std::optional<std::string> unrecordable(const ExperimentSpec& spec);

/// The room that re-runs point `index` of `spec` with `seed` (the seed runPoint was given).
RunRecord runRecord(const ExperimentSpec& spec, std::size_t index, std::uint32_t seed);

/// Writes DIR/ROOM.json (the scenario) and DIR/ROOM.recording (header and end line) for a run
/// of `record` that made `tally`; throws std::runtime_error when a file cannot be written.
void writeRunRecord(const std::string& dir, const RunRecord& record, const RunTally& tally,
                    motion::MotionGraphKind graph, double tick_hz);

}  // namespace feint::lab
