#include "app/MotionCommands.h"

#include "motion/BvhError.h"
#include "motion/BvhImporter.h"
#include "motion/BvhParser.h"
#include "motion/BvhSkeletonMap.h"
#include "motion/MocapWalk.h"
#include "motion/MotionLibraryFile.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace feint::app {
namespace {

/// The flags of `feint-motion mocap-walk`.
struct MocapWalkOptions {
    std::vector<std::string> files;
    std::string map = FEINT_SCENARIOS_DIR "/motions/bvh-maps/cmu-3dsmax.json";
    std::string out;
    bool json = false;
    motion::MocapWalkSettings settings;
};

[[noreturn]] void fail(const std::string& message) {
    std::cerr << "feint-motion mocap-walk: " << message << "\n";
    throw CLI::RuntimeError(1);
}

nlohmann::json report(const motion::MocapWalk& walk, const std::vector<motion::MocapTake>& takes) {
    nlohmann::json clips = nlohmann::json::array();
    for (const motion::MocapCut& cut : walk.cuts) {
        const motion::Clip& clip = walk.library.clip(cut.clip);
        clips.push_back({{"id", clip.id},
                         {"name", clip.name},
                         {"kind", motion::mocapCutKindName(cut.kind)},
                         {"take", takes[static_cast<std::size_t>(cut.take)].name},
                         {"first", cut.first},
                         {"end", cut.end},
                         {"frames", clip.frameCount()},
                         {"next", clip.next}});
    }
    nlohmann::json links = nlohmann::json::array();
    for (const motion::MocapLink& l : walk.links) {
        links.push_back({{"from", l.from}, {"to", l.to}, {"joint_gap_m", l.joint_gap_m}});
    }
    return {{"clips", clips}, {"links", links}, {"floor_shift_cm", walk.floor_shift_cm}};
}

void runMocapWalk(const MocapWalkOptions& options) {
    std::vector<motion::MocapTake> takes;
    try {
        const motion::BvhSkeletonMap map = motion::loadBvhSkeletonMap(options.map);
        motion::BvhImportSettings import;
        import.fps = options.settings.fps;
        import.scale_to_figure = true;
        for (const std::string& path : options.files) {
            const motion::BvhFile file = motion::loadBvh(path);
            motion::BvhImport taken = motion::importBvh(file, map, import, path);
            takes.push_back({std::filesystem::path(path).stem().string(), std::move(taken.frames)});
        }
        const motion::MocapWalk walk = motion::buildMocapWalk(takes, options.settings);
        const std::string source = "feint-motion mocap-walk: cut at heel strikes from " +
                                   std::to_string(takes.size()) +
                                   " captured takes (CMU Graphics Lab, mocap.cs.cmu.edu)";
        if (!options.out.empty()) {
            motion::saveMotionLibrary(walk.library, source, options.out);
        }
        const nlohmann::json doc = report(walk, takes);
        if (options.json) {
            std::cout << doc.dump(2) << "\n";
            return;
        }
        for (const nlohmann::json& c : doc["clips"]) {
            std::printf("%3d %-40s %-5s %4d..%4d %3d frames  next %s\n", c["id"].get<int>(),
                        c["name"].get<std::string>().c_str(), c["kind"].get<std::string>().c_str(),
                        c["first"].get<int>(), c["end"].get<int>(), c["frames"].get<int>(),
                        c["next"].dump().c_str());
        }
        std::printf("%zu transitions between takes (pose distance <= %.2f m)", walk.links.size(),
                    static_cast<double>(options.settings.max_joint_gap_m));
        for (std::size_t t = 0; t < takes.size(); ++t) {
            std::printf("; %s lowered %d cm to the floor", takes[t].name.c_str(),
                        walk.floor_shift_cm[t]);
        }
        std::printf("\n");
        if (!options.out.empty()) {
            std::printf("wrote %s (%zu clips)\n", options.out.c_str(), walk.library.clips().size());
        }
    } catch (const motion::BvhError& e) {
        fail(e.what());
    } catch (const motion::MotionLibraryError& e) {
        fail(e.what());
    }
}

}  // namespace

void addMocapWalkCommand(CLI::App& app) {
    auto options = std::make_shared<MocapWalkOptions>();
    CLI::App* cmd = app.add_subcommand(
        "mocap-walk",
        "Build a walking library from captured takes that start standing, walk and stop: each "
        "cut at its heel strikes into standing, start, step and stop clips, joined across takes "
        "by the pose distance");
    cmd->add_option("files", options->files, "BVH takes")->required()->check(CLI::ExistingFile);
    cmd->add_option("--map", options->map, "Skeleton map file (BVH joints onto our 16 parts)")
        ->capture_default_str()
        ->check(CLI::ExistingFile);
    cmd->add_option("--out", options->out, "Library file to write (JSON)");
    cmd->add_option("--max-joint-gap", options->settings.max_joint_gap_m,
                    "Largest joint gap of a transition between takes (metres)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--contact", options->settings.contact_m,
                    "A foot is planted within this of the take's floor (metres)")
        ->capture_default_str()
        ->check(CLI::Range(0.001, 0.2));
    cmd->add_flag("--json", options->json, "Print the cuts and transitions as JSON");
    cmd->callback([options]() { runMocapWalk(*options); });
}

}  // namespace feint::app
