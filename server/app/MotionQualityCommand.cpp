// `feint-motion quality`: the motion's quality as the animation literature measures it, for
// every clip, every transition of the motion graph, and the motion logs of runs.
#include "app/MotionCommands.h"
#include "motion/MotionGraph.h"
#include "motion/MotionLibraryFile.h"
#include "motion/MotionLog.h"
#include "motion/MotionQuality.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace feint::app {
namespace {

double round4(double v) {
    return std::round(v * 10000.0) / 10000.0;
}

nlohmann::json measuresJson(const motion::QualityMeasures& m) {
    return {{"frames", m.frames},
            {"mann_skating_cm", round4(m.mann_skating_cm)},
            {"skating_ratio", round4(m.skating_ratio)},
            {"max_penetration_cm", round4(m.max_penetration_cm)},
            {"max_roughness_cm", round4(m.max_roughness_cm)},
            {"max_knee_hyperextension_deg", round4(m.max_knee_hyperextension_deg)},
            {"max_elbow_hyperextension_deg", round4(m.max_elbow_hyperextension_deg)}};
}

/// The worst of many measures (the largest of each), and how many there were.
struct Worst {
    int count = 0;
    motion::QualityMeasures m;

    void add(const motion::QualityMeasures& q) {
        ++count;
        m.frames += q.frames;
        m.steps += q.steps;
        m.mann_skating_cm = std::max(m.mann_skating_cm, q.mann_skating_cm);
        m.skating_ratio = std::max(m.skating_ratio, q.skating_ratio);
        m.max_penetration_cm = std::max(m.max_penetration_cm, q.max_penetration_cm);
        m.max_roughness_cm = std::max(m.max_roughness_cm, q.max_roughness_cm);
        m.max_knee_hyperextension_deg =
            std::max(m.max_knee_hyperextension_deg, q.max_knee_hyperextension_deg);
        m.max_elbow_hyperextension_deg =
            std::max(m.max_elbow_hyperextension_deg, q.max_elbow_hyperextension_deg);
    }
};

void printRow(const char* label, const motion::QualityMeasures& m) {
    std::printf("%-40s %7lld %8.4f %7.4f %7.2f %7.2f %6.1f %6.1f\n", label,
                static_cast<long long>(m.frames), m.mann_skating_cm, m.skating_ratio,
                m.max_penetration_cm, m.max_roughness_cm, m.max_knee_hyperextension_deg,
                m.max_elbow_hyperextension_deg);
}

}  // namespace

void addQualityCommand(CLI::App& app) {
    struct Options {
        std::string library = FEINT_SCENARIOS_DIR "/motions/default.json";
        std::string kind = "exits";
        std::vector<std::string> logs;
        bool json = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "quality",
        "Foot skating, ground penetration, blend roughness and hyperextension of every "
        "clip, every transition of the motion graph and the motion logs given");
    cmd->add_option("--library", options->library, "Motion library file")->capture_default_str();
    cmd->add_option("--graph", options->kind,
                    "thesis, exits or warps: whose clips and transitions are measured")
        ->capture_default_str()
        ->check(CLI::IsMember({"thesis", "exits", "warps"}));
    cmd->add_option("--log", options->logs,
                    "Motion log of a run (feint-lab run --motion-logs, feint-server --replay "
                    "--motion-log); repeatable")
        ->check(CLI::ExistingFile);
    cmd->add_flag("--json", options->json, "Print JSON instead of a table");
    cmd->callback([options]() {
        try {
            const motion::MotionLibrary source = motion::loadMotionLibrary(options->library);
            motion::MotionGraphSettings settings;
            settings.kind = motion::parseMotionGraphKind(options->kind);
            const motion::MotionGraph graph(source, settings);

            // Every clip played through, each its own sequence: the library's, then a warps
            // graph's variants (a warp must keep the feet planted; a variant's blends are
            // measured against the roughest of its source's clips).
            nlohmann::json clips = nlohmann::json::array();
            std::vector<std::pair<std::string, motion::QualityMeasures>> clip_rows;
            std::map<int, float> own_roughness;
            motion::QualityMeter all_clips(source.skeleton(), source.fps());
            const auto addClip = [&](const motion::MotionLibrary& lib, const motion::Clip& clip,
                                     int source_clip) {
                const motion::QualityMeasures q = motion::clipQuality(lib, clip.id);
                own_roughness[source_clip] =
                    std::max(own_roughness[source_clip], q.max_roughness_cm);
                nlohmann::json row = measuresJson(q);
                row["id"] = clip.id;
                row["name"] = clip.name;
                clips.push_back(row);
                clip_rows.emplace_back(std::to_string(clip.id) + " " + clip.name, q);
                all_clips.breakSequence();
                for (const motion::Pose& pose : clip.frames) {
                    all_clips.add(pose);
                }
            };
            for (const motion::Clip& clip : source.clips()) {
                addClip(source, clip, clip.id);
            }
            const motion::MotionLibrary& played = graph.pieces();
            for (const motion::Clip& clip : played.clips()) {
                const motion::PieceSource& from = graph.piece(clip.id);
                if (from.warp >= 0) {
                    addClip(played, clip, from.clip);
                }
            }
            const motion::QualityMeasures clips_total = all_clips.measures();
            float roughest_clip = 0.0f;
            for (const auto& [id, r] : own_roughness) {
                roughest_clip = std::max(roughest_clip, r);
            }

            // Every transition at every exit: around its blend, against its two clips' own.
            const motion::MotionLibrary& pieces = graph.pieces();
            std::set<std::tuple<int, int, int>> seen;  // (source clip, exit frame, next piece)
            nlohmann::json transitions = nlohmann::json::array();
            Worst all_blends;
            int rougher_than_clips = 0;
            int rougher_than_any_clip = 0;
            for (const motion::Clip& piece : pieces.clips()) {
                const motion::PieceSource& from = graph.piece(piece.id);
                for (int next : piece.next) {
                    if (graph.continues(piece.id, next) ||
                        !seen.insert({from.clip, from.exit_frame, next}).second) {
                        continue;
                    }
                    const motion::PieceSource& to = graph.piece(next);
                    const motion::QualityMeasures q = motion::blendQuality(pieces, piece.id, next);
                    const float bound = std::max(own_roughness[from.clip], own_roughness[to.clip]);
                    const bool rougher = q.max_roughness_cm > bound + 1e-4f;
                    rougher_than_clips += rougher ? 1 : 0;
                    rougher_than_any_clip += q.max_roughness_cm > roughest_clip + 1e-4f ? 1 : 0;
                    all_blends.add(q);
                    nlohmann::json row = measuresJson(q);
                    row["from"] = {from.clip, from.exit_frame};
                    row["to"] = {to.clip, to.first_frame};
                    row["clips_roughness_cm"] = round4(bound);
                    row["rougher_than_clips"] = rougher;
                    transitions.push_back(row);
                }
            }

            // The motion logs: what avatars played, run by run.
            nlohmann::json logs = nlohmann::json::array();
            std::vector<std::pair<std::string, motion::QualityMeasures>> log_rows;
            for (const std::string& file : options->logs) {
                std::ifstream in(file);
                if (!in) {
                    throw motion::MotionLogError(file + ": cannot be read");
                }
                const motion::MotionLog log = motion::readMotionLog(in, file);
                const motion::MotionGraph log_graph(source, log.graph);
                motion::checkMotionLog(log, log_graph.pieces(), file);
                std::map<std::string, std::unique_ptr<motion::QualityMeter>> runs;
                std::map<std::string, int> avatars;
                for (const motion::LoggedAvatar& a : log.avatars) {
                    auto& meter = runs[a.run];
                    if (!meter) {
                        meter =
                            std::make_unique<motion::QualityMeter>(source.skeleton(), source.fps());
                    }
                    meter->breakSequence();
                    motion::addSegmentFrames(*meter, log_graph.pieces(), a.segments);
                    ++avatars[a.run];
                }
                for (const auto& [run, meter] : runs) {
                    const motion::QualityMeasures q = meter->measures();
                    nlohmann::json row = measuresJson(q);
                    row["file"] = file;
                    row["run"] = run;
                    row["motion_graph"] = motion::motionGraphKindName(log.graph.kind);
                    row["avatars"] = avatars[run];
                    logs.push_back(row);
                    log_rows.emplace_back(run, q);
                }
            }

            const nlohmann::json doc = {{"library", options->library},
                                        {"graph", options->kind},
                                        {"fps", source.fps()},
                                        {"clips_total", measuresJson(clips_total)},
                                        {"roughest_clip_frame_cm", round4(roughest_clip)},
                                        {"clips", clips},
                                        {"transitions_total",
                                         {{"count", all_blends.count},
                                          {"worst", measuresJson(all_blends.m)},
                                          {"rougher_than_their_clips", rougher_than_clips},
                                          {"rougher_than_any_clip", rougher_than_any_clip}}},
                                        {"transitions", transitions},
                                        {"logs", logs}};
            if (options->json) {
                std::cout << doc.dump(2) << "\n";
                return;
            }
            std::printf("%-40s %7s %8s %7s %7s %7s %6s %6s\n", "", "frames", "mann_cm", "ratio",
                        "pen_cm", "rough", "knee", "elbow");
            for (const auto& [label, q] : clip_rows) {
                printRow(label.c_str(), q);
            }
            printRow("all clips", clips_total);
            const std::string blends = std::to_string(all_blends.count) + " transitions (worst)";
            printRow(blends.c_str(), all_blends.m);
            std::printf(
                "transitions rougher than their clips: %d; than the roughest clip frame "
                "(%.2f cm): %d\n",
                rougher_than_clips, roughest_clip, rougher_than_any_clip);
            for (const auto& [run, q] : log_rows) {
                printRow(("log " + run).c_str(), q);
            }
        } catch (const std::exception& e) {
            std::cerr << "feint-motion: " << e.what() << "\n";
            throw CLI::RuntimeError(1);
        }
    });
}

}  // namespace feint::app
