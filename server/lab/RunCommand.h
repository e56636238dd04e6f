#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace feint::lab {

/// Arguments of `feint-lab run`.
struct RunArguments {
    std::vector<std::string> files;  ///< experiment files (scenarios/experiments/NAME.json)
    std::string out_dir;             ///< where NAME.csv and NAME.json go
    bool quick = false;
    std::optional<std::uint32_t> seed;
    int jobs = 1;
    std::string scenarios_dir;  ///< empty: the experiment file's folder's parent
    bool quiet = false;         ///< no progress lines
    /// The motion graph the avatars play: thesis (results NAME.json) or exits (NAME.exits.json).
    std::string motion_graph = "thesis";
    /// Also write DIR/NAME.motion.jsonl (NAME.exits.motion.jsonl): the motion log of every
    /// point's first repeat, for `feint-motion quality --log`.
    bool motion_logs = false;
    std::string record_dir;  ///< --record
};

/// Runs experiments and writes DIR/NAME.csv and DIR/NAME.json for each (NAME.exits.* with the
/// exits graph); prints a summary line
/// per experiment to out, progress and errors to err. Every file is validated (and its scenes
/// loaded) before any runs. Returns the exit code: 0, or 1 on any error.
int runExperiments(const RunArguments& args, const std::string& command_line, std::ostream& out,
                   std::ostream& err);

/// Prints each experiment of a folder: name, kind, points and title. Returns the exit code.
int listExperiments(const std::string& dir, std::ostream& out, std::ostream& err);

/// Measures and prints the planner's expansions per millisecond on this machine.
int runCalibrate(const std::string& scenarios_dir, std::ostream& out, std::ostream& err);

/// Adds `run`, `list` and `calibrate` to the lab's command line.
void addExperimentCommands(CLI::App& app);

}  // namespace feint::lab
