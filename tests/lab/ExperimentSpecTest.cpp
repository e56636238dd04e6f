#include "lab/ExperimentSpec.h"
#include "lab/RunCommand.h"
#include "lab/RunRecord.h"
#include "lab/Statistics.h"
#include "sim/RoomScenario.h"

#include "LabRunFixture.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using Catch::Matchers::Contains;
using feint::lab::ExperimentError;
using feint::lab::ExperimentSpec;

namespace {

nlohmann::ordered_json shipped(const std::string& name) {
    std::ifstream in(feint::test::experimentFile(name));
    return nlohmann::ordered_json::parse(in);
}

std::string errorOf(const nlohmann::ordered_json& doc) {
    try {
        ExperimentSpec::parse(doc, "bad.json");
    } catch (const ExperimentError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("Experiment files: every shipped one loads, points are the sweep's product") {
    const std::vector<std::string> names = {"scenes",
                                            "fig6_15",
                                            "fig6_21",
                                            "fig6_25a",
                                            "fig6_25b",
                                            "fig6_25c",
                                            "fig6_25d",
                                            "fig6_26",
                                            "fig6_27a",
                                            "fig6_27b",
                                            "fig6_21_scarce_leaves",
                                            "fig6_21_scarce_common",
                                            "fig6_26_scarce_leaves",
                                            "fig6_26_scarce_common",
                                            "fig6_25d_ties",
                                            "fig6_25d_sky",
                                            "crossing",
                                            "crossing_fire"};
    for (const std::string& name : names) {
        INFO(name);
        const ExperimentSpec spec = ExperimentSpec::load(feint::test::experimentFile(name));
        CHECK(spec.name == name);
        std::size_t product = 1;
        for (const auto& axis : spec.sweep) {
            product *= axis.values.size();
        }
        CHECK(spec.points.size() == product);
    }
    const ExperimentSpec s = ExperimentSpec::load(feint::test::experimentFile("fig6_26"));
    REQUIRE(s.points.size() == 16);
    CHECK(s.points[0].swept.dump() == R"({"strategy":"goal_depth","speed_mps":10})");
    CHECK(s.points[5].swept.dump() == R"({"strategy":"goal_only","speed_mps":20})");
    CHECK(s.points[5].speed_mps == 20.0);
    CHECK(s.points[5].max_alive == 15);  // from base
}

TEST_CASE("Experiment files: the crossing's groups and avoidance are parameters, checked") {
    const ExperimentSpec c = ExperimentSpec::parse(shipped("crossing"), "crossing.json");
    REQUIRE(c.points.size() == 6);
    // avoidance sets the planner's two settings together.
    CHECK(c.points[0].planner["avoid_avatars"] == false);
    CHECK(c.points[2].planner["avoid_avatars"] == true);
    CHECK(c.points[2].planner["avoid_avatars_reserve"] == false);
    CHECK(c.points[4].planner["avoid_avatars_reserve"] == true);
    CHECK(c.points[5].spacing_m == 2.5);
    CHECK(c.points[5].group_size == 20);
    CHECK_FALSE(feint::lab::unrecordable(c).has_value());  // a room holds crossing groups
    nlohmann::ordered_json doc = shipped("crossing");
    doc["sweep"][0]["values"][1] = "sometimes";
    CHECK_THAT(errorOf(doc), Contains("sweep[0].values[1]") && Contains("priorities"));
    doc = shipped("crossing");
    doc["base"]["group_size"] = 0;
    CHECK_THAT(errorOf(doc), Contains("base.group_size") && Contains("[1, 500]"));
    doc = shipped("crossing");
    doc["sweep"][1]["values"][0] = 0.1;
    CHECK_THAT(errorOf(doc), Contains("sweep[1].values[0]") && Contains("spacing_m"));
}

TEST_CASE("Experiment files: errors name the file and the field") {
    nlohmann::ordered_json doc = shipped("fig6_25b");
    doc["sweep"][0]["values"][2] = -4;
    CHECK_THAT(errorOf(doc),
               Contains("bad.json") && Contains("sweep[0].values[2]") && Contains("speed_mps"));
    doc = shipped("fig6_25b");
    doc["base"]["warp"] = 9;
    CHECK_THAT(errorOf(doc), Contains("experiment schema") && Contains("warp"));
    doc = shipped("fig6_26");
    doc["sweep"][0]["values"][1] = "sideways";
    CHECK_THAT(errorOf(doc), Contains("sweep[0].values[1]") && Contains("goal_depth"));
    doc = shipped("fig6_26");
    doc["sweep"][1]["param"] = "strategy";
    CHECK_THAT(errorOf(doc), Contains("sweep[1].param") && Contains("twice"));
    doc = shipped("fig6_26");
    doc["sweep"][1]["param"] = "colour";
    CHECK_THAT(errorOf(doc), Contains("sweep[1].values[0]") && Contains("unknown parameter"));
    doc = shipped("scenes");
    doc["sweep"][0]["param"] = "ms_per_frame";
    doc["sweep"][0]["values"] = {5, 10};
    CHECK_THAT(errorOf(doc), Contains("base.scene"));
    // Planner settings: validated by the planner's own reader, the bad field named.
    doc = shipped("fig6_15");
    doc["base"]["planner"]["horizon_s"] = -1;
    CHECK_THAT(errorOf(doc), Contains("base.planner") && Contains("horizon_s"));
    doc = shipped("fig6_15");
    doc["base"]["planner"]["horizn_s"] = 0;
    CHECK_THAT(errorOf(doc), Contains("base.planner") && Contains("horizn_s"));
    doc = shipped("fig6_15");
    doc["base"]["planner"]["dodge_strategy"] = "goal_only";
    CHECK_THAT(errorOf(doc), Contains("dodge_strategy") && Contains("parameter of its own"));
}

TEST_CASE("Experiment files: planner settings reach every point") {
    const ExperimentSpec spec = ExperimentSpec::parse(shipped("fig6_15"), "fig6_15.json");
    REQUIRE(spec.points.size() == 15);
    for (const auto& p : spec.points) {
        const auto s = feint::planner::plannerSettingsFromJson(p.planner);
        CHECK(s.horizon_s == 0.0f);
        CHECK(s.command_horizon_s == 0.0f);
        CHECK(s.node_capacity == 262144);
    }
}

TEST_CASE("Experiment files: a sweep varies one planner setting, a budget in expansions a second") {
    const ExperimentSpec spec =
        ExperimentSpec::parse(shipped("fig6_26_scarce_leaves"), "fig6_26_scarce_leaves.json");
    REQUIRE(spec.points.size() == 28);
    for (const auto& p : spec.points) {
        // base's planner.common_horizon merged into the point's planner settings
        CHECK_FALSE(feint::planner::plannerSettingsFromJson(p.planner).common_horizon);
        REQUIRE(p.nodes_per_s.has_value());
    }
    CHECK(*spec.points[3].nodes_per_s == 6.0);
    CHECK(spec.points[3].swept.dump() == R"({"strategy":"goal_depth","nodes_per_s":6})");

    const ExperimentSpec ties = ExperimentSpec::parse(shipped("fig6_25d_ties"), "ties.json");
    REQUIRE(ties.points.size() == 10);
    CHECK(feint::planner::plannerSettingsFromJson(ties.points[0].planner)
              .prefer_short_clips_when_dodging);
    CHECK_FALSE(feint::planner::plannerSettingsFromJson(ties.points[5].planner)
                    .prefer_short_clips_when_dodging);

    nlohmann::ordered_json doc = shipped("fig6_25d_ties");
    doc["sweep"][0]["values"][1] = 3;
    CHECK_THAT(errorOf(doc),
               Contains("sweep[0].values[1]") && Contains("prefer_short_clips_when_dodging"));
    doc = shipped("fig6_25d_ties");
    doc["sweep"][0]["param"] = "planner.no_such_setting";
    CHECK_THAT(errorOf(doc), Contains("sweep[0].values[0]") && Contains("no_such_setting"));
    doc = shipped("fig6_25d_ties");
    doc["sweep"][0]["param"] = "planner.dodge_strategy";
    doc["sweep"][0]["values"] = {"goal_only"};
    CHECK_THAT(errorOf(doc), Contains("parameter of its own"));
    doc = shipped("fig6_26_scarce_leaves");
    doc["sweep"][1]["values"][0] = 0;
    CHECK_THAT(errorOf(doc), Contains("sweep[1].values[0]") && Contains("expansions a second"));
    doc = shipped("fig6_26_scarce_leaves");
    doc["base"]["planner.common_horizon"] = nlohmann::ordered_json::array({true});
    CHECK_THAT(errorOf(doc), Contains("planner.common_horizon"));
}

TEST_CASE("Experiment files: broken JSON is named by line, nothing runs half") {
    const auto dir = std::filesystem::temp_directory_path() / "feint-lab-spec";
    std::filesystem::create_directories(dir);
    const std::string junk = (dir / "junk.json").string();
    std::ofstream(junk) << "{\n  \"format\": \"feint-experiment\",\n  oops\n}";
    CHECK_THROWS_WITH(ExperimentSpec::load(junk), Contains("junk.json") && Contains("line 3"));
    // run: one bad file among good ones, no result is written.
    feint::lab::RunArguments args;
    args.files = {feint::test::experimentFile("scenes"), junk};
    args.out_dir = (dir / "out").string();
    args.quick = true;
    args.quiet = true;
    std::filesystem::remove_all(args.out_dir);
    std::ostringstream out;
    std::ostringstream err;
    CHECK(feint::lab::runExperiments(args, "test", out, err) == 1);
    CHECK_THAT(err.str(), Contains("line 3"));
    CHECK_FALSE(std::filesystem::exists(dir / "out" / "scenes.json"));
}

TEST_CASE("Budgets: X ms per thesis frame (86 FPS) is the same share of a 60 Hz tick") {
    feint::lab::BudgetSpec b;
    b.nodes_per_ms = 75.0;
    CHECK(b.msPerTick(10.0) == Approx(10.0 * 86.0 / 60.0));
    CHECK(b.nodesPerTick(10.0) == 1075);
    CHECK(b.nodesPerTick(0.0001) == 1);  // never zero
}

TEST_CASE("Statistics: Wilson interval and sample means") {
    const feint::lab::Estimate p = feint::lab::proportion(20, 100);
    CHECK(p.mean == Approx(0.2));
    CHECK(p.lo == Approx(0.1333).margin(1e-3));  // textbook Wilson 95% for 20/100
    CHECK(p.hi == Approx(0.2888).margin(1e-3));
    const feint::lab::Estimate zero = feint::lab::proportion(0, 50);
    CHECK(zero.lo == 0.0);
    CHECK(zero.hi > 0.05);
    feint::lab::SampleSums s;
    for (const double x : {2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0}) {
        s.add(x);
    }
    const feint::lab::Estimate e = s.estimate();
    CHECK(e.mean == Approx(5.0));
    CHECK(e.sd == Approx(2.13809).epsilon(1e-4));
    CHECK(e.hi - e.mean == Approx(1.959964 * 2.13809 / std::sqrt(8.0)).epsilon(1e-4));
}

TEST_CASE("Run records: the room re-runs the point as the lab set it up") {
    const ExperimentSpec spec = ExperimentSpec::parse(shipped("fig6_25d"), "fig6_25d.json");
    const feint::lab::RunRecord r = feint::lab::runRecord(spec, 1, 1000);
    CHECK(r.room == "fig6_25d_p1");
    const feint::sim::RoomScenario room = feint::sim::RoomScenario::parse(
        nlohmann::json::parse(r.scenario.dump()), "fig6_25d_p1.json");
    CHECK(room.name == "fig6_25d_p1");
    CHECK(room.scene == "open_field");
    CHECK(room.avatar_count == 1);
    CHECK(room.simulation.world.initial_health == 100000.0);
    CHECK(room.launcher_enabled);
    CHECK(room.launcher_seed == 1000u);
    CHECK(room.launcher.dist_m == 10.0);
    CHECK(room.launcher.max_alive == 20);
    CHECK(room.simulation.budget.nodes_per_tick == spec.budget.nodesPerTick(12.5));
    CHECK_FALSE(room.simulation.budget.adaptive);
    CHECK_FALSE(room.avatar_command.has_value());

    const ExperimentSpec scenes = ExperimentSpec::parse(shipped("scenes"), "scenes.json");
    const feint::sim::RoomScenario desk = feint::sim::RoomScenario::parse(
        nlohmann::json::parse(feint::lab::runRecord(scenes, 3, 1000).scenario.dump()), "d");
    CHECK(desk.scene == "office_desk");
    CHECK(desk.avatar_command == feint::world::Command::Forward);
    CHECK_FALSE(desk.launcher_enabled);

    // A budget in expansions a second stays one.
    const ExperimentSpec scarce =
        ExperimentSpec::parse(shipped("fig6_26_scarce_leaves"), "scarce.json");
    const feint::sim::RoomScenario s = feint::sim::RoomScenario::parse(
        nlohmann::json::parse(feint::lab::runRecord(scarce, 3, 1000).scenario.dump()), "s");
    CHECK(s.simulation.budget.nodes_per_second == 6.0);
    CHECK_FALSE(s.simulation.planner.common_horizon);

    // The lab's scripted agents go with the room: the shooter with the run's seed, the route.
    const ExperimentSpec shooter = ExperimentSpec::parse(shipped("fig6_21"), "fig6_21.json");
    const feint::sim::RoomScenario fire = feint::sim::RoomScenario::parse(
        nlohmann::json::parse(feint::lab::runRecord(shooter, 9, 1000).scenario.dump()), "f");
    REQUIRE(fire.script_shooter.has_value());
    CHECK(fire.script_shooter->distance_m == 10.0);
    CHECK(fire.script_shooter->speed_mps == 25.0);
    CHECK(fire.script_shooter->seed == 1000u);
    CHECK_FALSE(fire.launcher_enabled);
    const ExperimentSpec maze = ExperimentSpec::parse(shipped("fig6_15"), "fig6_15.json");
    const feint::sim::RoomScenario route = feint::sim::RoomScenario::parse(
        nlohmann::json::parse(feint::lab::runRecord(maze, 4, 1000).scenario.dump()), "m");
    CHECK(route.script_route == std::string("fixed"));
    CHECK(route.simulation.planner.command_strategy == feint::planner::Strategy::GoalOnly);

    // Every kind records: the probe and scene variants go with the room too.
    const ExperimentSpec probe = ExperimentSpec::parse(shipped("response"), "response.json");
    const feint::sim::RoomScenario steer = feint::sim::RoomScenario::parse(
        nlohmann::json::parse(feint::lab::runRecord(probe, 0, 1000).scenario.dump()), "r");
    CHECK(steer.script_probe_seed == 1000u);
    const ExperimentSpec variants =
        ExperimentSpec::parse(shipped("scene_variants"), "scene_variants.json");
    const feint::sim::RoomScenario varied = feint::sim::RoomScenario::parse(
        nlohmann::json::parse(feint::lab::runRecord(variants, 2, 1000).scenario.dump()), "v");
    CHECK(varied.scene == "narrow_gap");
    CHECK(varied.scene_variant == 1000u);
    for (const ExperimentSpec* each : {&spec, &shooter, &maze, &probe, &variants}) {
        CHECK(feint::lab::unrecordable(*each) == std::nullopt);
    }
    nlohmann::ordered_json doc = shipped("fig6_25d");
    doc["budget"]["mode"] = "wall_clock";
    CHECK(feint::lab::unrecordable(ExperimentSpec::parse(doc, "w")).has_value());
}
