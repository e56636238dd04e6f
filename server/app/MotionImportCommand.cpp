#include "app/MotionCommands.h"

#include "motion/BvhError.h"
#include "motion/BvhImporter.h"
#include "motion/BvhParser.h"
#include "motion/BvhSkeletonMap.h"
#include "motion/MotionLibraryFile.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

namespace feint::app {
namespace {

/// The flags of `feint-motion import-bvh`.
struct ImportBvhOptions {
    std::string file;                ///< the BVH file
    std::string map = "cmu-3dsmax";  ///< a map name or a map file
    std::string maps_dir =
        FEINT_SCENARIOS_DIR "/motions/bvh-maps";  ///< where map names are looked up
    std::string frames;                           ///< "A:B" or "A:" (source frames)
    std::string into;                             ///< the library to change
    int as = 0;                                   ///< the clip id to replace
    std::string out;                              ///< where to write (default: into)
    double fps = 30.0;                            ///< result rate without a library
    double units_to_metres = 0.0;                 ///< > 0: overrides the map's unit
    bool stretch = false;
    bool scale_to_figure = false;
    bool dry_run = false;
};

[[noreturn]] void fail(const std::string& message) {
    std::cerr << "feint-motion import-bvh: " << message << "\n";
    throw CLI::RuntimeError(1);
}

bool parseInt(const std::string& text, int& out) {
    const char* last = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), last, out);
    return !text.empty() && ec == std::errc() && ptr == last;
}

/// "A:B" (inclusive) or "A:" (from A) into the settings' range.
void parseFrames(const std::string& text, motion::BvhImportSettings& settings) {
    const std::size_t colon = text.find(':');
    if (colon == std::string::npos) {
        fail("--frames '" + text + "': expected A:B or A: (0-based source frames, inclusive)");
    }
    const std::string a = text.substr(0, colon);
    const std::string b = text.substr(colon + 1);
    if (!parseInt(a, settings.first_frame) || settings.first_frame < 0) {
        fail("--frames '" + text + "': first frame '" + a + "' is not a frame number");
    }
    if (!b.empty() && (!parseInt(b, settings.last_frame) || settings.last_frame < 0)) {
        fail("--frames '" + text + "': last frame '" + b + "' is not a frame number");
    }
}

std::string mapPath(const ImportBvhOptions& options) {
    const bool is_path =
        options.map.find('/') != std::string::npos ||
        (options.map.size() > 5 && options.map.compare(options.map.size() - 5, 5, ".json") == 0);
    return is_path ? options.map : options.maps_dir + "/" + options.map + ".json";
}

/// The library document's own "source" line, kept when the library is rewritten.
std::string librarySource(const std::string& path) {
    std::ifstream in(path);
    const nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
    if (doc.is_object() && doc.contains("source") && doc["source"].is_string()) {
        return doc["source"].get<std::string>();
    }
    return std::string();
}

void printSummary(const ImportBvhOptions& options, const motion::BvhFile& file,
                  const motion::BvhImport& result, double fps) {
    int joints = 0;
    for (const motion::BvhJoint& joint : file.joints) {
        joints += joint.end_site ? 0 : 1;
    }
    float low = 1e9f;
    float high = -1e9f;
    for (const motion::Pose& pose : result.frames) {
        low = std::min(low, pose.root.y);
        high = std::max(high, pose.root.y);
    }
    const motion::Pose& last = result.frames.back();
    std::cout << std::fixed << std::setprecision(3) << options.file << ": " << joints << " joints, "
              << file.channel_count << " channels, " << file.frame_count << " frames at "
              << std::setprecision(2) << 1.0 / file.frame_time_s << " fps (" << std::setprecision(3)
              << file.durationSeconds() << " s)\n"
              << "  source time " << result.first_time_s << " .. " << result.last_time_s
              << " s, played at " << result.speed << "x\n"
              << "  result: " << result.frames.size() << " frames at " << fps << " fps ("
              << (result.frames.size() - 1) / fps << " s), root scale " << std::setprecision(6)
              << result.root_scale << " m/unit\n"
              << std::setprecision(3) << "  travels " << std::hypot(last.root.x, last.root.z)
              << " m (forward " << last.root.z << " m, to the left " << last.root.x
              << " m); root height " << low << " .. " << high << " m\n";
}

void runImportBvh(const ImportBvhOptions& options) {
    if (options.into.empty() && !options.dry_run) {
        fail("give --into LIBRARY.json and --as ID, or --dry-run for a summary only");
    }
    if (!options.into.empty() && options.as == 0) {
        fail("--into needs --as ID (the clip whose frames are replaced)");
    }
    motion::BvhImportSettings settings;
    settings.stretch = options.stretch;
    settings.units_to_metres = options.units_to_metres;
    settings.scale_to_figure = options.scale_to_figure;
    settings.fps = options.fps;
    if (!options.frames.empty()) {
        parseFrames(options.frames, settings);
    }
    try {
        const motion::BvhSkeletonMap map = motion::loadBvhSkeletonMap(mapPath(options));
        const motion::BvhFile file = motion::loadBvh(options.file);
        std::unique_ptr<motion::MotionLibrary> library;
        if (!options.into.empty()) {
            library =
                std::make_unique<motion::MotionLibrary>(motion::loadMotionLibrary(options.into));
            if (!library->hasClip(options.as)) {
                fail(options.into + ": --as " + std::to_string(options.as) +
                     ": no such clip (the library holds 1.." +
                     std::to_string(library->clips().size()) + ")");
            }
            const motion::Clip& target = library->clip(options.as);
            if (target.inverse_of != 0) {
                fail(options.into + ": clip " + std::to_string(target.id) + " (" + target.name +
                     ") is the inverse of clip " + std::to_string(target.inverse_of) +
                     "; replace that one");
            }
            settings.fps = library->fps();
            settings.frame_count = library->clip(options.as).frameCount();
        } else if (options.stretch) {
            fail("--stretch needs a clip to fit (--into and --as)");
        }
        const motion::BvhImport result = motion::importBvh(file, map, settings, options.file);
        printSummary(options, file, result, settings.fps);
        if (!library) {
            return;
        }
        const motion::MotionLibrary replaced =
            motion::replaceClipFrames(*library, options.as, result.frames);
        const motion::Clip& clip = replaced.clip(options.as);
        const std::string out = options.out.empty() ? options.into : options.out;
        if (options.dry_run) {
            std::cout << "  would replace clip " << clip.id << " (" << clip.name << ") of "
                      << options.into << " and write " << out << " (dry run: nothing written)\n";
            return;
        }
        motion::saveMotionLibrary(replaced, librarySource(options.into), out);
        std::cout << "  replaced clip " << clip.id << " (" << clip.name << "), wrote " << out
                  << "\n";
    } catch (const motion::BvhError& e) {
        fail(e.what());
    } catch (const motion::MotionLibraryError& e) {
        fail(e.what());
    }
}

}  // namespace

void addImportBvhCommand(CLI::App& app) {
    auto options = std::make_shared<ImportBvhOptions>();
    CLI::App* cmd = app.add_subcommand(
        "import-bvh",
        "Import a Biovision BVH take: map its joints onto our 16 parts, convert to metres, "
        "resample, and replace the frames of one clip of a motion library (its name and "
        "successors kept; its inverse clips follow). Rotations are retargeted from the BVH "
        "joints' global orientations relative to each skeleton's rest pose; the root is the "
        "BVH root in metres (optionally scaled to our figure's legs).");
    cmd->add_option("file", options->file, "the BVH file")->required();
    cmd->add_option("--map", options->map,
                    "name map: a name looked up as <maps-dir>/<name>.json, or a .json file")
        ->capture_default_str();
    cmd->add_option("--maps-dir", options->maps_dir, "folder of the named maps")
        ->capture_default_str();
    cmd->add_option("--frames", options->frames,
                    "source frames A:B (0-based, inclusive) or A: (from A); default: all (with "
                    "--into: from frame 0). With "
                    "--into, A: takes exactly the clip's frame count from A at the library's "
                    "rate; A:B must hold that many (or use --stretch)");
    cmd->add_option("--into", options->into, "the motion library file whose clip is replaced");
    cmd->add_option("--as", options->as, "id of the clip whose frames are replaced")
        ->check(CLI::Range(1, 10000));
    cmd->add_option("--out", options->out, "where to write the library (default: --into)");
    cmd->add_flag("--stretch", options->stretch,
                  "time-warp the --frames range onto the clip's frame count");
    cmd->add_option("--fps", options->fps,
                    "frame rate of the result without --into (with --into: the library's)")
        ->check(CLI::Range(1.0, 240.0))
        ->capture_default_str();
    cmd->add_option("--units-to-metres", options->units_to_metres,
                    "metres per BVH unit, overriding the map's (1 for files in metres)")
        ->check(CLI::Range(1e-6, 1000.0));
    cmd->add_flag("--scale-to-figure", options->scale_to_figure,
                  "scale the root path by our thigh + shin length over the file's (default: "
                  "the file's unit only; the CMU pelvis height already matches ours)");
    cmd->add_flag("--dry-run", options->dry_run, "print the summary only; write nothing");
    cmd->callback([options]() { runImportBvh(*options); });
}

}  // namespace feint::app
