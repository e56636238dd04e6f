// Room files (sim::RoomScenario): the budget fields, read and checked.

#include "sim/RoomScenario.h"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <string>

using namespace feint;

namespace {

nlohmann::json quietField() {
    return nlohmann::json::parse(R"({
      "format": "feint-room", "version": 1, "name": "quiet_field", "scene": "open_field",
      "avatars": { "count": 4, "spacing_m": 4.0, "health": 100 },
      "launcher": { "enabled": false },
      "budget": { "nodes_per_tick": 40 }
    })");
}

}  // namespace

TEST_CASE("Room scenario: a budget in expansions per second is read, a negative one refused") {
    nlohmann::json doc = quietField();
    CHECK(sim::RoomScenario::parse(doc, "room").simulation.budget.nodes_per_second == 0.0);
    doc["budget"]["nodes_per_second"] = 12.5;
    CHECK(sim::RoomScenario::parse(doc, "room").simulation.budget.nodes_per_second == 12.5);
    doc["budget"]["nodes_per_second"] = -1;
    try {
        sim::RoomScenario::parse(doc, "room");
        FAIL("a negative budget was accepted");
    } catch (const sim::RoomScenarioError& e) {
        CHECK(std::string(e.what()).find("nodes_per_second") != std::string::npos);
    }
}
