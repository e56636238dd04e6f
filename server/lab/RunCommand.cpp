#include "lab/RunCommand.h"

#include "lab/Calibration.h"
#include "lab/ExperimentRun.h"
#include "lab/ExperimentSpec.h"
#include "motion/MotionLibraryFile.h"
#include "world/ClipVolumes.h"
#include "world/Scene.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <utility>

#ifndef FEINT_SCENARIOS_DIR
#error "FEINT_SCENARIOS_DIR must name the scenarios folder"
#endif

namespace feint::lab {
namespace fs = std::filesystem;
namespace {

// The library, its volumes and every scene the experiments (and the calibration) need.
struct LoadedData {
    std::unique_ptr<motion::MotionLibrary> library;
    std::unique_ptr<motion::MotionGraph> graph;
    std::unique_ptr<world::ClipVolumes> volumes;
    std::unique_ptr<LabData> data;
};

std::unique_ptr<LoadedData> loadData(const std::string& scenarios,
                                     const std::vector<const ExperimentSpec*>& specs,
                                     const std::vector<std::string>& files,
                                     motion::MotionGraphKind graph_kind) {
    auto d = std::make_unique<LoadedData>();
    d->library = std::make_unique<motion::MotionLibrary>(
        motion::loadMotionLibrary(scenarios + "/motions/default.json"));
    motion::MotionGraphSettings graph_settings;
    graph_settings.kind = graph_kind;
    d->graph = std::make_unique<motion::MotionGraph>(*d->library, graph_settings);
    d->volumes = std::make_unique<world::ClipVolumes>(d->graph->pieces());
    d->data = std::make_unique<LabData>(LabData{*d->graph, *d->volumes, {}, {}});
    const auto need = [&](const std::string& name, const std::string& where) {
        if (d->data->scenes.count(name) != 0) {
            return;
        }
        const std::string path = scenarios + "/scenes/" + name + ".json";
        if (!fs::exists(path)) {
            throw ExperimentError(where + ": scene '" + name + "' not found (no " + name +
                                  ".json in the scenes folder)");
        }
        nlohmann::json doc = world::Scene::readDocument(path);
        d->data->scenes.emplace(name, world::Scene::parse(doc, path));
        d->data->scene_documents.emplace(name, std::move(doc));
    };
    need("maze", "calibration");
    need("open_field", "calibration");
    for (std::size_t i = 0; i < specs.size(); ++i) {
        for (std::size_t p = 0; p < specs[i]->points.size(); ++p) {
            const ExperimentPoint& point = specs[i]->points[p];
            need(point.scene, files[i] + ": field 'scene' of point " + std::to_string(p));
            const world::Scene& scene = d->data->scenes.at(point.scene);
            if (specs[i]->kind == ExperimentKind::Maze &&
                (scene.route(point.route) == nullptr || scene.goals().empty())) {
                throw ExperimentError(files[i] + ": field 'route': scene '" + point.scene +
                                      "' has no route '" + point.route + "' or no goal");
            }
        }
    }
    return d;
}

std::string scenariosFor(const RunArguments& args) {
    if (!args.scenarios_dir.empty()) {
        return args.scenarios_dir;
    }
    const fs::path parent = fs::absolute(args.files.front()).parent_path().parent_path();
    if (fs::exists(parent / "motions" / "default.json")) {
        return parent.string();
    }
    return FEINT_SCENARIOS_DIR;
}

}  // namespace

int runExperiments(const RunArguments& args, const std::string& command_line, std::ostream& out,
                   std::ostream& err) {
    try {
        std::vector<ExperimentSpec> specs;
        for (const std::string& f : args.files) {
            specs.push_back(ExperimentSpec::load(f));
        }
        std::vector<const ExperimentSpec*> pointers;
        for (const ExperimentSpec& s : specs) {
            pointers.push_back(&s);
        }
        const motion::MotionGraphKind graph_kind = motion::parseMotionGraphKind(args.motion_graph);
        const std::unique_ptr<LoadedData> data =
            loadData(scenariosFor(args), pointers, args.files, graph_kind);
        const std::string suffix = graph_kind == motion::MotionGraphKind::Thesis
                                       ? std::string()
                                       : std::string(".") + motion::motionGraphKindName(graph_kind);
        fs::create_directories(args.out_dir);
        RunOptions options;
        options.quick = args.quick;
        options.seed = args.seed;
        options.jobs = args.jobs;
        options.progress = args.quiet ? nullptr : &err;
        options.command = command_line;
        options.calibration = calibrate(*data->data);
        if (!args.quiet) {
            err << "calibration: " << std::fixed << std::setprecision(1)
                << options.calibration.expansions_per_ms << " expansions per ms (commands "
                << options.calibration.command_expansions_per_ms << ", dodging "
                << options.calibration.dodge_expansions_per_ms << ")\n";
        }
        for (const ExperimentSpec& spec : specs) {
            motion::MotionLog log;
            log.graph = data->data->graph.settings();
            log.pieces = static_cast<int>(data->data->graph.pieces().clips().size());
            options.motion_log = args.motion_logs ? &log : nullptr;
            options.record_dir = args.record_dir;
            const nlohmann::ordered_json result = runExperiment(spec, *data->data, options);
            if (args.motion_logs) {
                const fs::path log_path =
                    fs::path(args.out_dir) / (spec.name + suffix + ".motion.jsonl");
                std::ofstream log_out(log_path);
                motion::writeMotionLog(log_out, log);
                if (!log_out.flush()) {
                    throw std::runtime_error(log_path.string() + ": cannot be written");
                }
            }
            const fs::path json_path = fs::path(args.out_dir) / (spec.name + suffix + ".json");
            const fs::path csv_path = fs::path(args.out_dir) / (spec.name + suffix + ".csv");
            std::ofstream(json_path) << result.dump(2) << "\n";
            std::ofstream(csv_path) << resultCsv(result);
            if (!std::ofstream(json_path, std::ios::app) ||
                !std::ofstream(csv_path, std::ios::app)) {
                throw std::runtime_error(args.out_dir + ": cannot write the results");
            }
            out << spec.name << ": " << result["rows"].size() << " rows in " << std::fixed
                << std::setprecision(1) << result["elapsed_s"].get<double>() << " s -> "
                << json_path.string() << "\n";
        }
        return 0;
    } catch (const std::exception& e) {
        err << e.what() << "\n";
        return 1;
    }
}

int listExperiments(const std::string& dir, std::ostream& out, std::ostream& err) {
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (entry.path().extension() == ".json" && name.find(".schema.") == std::string::npos) {
            files.push_back(entry.path());
        }
    }
    if (ec) {
        err << dir << ": cannot be listed: " << ec.message() << "\n";
        return 1;
    }
    std::sort(files.begin(), files.end());
    int failures = 0;
    for (const fs::path& f : files) {
        try {
            const ExperimentSpec spec = ExperimentSpec::load(f.string());
            out << std::left << std::setw(10) << spec.name << " " << std::setw(15)
                << experimentKindName(spec.kind) << " " << std::setw(3) << spec.points.size()
                << " points  " << spec.title << "\n";
        } catch (const std::exception& e) {
            err << e.what() << "\n";
            ++failures;
        }
    }
    return failures == 0 ? 0 : 1;
}

int runCalibrate(const std::string& scenarios_dir, std::ostream& out, std::ostream& err) {
    try {
        const std::unique_ptr<LoadedData> data =
            loadData(scenarios_dir, {}, {}, motion::MotionGraphKind::Thesis);
        const Calibration c = calibrate(*data->data);
        out << c.toJson().dump(2) << "\n";
        return 0;
    } catch (const std::exception& e) {
        err << e.what() << "\n";
        return 1;
    }
}

void addExperimentCommands(CLI::App& app) {
    auto args = std::make_shared<RunArguments>();
    auto line = std::make_shared<std::string>();
    CLI::App* run = app.add_subcommand(
        "run", "Run experiments headless and write OUT/NAME.csv and OUT/NAME.json");
    run->add_option("files", args->files, "Experiment files (scenarios/experiments/NAME.json)")
        ->required()
        ->check(CLI::ExistingFile);
    run->add_option("--out", args->out_dir, "Folder for NAME.csv and NAME.json")->required();
    run->add_flag("--quick", args->quick, "CI-sized samples (seconds per experiment)");
    run->add_option("--seed", args->seed, "Seed (default: the file's); repeat r uses seed*1000+r");
    run->add_option("--jobs", args->jobs,
                    "Threads for independent runs (results do not depend on it)")
        ->check(CLI::Range(1, 256));
    run->add_option("--scenarios", args->scenarios_dir,
                    "Scenarios folder (default: the experiment folder's parent)");
    run->add_flag("--quiet", args->quiet, "No progress lines on stderr");
    run->add_option("--motion-graph", args->motion_graph,
                    "Motion graph: thesis (clips left at their ends; NAME.json), exits "
                    "(transitions inside clips; NAME.exits.json) or warps (the thesis' with "
                    "bounded warps; NAME.warps.json)")
        ->capture_default_str()
        ->check(CLI::IsMember({"thesis", "exits", "warps"}));
    run->add_flag("--motion-logs", args->motion_logs,
                  "Also write NAME.motion.jsonl: what each point's first repeat played");
    run->add_option(
        "--record", args->record_dir,
        "Also write each point's first repeat as a run the server plays again: "
        "DIR/NAME_pK.json (a room) and DIR/NAME_pK.recording (feint-server --replay "
        "checks it, --watch shows it in the browser); every kind, not a wall-clock budget");
    run->callback([args]() {
        std::string command = "feint-lab run";
        for (const std::string& f : args->files) {
            command += " scenarios/experiments/" + fs::path(f).filename().string();
        }
        if (args->quick) {
            command += " --quick";
        }
        if (args->seed) {
            command += " --seed " + std::to_string(*args->seed);
        }
        command += " --jobs " + std::to_string(args->jobs);
        if (args->motion_graph != "thesis") {
            command += " --motion-graph " + args->motion_graph;
        }
        const int code = runExperiments(*args, command, std::cout, std::cerr);
        if (code != 0) {
            throw CLI::RuntimeError(code);
        }
    });

    auto list_dir =
        std::make_shared<std::string>(std::string(FEINT_SCENARIOS_DIR) + "/experiments");
    CLI::App* list = app.add_subcommand("list", "Name the experiments (one line each)");
    list->add_option("dir", *list_dir, "Experiments folder")->check(CLI::ExistingDirectory);
    list->callback([list_dir]() {
        const int code = listExperiments(*list_dir, std::cout, std::cerr);
        if (code != 0) {
            throw CLI::RuntimeError(code);
        }
    });

    auto scen = std::make_shared<std::string>(FEINT_SCENARIOS_DIR);
    CLI::App* cal = app.add_subcommand(
        "calibrate", "Measure the planner's node expansions per millisecond on this machine");
    cal->add_option("--scenarios", *scen, "Scenarios folder")->check(CLI::ExistingDirectory);
    cal->callback([scen]() {
        const int code = runCalibrate(*scen, std::cout, std::cerr);
        if (code != 0) {
            throw CLI::RuntimeError(code);
        }
    });
    (void)line;
}

}  // namespace feint::lab
