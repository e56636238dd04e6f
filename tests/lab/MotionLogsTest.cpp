// What the lab's avatars play, measured: `feint-lab run --motion-logs` on the scenes (D's crawl
// among them) and a dodging experiment, then `feint-motion quality --log` over the logs, both
// real programs. Node budgets make each run, and so each figure, the same every time.

#include "TestPaths.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

/// Runs the experiments with motion logs on a graph, and measures the logs.
nlohmann::json measuredLogs(const std::string& graph) {
    namespace fs = std::filesystem;
    const fs::path out = fs::temp_directory_path() / "feint-lab-motion-logs" / graph;
    fs::remove_all(out);
    const std::string experiments = std::string(FEINT_SCENARIOS_DIR) + "/experiments/";
    const std::string run = std::string("\"") + FEINT_BIN_DIR + "/feint-lab\" run \"" +
                            experiments + "scenes.json\" \"" + experiments +
                            "fig6_25d.json\" --quick --quiet --jobs 2 --motion-logs " +
                            "--motion-graph " + graph + " --out \"" + out.string() +
                            "\" > /dev/null";
    REQUIRE(std::system(run.c_str()) == 0);
    const std::string suffix = graph == "thesis" ? "" : "." + graph;
    const fs::path result = out / "quality.json";
    const std::string measure =
        std::string("\"") + FEINT_BIN_DIR + "/feint-motion\" quality " + "--json --graph " + graph +
        " --log \"" + (out / ("scenes" + suffix + ".motion.jsonl")).string() + "\" --log \"" +
        (out / ("fig6_25d" + suffix + ".motion.jsonl")).string() + "\" > \"" + result.string() +
        "\"";
    REQUIRE(std::system(measure.c_str()) == 0);
    std::ifstream in(result);
    return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("Motion logs: the lab's scenes and dodging runs measured, on both graphs") {
    for (const std::string graph : {"thesis", "exits"}) {
        const nlohmann::json q = measuredLogs(graph);
        const double roughest = q["roughest_clip_frame_cm"].get<double>();
        // Four scenes and five distances of Figure 6.25 D, one avatar each.
        REQUIRE(q["logs"].size() == 9);
        for (const nlohmann::json& run : q["logs"]) {
            INFO(graph << " " << run["run"].get<std::string>());
            CHECK(run["avatars"] == 1);
            CHECK(run["motion_graph"] == graph);
            CHECK(run["frames"].get<int>() > 200);
            // (Played frames are placed in the world: a hundredth of a millimetre of rounding.)
            CHECK(run["max_roughness_cm"].get<double>() <= roughest + 1e-3);
            CHECK(run["max_knee_hyperextension_deg"].get<double>() <= 5.0);
            CHECK(run["max_elbow_hyperextension_deg"].get<double>() <= 5.0);
            // Measured: 0.0001 (standing) to 0.24 (scene D's crawl) on the thesis' graph, 1.13
            // on the exits graph (scene B, its transitions found inside clips).
            CHECK(run["mann_skating_cm"].get<double>() <= 1.2);
            CHECK(run["skating_ratio"].get<double>() <= 0.6);
            // The thesis' 1 -> 3 (Stop to Walk into Walk forward 2) reaches 7.6 cm below the
            // ground; scene D plays it on the thesis' graph.
            CHECK(run["max_penetration_cm"].get<double>() <= 8.0);
            // Scenes A-C walk, turn and side-step only: on the thesis' graph they meet the
            // goals (measured: MANN 0.008 cm a frame, ratio 0, nothing below the ground).
            const std::string name = run["run"].get<std::string>();
            // So does every dodging run of Figure 6.25 D, hand springs and flips included
            // (measured: MANN at most 0.004, ratio 0; on the exits graph, whose transitions
            // found inside clips slide a little, up to 0.050 and 0.027).
            const bool dodging = name.rfind("fig6_25d/", 0) == 0;
            if (graph == "thesis" &&
                (dodging || name == "scenes/p0" || name == "scenes/p1" || name == "scenes/p2")) {
                CHECK(run["mann_skating_cm"].get<double>() <= 0.05);
                CHECK(run["skating_ratio"].get<double>() <= 0.02);
                CHECK(run["max_penetration_cm"].get<double>() <= 1.0);
            }
        }
    }
}
