// The default room as a first visitor meets it: the real feint-server, its default scenario,
// for a minute of wall time. Its avatars plan on the room's adaptive budget, so the figure
// depends on the machine's speed; the test runs alone (RUN_SERIAL) and in the release build
// only (label lab), where the planner runs at full speed.

#include "ServerProcess.h"
#include "TestPaths.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

TEST_CASE("Default room: its avatars dodge most of the launchers' rockets over a minute") {
    const std::string summary =
        (std::filesystem::temp_directory_path() / "feint-default-room-summary.json").string();
    std::remove(summary.c_str());
    const std::string cmd = std::string(FEINT_BIN_DIR) +
                            "/feint-server --port 0 --duration 60 --summary " + summary +
                            " > /dev/null 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::ifstream in(summary);
    REQUIRE(in);
    const nlohmann::json s = nlohmann::json::parse(in);
    REQUIRE(s["rooms"].size() == 1);
    const nlohmann::json& room = s["rooms"][0];
    CHECK(room["name"] == "arena_crowd");
    // The launchers' rockets (players' are counted apart, and nobody played here).
    const nlohmann::json& ended = room["rockets_ended"];
    const int hit = ended.value("hit", 0);
    const int missed = ended.value("expired", 0) + ended.value("obstacle", 0);
    INFO("hit " << hit << ", missed " << missed << ", launched " << room["rockets_launched"]);
    REQUIRE(hit + missed >= 15);
    CHECK(hit <= 0.20 * (hit + missed));
}

TEST_CASE("Default room: a player who aims well still hits, and knocks avatars out") {
    // The bot as a player: from 15 m, at the room's rocket speed, aimed where the avatar's
    // committed motion takes it (--lead) — what a good shot does with what the stream tells.
    const std::string report =
        (std::filesystem::temp_directory_path() / "feint-default-room-aim-bot.json").string();
    std::remove(report.c_str());
    feint::test::ServerProcess server({"--duration", "60"});
    const std::string cmd = std::string(FEINT_BIN_DIR) + "/feint-bot fire --url " + server.wsUrl() +
                            " --room arena_crowd --duration 25 --dist 15 --lead --seed 2 --out " +
                            report + " > /dev/null 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::ifstream in(report);
    REQUIRE(in);
    const nlohmann::json r = nlohmann::json::parse(in);
    const int hit = r["hit"];
    const int outcomes = hit + r["obstacle"].get<int>() + r["expired"].get<int>();
    INFO("hit " << hit << " of " << outcomes << ", knockouts " << r["knockouts"]);
    REQUIRE(outcomes >= 30);
    CHECK(hit >= 0.5 * outcomes);
    CHECK(r["knockouts"].get<int>() >= 1);
}
