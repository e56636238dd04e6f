#include "lab/ExperimentRun.h"

#include "lab/Progress.h"
#include "lab/RunRecord.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

namespace feint::lab {
namespace {

double round6(double v) {
    return std::round(v * 1e6) / 1e6;
}

/// Quantiles of response times given in seconds, in milliseconds.
nlohmann::ordered_json quantilesJson(const std::vector<double>& seconds) {
    nlohmann::ordered_json j;
    j["p50"] = round6(1000.0 * nearestRank(seconds, 0.5));
    j["p90"] = round6(1000.0 * nearestRank(seconds, 0.9));
    j["p99"] = round6(1000.0 * nearestRank(seconds, 0.99));
    j["max"] = round6(1000.0 * nearestRank(seconds, 1.0));
    j["n"] = static_cast<std::int64_t>(seconds.size());
    return j;
}

nlohmann::ordered_json estimateJson(const Estimate& e, bool with_sd = true) {
    nlohmann::ordered_json j;
    j["mean"] = round6(e.mean);
    if (with_sd) {
        j["sd"] = round6(e.sd);
    }
    j["ci95"] = {round6(e.lo), round6(e.hi)};
    j["n"] = e.n;
    return j;
}

/// How often each clip started, most used first, as "ID NAME": count.
nlohmann::ordered_json clipsUsedJson(const RunTally& t, const LabData& data) {
    nlohmann::ordered_json clips = nlohmann::ordered_json::object();
    std::vector<std::pair<int, std::int64_t>> used(t.clips_used.begin(), t.clips_used.end());
    std::stable_sort(used.begin(), used.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    for (const auto& [clip, n] : used) {
        const std::string name =
            data.graph.source().hasClip(clip) ? data.graph.source().clip(clip).name : "?";
        clips[std::to_string(clip) + " " + name] = n;
    }
    return clips;
}

// The first repeat of every point as a run a room plays again (RunRecord), unless the
// experiment's runs cannot be (said on the progress stream).
void writeRecords(const ExperimentSpec& spec, const LabData& data, const RunOptions& options,
                  std::uint32_t seed, const std::vector<RunTally>& tallies, std::size_t repeats) {
    if (const std::optional<std::string> no = unrecordable(spec)) {
        if (options.progress != nullptr) {
            *options.progress << spec.name << ": not recorded: " << *no << "\n";
        }
        return;
    }
    for (std::size_t p = 0; p < spec.points.size(); ++p) {
        writeRunRecord(options.record_dir, runRecord(spec, p, seed), tallies[p * repeats],
                       data.graph.settings().kind, spec.budget.tick_hz);
    }
}

nlohmann::ordered_json rowFor(const ExperimentSpec& spec, const ExperimentPoint& p,
                              std::size_t index, const RunTally& t, const LabData& data) {
    nlohmann::ordered_json row = p.swept;
    if (p.nodes_per_s) {
        row["nodes_per_second"] = *p.nodes_per_s;
    } else if (spec.budget.wall_clock) {
        row["wall_clock_ms_per_tick"] = round6(spec.budget.msPerTick(p.ms_per_frame));
    } else {
        row["nodes_per_tick"] = spec.budget.nodesPerTick(p.ms_per_frame);
    }
    switch (spec.kind) {
        case ExperimentKind::Scenes: {
            row["scene_index"] = static_cast<std::int64_t>(index + 1);
            row["passed"] = t.passed == t.runs;
            if (p.vary_scene) {
                row["runs"] = t.runs;
                row["passed_runs"] = t.passed;
                row["pass_rate"] = estimateJson(proportion(t.passed, t.runs));
            }
            row["collisions"] = t.collision_ticks;
            row["beyond_m"] = estimateJson(t.beyond_m.estimate(), false);
            row["time_s"] = round6(t.sim_s);
            if (data.graph.settings().kind == motion::MotionGraphKind::Warps) {
                row["warped_clips"] = t.warped_clips;
            }
            row["clips_used"] = clipsUsedJson(t, data);
            break;
        }
        case ExperimentKind::Maze:
            row["remaining_nodes"] = estimateJson(t.remaining.estimate());
            row["runs"] = t.runs;
            row["reached_goal"] = t.passed;
            row["collisions"] = t.collision_ticks;
            row["time_s"] = round6(t.sim_s / std::max<std::int64_t>(1, t.runs));
            break;
        case ExperimentKind::RandomRockets:
        case ExperimentKind::Shooter: {
            nlohmann::ordered_json hit = estimateJson(proportion(t.hits, t.ended()));
            hit["hits"] = t.hits;
            row["hit_rate"] = hit;
            row["rockets_launched"] = t.launched;
            row["rockets_dodged"] = t.expired;
            row["rockets_on_obstacles"] = t.exploded;
            if (spec.kind == ExperimentKind::Shooter) {
                row["blocked_shots"] = t.blocked_shots;
            }
            row["remaining_nodes_mean"] = round6(t.remaining.estimate().mean);
            row["runs"] = t.runs;
            row["simulated_s"] = round6(t.sim_s);
            break;
        }
        case ExperimentKind::Crossing: {
            const double minutes = t.avatar_s / 60.0;
            row["overlap_ticks"] = t.overlap_ticks;
            row["overlaps_per_avatar_minute"] =
                round6(minutes > 0.0 ? static_cast<double>(t.overlap_ticks) / minutes : 0.0);
            row["crossings"] = t.crossings;
            row["crossings_per_avatar_minute"] =
                round6(minutes > 0.0 ? static_cast<double>(t.crossings) / minutes : 0.0);
            nlohmann::ordered_json hit = estimateJson(proportion(t.hits, t.ended()));
            hit["hits"] = t.hits;
            row["hit_rate"] = hit;
            row["rockets_launched"] = t.launched;
            row["runs"] = t.runs;
            row["simulated_s"] = round6(t.sim_s);
            break;
        }
        case ExperimentKind::Response: {
            std::vector<double> all = t.reversal_s;
            all.insert(all.end(), t.turn_s.begin(), t.turn_s.end());
            row["response_p50_ms"] = round6(1000.0 * nearestRank(all, 0.5));
            row["response_p99_ms"] = round6(1000.0 * nearestRank(all, 0.99));
            row["reversal_ms"] = quantilesJson(t.reversal_s);
            row["turn_ms"] = quantilesJson(t.turn_s);
            row["clips_used"] = clipsUsedJson(t, data);
            row["runs"] = t.runs;
            row["simulated_s"] = round6(t.sim_s);
            break;
        }
    }
    row["expansions_per_tick"] =
        round6(t.sim_s > 0.0 ? t.expansions / (t.sim_s * spec.budget.tick_hz) : 0.0);
    return row;
}

std::string defaultMetric(ExperimentKind kind) {
    switch (kind) {
        case ExperimentKind::Scenes:
            return "beyond_m";
        case ExperimentKind::Maze:
            return "remaining_nodes";
        case ExperimentKind::Response:
            return "response_p50_ms";
        case ExperimentKind::Crossing:
            return "overlaps_per_avatar_minute";
        default:
            return "hit_rate";
    }
}

void flatten(const std::string& prefix, const nlohmann::ordered_json& v,
             nlohmann::ordered_json& out) {
    if (v.is_object()) {
        for (const auto& [k, x] : v.items()) {
            flatten(prefix.empty() ? k : prefix + "." + k, x, out);
        }
    } else if (v.is_array() && v.size() == 2 && prefix.size() >= 4 &&
               prefix.compare(prefix.size() - 4, 4, "ci95") == 0) {
        out[prefix + "_lo"] = v[0];
        out[prefix + "_hi"] = v[1];
    } else {
        out[prefix] = v;
    }
}

std::string csvCell(const nlohmann::ordered_json& v) {
    if (v.is_null()) {
        return "";
    }
    std::string s = v.is_string() ? v.get<std::string>() : v.dump();
    if (s.find_first_of(",\"\n") != std::string::npos) {
        std::string q = "\"";
        for (const char c : s) {
            q += c;
            if (c == '"') {
                q += '"';
            }
        }
        return q + "\"";
    }
    return s;
}

}  // namespace

nlohmann::ordered_json machineInfo() {
    nlohmann::ordered_json m;
    std::string cpu = "unknown";
    std::ifstream info("/proc/cpuinfo");
    for (std::string line; std::getline(info, line);) {
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos) {
                cpu = line.substr(colon + 2);
            }
            break;
        }
    }
    m["cpu"] = cpu;
    m["hardware_threads"] = std::thread::hardware_concurrency();
    m["compiler"] = std::string("g++ ") + __VERSION__;
    return m;
}

nlohmann::ordered_json runExperiment(const ExperimentSpec& spec, const LabData& data,
                                     const RunOptions& options) {
    const SampleSpec samples = options.quick ? spec.quick : spec.full;
    const std::uint32_t seed = options.seed.value_or(spec.seed);
    const std::size_t points = spec.points.size();
    const std::size_t repeats = static_cast<std::size_t>(samples.repeats);
    const std::size_t units = points * repeats;
    std::vector<RunTally> tallies(units);
    std::vector<std::atomic<int>> left(points);
    for (auto& l : left) {
        l = static_cast<int>(repeats);
    }
    Progress progress(options.progress, spec.name, static_cast<std::int64_t>(units),
                      static_cast<std::int64_t>(points));
    // The first repeat of each point keeps its committed motion when a log is asked for.
    std::vector<std::optional<world::MotionLogRecorder>> recorders(points);
    if (options.motion_log != nullptr) {
        for (std::size_t p = 0; p < points; ++p) {
            recorders[p].emplace(spec.name + "/p" + std::to_string(p));
        }
    }
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    const auto work = [&]() {
        while (true) {
            const std::size_t u = next.fetch_add(1);
            if (u >= units) {
                return;
            }
            const std::size_t point = u / repeats;
            const std::size_t repeat = u % repeats;
            try {
                // Common random numbers: repeat r has the same seed at every point, so points
                // differ by their parameters, not by their rockets' luck.
                tallies[u] =
                    runPoint(spec, spec.points[point], data,
                             seed * 1000U + static_cast<std::uint32_t>(repeat), samples.duration_s,
                             repeat == 0 && recorders[point] ? &*recorders[point] : nullptr);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(failure_mutex);
                if (!failure) {
                    failure = std::current_exception();
                }
                next = units;
                return;
            }
            progress.runDone(tallies[u].ended(), --left[point] == 0);
        }
    };
    const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(units)));
    std::vector<std::thread> threads;
    for (int i = 1; i < jobs; ++i) {
        threads.emplace_back(work);
    }
    work();
    for (std::thread& t : threads) {
        t.join();
    }
    if (failure) {
        std::rethrow_exception(failure);
    }
    if (options.motion_log != nullptr) {
        for (std::optional<world::MotionLogRecorder>& r : recorders) {
            r->moveInto(*options.motion_log);
        }
    }
    if (!options.record_dir.empty()) {
        writeRecords(spec, data, options, seed * 1000U, tallies, repeats);
    }

    nlohmann::ordered_json out;
    out["name"] = spec.name;
    out["title"] = spec.title;
    if (spec.chart.contains("note")) {
        out["note"] = spec.chart["note"];
    }
    out["x"] = spec.chart.value("x", spec.sweep.front().param);
    out["x_label"] = spec.chart.value("x_label", out["x"].get<std::string>());
    out["metric"] = spec.chart.value("metric", defaultMetric(spec.kind));
    if (spec.chart.contains("percent")) {
        out["percent"] = spec.chart["percent"];
    }
    if (spec.chart.contains("series")) {
        out["series"] = spec.chart["series"];
    }
    out["kind"] = experimentKindName(spec.kind);
    out["mode"] = options.quick ? "quick" : "full";
    out["seed"] = seed;
    out["samples"] = {{"duration_s", samples.duration_s}, {"repeats", samples.repeats}};
    out["budget"] = {
        {"mode", spec.budget.wall_clock ? "wall_clock" : "nodes"},
        {"nodes_per_ms", spec.budget.nodes_per_ms},
        {"thesis_fps", spec.budget.thesis_fps},
        {"tick_hz", spec.budget.tick_hz},
        {"mapping", spec.budget.wall_clock
                        ? "wall-clock ms per tick = ms_per_frame * thesis_fps / tick_hz"
                        : "nodes_per_tick = round(ms_per_frame * thesis_fps / tick_hz * "
                          "nodes_per_ms)"}};
    out["expansions_per_ms"] = round6(options.calibration.expansions_per_ms);
    out["calibration"] = options.calibration.toJson();
    out["machine"] = machineInfo();
    out["jobs"] = jobs;
    out["elapsed_s"] = round6(progress.elapsedSeconds());
    if (!options.command.empty()) {
        out["command"] = options.command;
    }
    out["motion_graph"] = motion::motionGraphKindName(data.graph.settings().kind);
    out["settings"] = spec.document;
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    RunTally all;
    for (std::size_t p = 0; p < points; ++p) {
        RunTally t;
        for (std::size_t r = 0; r < repeats; ++r) {
            t.merge(tallies[p * repeats + r]);
        }
        all.merge(t);
        rows.push_back(rowFor(spec, spec.points[p], p, t, data));
    }
    out["measured_expansions_per_ms"] =
        round6(all.plan_s > 0.0 ? all.expansions / (all.plan_s * 1000.0) : 0.0);
    out["rows"] = rows;
    out["thesis"] = spec.thesis;
    out["thesis_claims"] = spec.thesis_claims;
    return out;
}

std::string resultCsv(const nlohmann::ordered_json& result) {
    std::vector<nlohmann::ordered_json> flat;
    std::vector<std::string> columns;
    for (const auto& row : result["rows"]) {
        nlohmann::ordered_json f = nlohmann::ordered_json::object();
        flatten("", row, f);
        for (const auto& [k, v] : f.items()) {
            if (std::find(columns.begin(), columns.end(), k) == columns.end()) {
                columns.push_back(k);
            }
        }
        flat.push_back(std::move(f));
    }
    std::ostringstream out;
    for (std::size_t i = 0; i < columns.size(); ++i) {
        out << (i ? "," : "") << csvCell(columns[i]);
    }
    out << "\n";
    for (const auto& f : flat) {
        for (std::size_t i = 0; i < columns.size(); ++i) {
            out << (i ? "," : "") << (f.contains(columns[i]) ? csvCell(f[columns[i]]) : "");
        }
        out << "\n";
    }
    return out.str();
}

}  // namespace feint::lab
