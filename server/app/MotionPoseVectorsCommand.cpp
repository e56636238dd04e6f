// `feint-motion pose-vectors`: writes the shared pose vectors that every pose evaluator (the
// C++ one here, the browser's) must reproduce.
#include "app/MotionCommands.h"
#include "motion/MotionLibraryFile.h"
#include "motion/PoseVectors.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <memory>

namespace feint::app {

void addPoseVectorsCommand(CLI::App& app) {
    struct Options {
        std::string library = FEINT_SCENARIOS_DIR "/motions/default.json";
        std::string out;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "pose-vectors", "Write the shared pose vectors: segments and a time -> 16 part transforms");
    cmd->add_option("--library", options->library, "Motion library file")->capture_default_str();
    cmd->add_option("--out", options->out,
                    "Where to write (e.g. protocol/vectors/segment-poses.json)")
        ->required();
    cmd->callback([options]() {
        try {
            const motion::MotionLibrary library = motion::loadMotionLibrary(options->library);
            std::ofstream out(options->out);
            if (!out) {
                throw std::runtime_error(options->out + ": cannot be written");
            }
            out << motion::makePoseVectors(library).dump(1) << "\n";
        } catch (const std::exception& e) {
            std::cerr << "feint-motion: " << e.what() << "\n";
            throw CLI::RuntimeError(1);
        }
    });
}

}  // namespace feint::app
