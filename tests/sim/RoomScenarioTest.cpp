// Room files (sim::RoomScenario): the budget fields, the lab's scripts and the crossing, read
// and checked.

#include "TestPaths.h"

#include "sim/RoomScenario.h"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

using namespace feint;

namespace {

// The shipped room, as a document to change.
nlohmann::json quietField() {
    std::ifstream in(FEINT_SCENARIOS_DIR "/rooms/quiet_field.json");
    REQUIRE(in);
    return nlohmann::json::parse(in);
}

// Parsing the document fails with an error that names the field.
void requireRefused(const nlohmann::json& doc, const std::string& field) {
    try {
        sim::RoomScenario::parse(doc, "room");
        FAIL("a bad '" << field << "' was accepted");
    } catch (const sim::RoomScenarioError& e) {
        CHECK(std::string(e.what()).find(field) != std::string::npos);
    }
}

}  // namespace

TEST_CASE("Room scenario: a budget in expansions per second is read, a negative one refused") {
    nlohmann::json doc = quietField();
    CHECK(sim::RoomScenario::parse(doc, "room").simulation.budget.nodes_per_second == 0.0);
    doc["budget"]["nodes_per_second"] = 12.5;
    CHECK(sim::RoomScenario::parse(doc, "room").simulation.budget.nodes_per_second == 12.5);
    doc["budget"]["nodes_per_second"] = -1;
    requireRefused(doc, "nodes_per_second");
}

TEST_CASE("Room scenario: the trees' node bound is read, a negative or fractional one refused") {
    nlohmann::json doc = quietField();
    CHECK(sim::RoomScenario::parse(doc, "room").simulation.budget.tree_nodes_total == 768 * 1024);
    doc["budget"]["tree_nodes_total"] = 524288;
    CHECK(sim::RoomScenario::parse(doc, "room").simulation.budget.tree_nodes_total == 524288);
    doc["budget"]["tree_nodes_total"] = -1;
    requireRefused(doc, "tree_nodes_total");
    doc["budget"]["tree_nodes_total"] = 1.5;
    requireRefused(doc, "tree_nodes_total");
}

TEST_CASE(
    "Room scenario: a client's interest is read, a radius under a metre or a fraction of "
    "an avatar refused") {
    nlohmann::json doc = quietField();
    const sim::RoomScenario plain = sim::RoomScenario::parse(doc, "room");
    CHECK(plain.stream.interest_m == 60.0);
    CHECK(plain.stream.interest_avatars == 256);
    CHECK(plain.stream.interest_bytes_per_s == 0.0);
    doc["stream"] = {
        {"interest_m", 25.5}, {"interest_avatars", 100}, {"interest_bytes_per_s", 4000}};
    const sim::RoomScenario r = sim::RoomScenario::parse(doc, "room");
    CHECK(r.stream.interest_m == 25.5);
    CHECK(r.stream.interest_avatars == 100);
    CHECK(r.stream.interest_bytes_per_s == 4000.0);
    doc["stream"]["interest_m"] = 0.5;
    requireRefused(doc, "interest_m");
    doc["stream"]["interest_m"] = 25.5;
    doc["stream"]["interest_avatars"] = 2.5;
    requireRefused(doc, "interest_avatars");
    doc["stream"].erase("interest_avatars");
    doc["stream"]["interest_bytes_per_s"] = -1;
    requireRefused(doc, "interest_bytes_per_s");
    doc["stream"].erase("interest_bytes_per_s");
    doc["stream"]["radius"] = 3;
    requireRefused(doc, "radius");
}

TEST_CASE("Room scenario: each avatar's launcher may have a cap of its own beside the room's") {
    nlohmann::json doc = quietField();
    doc["avatars"]["max"] = 2000;
    doc["launcher"] = {{"enabled", true}, {"max_alive", 100000}, {"max_alive_each", 2}};
    const sim::RoomScenario r = sim::RoomScenario::parse(doc, "room");
    CHECK(r.launcher.max_alive == 100000);
    CHECK(r.launcher.max_alive_each == 2);
    CHECK_FALSE(r.launcher.stagger);
    doc["launcher"]["stagger"] = true;
    CHECK(sim::RoomScenario::parse(doc, "room").launcher.stagger);
    // Slots for every avatar's two rockets, not for the room's cap: 4000 + the players'.
    CHECK(r.simulation.world.max_rockets == 4000 + 2000 + 1024);
    doc["launcher"]["max_alive_each"] = -1;
    requireRefused(doc, "max_alive_each");
}

TEST_CASE("Room scenario: a command the avatars keep and a launcher seed of its own") {
    // What a lab run needs of a room to be played again (feint-lab run --record).
    nlohmann::json doc = quietField();
    const sim::RoomScenario plain = sim::RoomScenario::parse(doc, "room");
    CHECK_FALSE(plain.avatar_command.has_value());
    CHECK_FALSE(plain.launcher_seed.has_value());
    doc["avatars"]["command"] = "forward";
    doc["launcher"] = {{"enabled", true}, {"seed", 1003}};
    const sim::RoomScenario r = sim::RoomScenario::parse(doc, "room");
    CHECK(r.avatar_command == world::Command::Forward);
    CHECK(r.launcher_seed == 1003u);
    doc["avatars"]["command"] = "sideways";
    requireRefused(doc, "command");
    doc["avatars"]["command"] = "back";
    doc["launcher"]["seed"] = -4;
    requireRefused(doc, "seed");
}

TEST_CASE("Room scenario: the lab's scripted shooter and route") {
    nlohmann::json doc = quietField();
    CHECK_FALSE(sim::RoomScenario::parse(doc, "room").script_shooter.has_value());
    doc["script"] = {{"shooter", {{"distance_m", 15}, {"speed_mps", 25}, {"seed", 7}}},
                     {"route", "fixed"}};
    const sim::RoomScenario r = sim::RoomScenario::parse(doc, "room");
    REQUIRE(r.script_shooter.has_value());
    CHECK(r.script_shooter->distance_m == 15.0);
    CHECK(r.script_shooter->reload_s == 0.5);  // the default
    CHECK(r.script_shooter->seed == 7u);
    CHECK(r.script_route == std::string("fixed"));
    doc["script"]["shooter"]["distance_m"] = 0;
    requireRefused(doc, "distance_m");
    doc["script"] = {{"route", "no route!"}};
    requireRefused(doc, "route");
}

TEST_CASE("Room scenario: the lab's crossing groups and each crossing avatar's launcher") {
    nlohmann::json doc = quietField();
    doc["avatars"].erase("count");
    CHECK_FALSE(sim::RoomScenario::parse(doc, "room").script_crossing.has_value());
    doc["script"] = {{"crossing", nlohmann::json::object()}};
    {
        // Every field has CrossingGroups' default.
        const sim::RoomScenario r = sim::RoomScenario::parse(doc, "room");
        REQUIRE(r.script_crossing.has_value());
        const sim::CrossingSettings defaults;
        CHECK(r.script_crossing->size == defaults.size);
        CHECK(r.script_crossing->abreast == defaults.abreast);
        CHECK(r.script_crossing->spacing_m == defaults.spacing_m);
        CHECK(r.script_crossing->gap_m == defaults.gap_m);
        CHECK_FALSE(r.script_crossing_rockets.has_value());
        CHECK(r.avatar_count == 0);
    }
    doc["script"]["crossing"] = {{"size", 700},
                                 {"abreast", 5},
                                 {"spacing_m", 2.5},
                                 {"gap_m", 8},
                                 {"rockets",
                                  {{"pitch_deg", nullptr},
                                   {"dist_m", 30},
                                   {"max_alive", 2},
                                   {"min_interval_s", 3},
                                   {"seed", 1000}}}};
    const sim::RoomScenario r = sim::RoomScenario::parse(doc, "room");
    CHECK(r.script_crossing->size == 700);
    CHECK(r.script_crossing->abreast == 5);
    CHECK(r.script_crossing->spacing_m == 2.5f);
    CHECK(r.script_crossing->gap_m == 8.0f);
    REQUIRE(r.script_crossing_rockets.has_value());
    CHECK_FALSE(r.script_crossing_rockets->pitch_deg.has_value());
    CHECK(r.script_crossing_rockets->max_alive == 2);
    CHECK(r.script_crossing_rockets->min_interval_s == 3.0);
    CHECK(r.script_crossing_rockets->seed == 1000u);
    // Slots for both groups (1400 avatars), and for each one's two rockets beside the players'.
    CHECK(r.simulation.world.max_avatars == 1400);
    CHECK(r.simulation.world.max_rockets == 7 + 1400 * 2 + 1400 + 1024);

    // Every field out of range is named.
    for (const auto& [field, bad] : std::vector<std::pair<std::string, nlohmann::json>>{
             {"size", 0}, {"abreast", 0}, {"spacing_m", 0}, {"gap_m", -1}, {"size", "many"}}) {
        INFO(field);
        nlohmann::json d = doc;
        d["script"]["crossing"][field] = bad;
        requireRefused(d, "/script/crossing/" + field);
    }
    for (const auto& [field, bad] : std::vector<std::pair<std::string, nlohmann::json>>{
             {"dist_m", 0}, {"max_alive", 0}, {"min_interval_s", 0}, {"seed", -1}, {"aim", 1}}) {
        INFO(field);
        nlohmann::json d = doc;
        d["script"]["crossing"]["rockets"][field] = bad;
        requireRefused(d, "rockets");
    }
    {
        nlohmann::json d = doc;
        d["script"]["crossing"]["rows"] = 3;
        requireRefused(d, "rows");
    }
}

TEST_CASE("Room scenario: a crossing room has no avatars, launcher or steering of others") {
    nlohmann::json doc = quietField();
    doc["script"] = {{"crossing", {{"size", 4}}}};
    requireRefused(doc, "avatars/count");  // the quiet field's four
    doc["avatars"]["count"] = 0;
    CHECK(sim::RoomScenario::parse(doc, "room").script_crossing->size == 4);
    doc["avatars"]["max"] = 7;
    requireRefused(doc, "avatars/max");  // below the groups' 8
    doc["avatars"]["max"] = 8;
    CHECK(sim::RoomScenario::parse(doc, "room").simulation.world.max_avatars == 8);
    {
        nlohmann::json d = doc;
        d["launcher"] = {{"enabled", true}};
        requireRefused(d, "launcher/enabled");
    }
    {
        nlohmann::json d = doc;
        d["wander"] = {{"enabled", true}};
        requireRefused(d, "wander/enabled");
    }
    for (const char* other : {"route", "probe"}) {
        INFO(other);
        nlohmann::json d = doc;
        d["script"][other] =
            std::string(other) == "route" ? nlohmann::json("fixed") : nlohmann::json{{"seed", 1}};
        requireRefused(d, "script/crossing");
    }
}
