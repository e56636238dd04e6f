// `feint-motion graph`: the motion graph the avatars play, its exits and the gaps its
// transitions leave for the blend to close.
#include "app/MotionCommands.h"
#include "motion/MotionGraph.h"
#include "motion/MotionLibraryFile.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace feint::app {
namespace {

double round3(double v) {
    return std::round(v * 1000.0) / 1000.0;
}

/// The largest gaps of one kind of transition.
struct GapBounds {
    int count = 0;
    float joint_m = 0.0f;
    float root_m = 0.0f;
    float turn_deg = 0.0f;

    void add(const motion::GraphTransition& t) {
        ++count;
        joint_m = std::max(joint_m, t.joint_gap_m);
        root_m = std::max(root_m, t.root_gap_m);
        turn_deg = std::max(turn_deg, t.turn_gap_deg);
    }
    nlohmann::json json() const {
        return {{"count", count},
                {"max_joint_gap_m", round3(joint_m)},
                {"max_root_gap_m", round3(root_m)},
                {"max_turn_gap_deg", round3(turn_deg)}};
    }
};

}  // namespace

void addGraphCommand(CLI::App& app) {
    struct Options {
        std::string library = FEINT_SCENARIOS_DIR "/motions/default.json";
        std::string kind = "exits";
        motion::MotionGraphSettings settings;
        bool json = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "graph", "The motion graph the avatars play: exits per clip and the gaps of transitions");
    cmd->add_option("--library", options->library, "Motion library file")->capture_default_str();
    cmd->add_option("--graph", options->kind, "thesis, exits or warps")
        ->capture_default_str()
        ->check(CLI::IsMember({"thesis", "exits", "warps"}));
    cmd->add_option("--exit-spacing", options->settings.exit_spacing_frames,
                    "Largest distance between two exits of a clip (frames)")
        ->capture_default_str()
        ->check(CLI::Range(1, 60));
    cmd->add_option("--max-joint-gap", options->settings.max_joint_gap_m,
                    "Largest joint gap over the blend window of a transition found (metres)")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 2.0f));
    cmd->add_flag("--json", options->json, "Print JSON instead of a table");
    cmd->callback([options]() {
        try {
            options->settings.kind = motion::parseMotionGraphKind(options->kind);
            const motion::MotionLibrary source = motion::loadMotionLibrary(options->library);
            const motion::MotionGraph graph(source, options->settings);
            GapBounds authored;
            GapBounds found;
            for (const motion::GraphTransition& t : graph.transitions()) {
                (t.authored ? authored : found).add(t);
            }
            nlohmann::json clips = nlohmann::json::array();
            for (const motion::Clip& clip : source.clips()) {
                int out_found = 0;
                for (const motion::GraphTransition& t : graph.transitions()) {
                    out_found += t.from_clip == clip.id && !t.authored ? 1 : 0;
                }
                // A knockout clip has none found: only its own `next` (Clip::knockout).
                clips.push_back({{"id", clip.id},
                                 {"name", clip.name},
                                 {"knockout", clip.knockout},
                                 {"exits", graph.exits(clip.id)},
                                 {"transitions_found", out_found}});
            }
            nlohmann::json transitions = nlohmann::json::array();
            for (const motion::GraphTransition& t : graph.transitions()) {
                transitions.push_back({{"from", {t.from_clip, t.from_frame}},
                                       {"to", {t.to_clip, t.to_frame}},
                                       {"authored", t.authored},
                                       {"joint_gap_m", round3(t.joint_gap_m)},
                                       {"root_gap_m", round3(t.root_gap_m)},
                                       {"turn_gap_deg", round3(t.turn_gap_deg)}});
            }
            const nlohmann::json doc = {
                {"graph", options->kind},
                {"exit_spacing_frames", options->settings.exit_spacing_frames},
                {"max_joint_gap_m", options->settings.max_joint_gap_m},
                {"pieces", graph.pieces().clips().size()},
                {"authored", authored.json()},
                {"found", found.json()},
                {"clips", clips},
                {"transitions", transitions}};
            if (options->json) {
                std::cout << doc.dump(2) << "\n";
                return;
            }
            std::printf("graph %s: %zu pieces, exits at most %d frames apart\n",
                        options->kind.c_str(), graph.pieces().clips().size(),
                        options->settings.exit_spacing_frames);
            std::printf("%-10s %6s %12s %11s %11s\n", "kind", "count", "joint_gap_m", "root_gap_m",
                        "turn_gap_deg");
            for (const auto& [name, g] : {std::pair{"authored", authored}, {"found", found}}) {
                std::printf("%-10s %6d %12.3f %11.3f %11.1f\n", name, g.count, g.joint_m, g.root_m,
                            g.turn_deg);
            }
            for (const auto& c : clips) {
                std::printf("%3d %-33s found %3d  exits %s%s\n", c["id"].get<int>(),
                            c["name"].get<std::string>().c_str(), c["transitions_found"].get<int>(),
                            c["exits"].dump().c_str(),
                            c["knockout"].get<bool>() ? "  knockout" : "");
            }
        } catch (const std::exception& e) {
            std::cerr << "feint-motion: " << e.what() << "\n";
            throw CLI::RuntimeError(1);
        }
    });
}

}  // namespace feint::app
