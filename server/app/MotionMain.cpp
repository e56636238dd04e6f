// feint-motion: the motion library tool (synthesize, summarize, import).

#include "app/MotionCommands.h"
#include "motion/ClipAnalysis.h"
#include "motion/MotionLibraryFile.h"
#include "motion/synth/MotionSynthesizer.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#ifndef FEINT_SCENARIOS_DIR
#error "FEINT_SCENARIOS_DIR must name the scenarios folder"
#endif

namespace feint::app {
namespace {

std::string joined(const std::vector<int>& ids) {
    std::string out;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        out += (i ? "," : "") + std::to_string(ids[i]);
    }
    return out;
}

double round3(double v) {
    return std::round(v * 1000.0) / 1000.0;
}

}  // namespace

void addSynthCommand(CLI::App& app) {
    struct Options {
        std::string out;
        motion::synth::SynthSettings settings;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "synth",
        "Synthesize the 22 clips of the thesis' motion graph and the 2 knockout clips, and write "
        "the library");
    cmd->add_option("--out", options->out, "Library file to write (JSON)")->required();
    cmd->add_option("--blend-frames", options->settings.blend_frames,
                    "Blend overlap n of Figure 6.3 (frames)")
        ->capture_default_str()
        ->check(CLI::Range(1, 8));
    cmd->add_option("--walk-speed", options->settings.walk_speed_mps,
                    "Steady walking speed (metres per second)")
        ->capture_default_str()
        ->check(CLI::Range(0.5f, 1.3f));
    cmd->callback([options]() {
        try {
            const motion::MotionLibrary library =
                motion::synth::synthesizeMotionLibrary(options->settings);
            motion::saveMotionLibrary(library, motion::synth::kSynthSource, options->out);
            std::cerr << "feint-motion: wrote " << library.clips().size() << " clips to "
                      << options->out << "\n";
        } catch (const std::exception& e) {
            std::cerr << e.what() << "\n";
            throw CLI::RuntimeError(1);
        }
    });
}

void addSummaryCommand(CLI::App& app) {
    struct Options {
        std::string library = std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json";
        bool json = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("summary", "Print one row of measurements per clip");
    cmd->add_option("--library", options->library, "Motion library file")->capture_default_str();
    cmd->add_flag("--json", options->json, "Print a JSON array instead of a table");
    cmd->callback([options]() {
        std::unique_ptr<motion::MotionLibrary> library;
        try {
            library = std::make_unique<motion::MotionLibrary>(
                motion::loadMotionLibrary(options->library));
        } catch (const motion::MotionLibraryError& e) {
            std::cerr << e.what() << "\n";
            throw CLI::RuntimeError(1);
        }
        nlohmann::json rows = nlohmann::json::array();
        if (!options->json) {
            std::printf("%3s  %-33s %6s %4s %6s  %-27s %4s %7s %7s %7s %6s %6s\n", "id", "name",
                        "frames", "fps", "dur_s", "next", "pref", "fwd_m", "lat_m", "turn", "max_h",
                        "min_h");
        }
        for (const motion::Clip& clip : library->clips()) {
            const motion::ClipMeasures m =
                motion::measureClip(clip, library->fps(), library->skeleton());
            if (options->json) {
                rows.push_back({{"id", clip.id},
                                {"name", clip.name},
                                {"frames", clip.frameCount()},
                                {"fps", library->fps()},
                                {"duration_s", round3(m.duration_s)},
                                {"next", clip.next},
                                {"preference", round3(clip.preference)},
                                {"inverse_of", clip.inverse_of},
                                {"knockout", clip.knockout},
                                {"forward_m", round3(m.forward_m)},
                                {"lateral_m", round3(m.lateral_m)},
                                {"turn_deg", round3(m.turn_deg)},
                                {"max_height_m", round3(m.max_height_m)},
                                {"min_height_m", round3(m.min_height_m)},
                                {"max_part_step_m", round3(m.max_part_step_m)},
                                {"max_feet_clearance_m", round3(m.max_feet_clearance_m)},
                                {"max_depth_m", round3(m.max_depth_m)},
                                {"min_width_m", round3(m.min_width_m)}});
            } else {
                std::printf(
                    "%3d  %-33s %6d %4.0f %6.2f  %-27s %4.2f %7.3f %7.3f %7.1f %6.3f %6.3f%s\n",
                    clip.id, clip.name.c_str(), clip.frameCount(), library->fps(), m.duration_s,
                    joined(clip.next).c_str(), clip.preference, m.forward_m, m.lateral_m,
                    m.turn_deg, m.max_height_m, m.min_height_m, clip.knockout ? "  knockout" : "");
            }
        }
        if (options->json) {
            std::cout << rows.dump(2) << "\n";
        }
    });
}

}  // namespace feint::app

int main(int argc, char** argv) {
    CLI::App app{"feint-motion: synthesize, inspect and import Feint motion libraries"};
    app.require_subcommand(1);
    feint::app::addSynthCommand(app);
    feint::app::addSummaryCommand(app);
    feint::app::addImportBvhCommand(app);
    feint::app::addMocapWalkCommand(app);
    feint::app::addPoseVectorsCommand(app);
    feint::app::addGraphCommand(app);
    feint::app::addQualityCommand(app);
    CLI11_PARSE(app, argc, argv);
    return 0;
}
