#pragma once

#include "lab/Calibration.h"
#include "lab/ExperimentSpec.h"
#include "lab/PointRunner.h"
#include "motion/MotionLog.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace feint::lab {

/// How `feint-lab run` runs an experiment.
struct RunOptions {
    bool quick = false;                 ///< the experiment's CI-sized samples
    std::optional<std::uint32_t> seed;  ///< overrides the file's seed
    int jobs = 1;                       ///< threads running independent runs
    std::ostream* progress = nullptr;   ///< progress lines (stderr), or none
    Calibration calibration;            ///< this machine's planner speed, recorded
    std::string command;                ///< the command line, recorded
    /// If set, gets the committed motion of every point's first repeat, one run per point
    /// named "NAME/pK" (K from 0, the rows' order).
    motion::MotionLog* motion_log = nullptr;
    /// If set, every point's first repeat is written there as a run record (lab::RunRecord:
    /// NAME_pK.json and NAME_pK.recording), unless the experiment cannot be (said on
    /// `progress`).
    std::string record_dir;
};

/// Runs every point of an experiment (repeats on `jobs` threads; the result does not depend
/// on `jobs`) and returns the result document (format: scenarios/experiments/README.md).
nlohmann::ordered_json runExperiment(const ExperimentSpec& spec, const LabData& data,
                                     const RunOptions& options);

/// The rows of a result document as CSV: one line per row, nested values flattened
/// (`hit_rate.mean`, `hit_rate.ci95_lo`, ...).
std::string resultCsv(const nlohmann::ordered_json& result);

/// This machine: CPU model, hardware threads, compiler.
nlohmann::ordered_json machineInfo();

}  // namespace feint::lab
