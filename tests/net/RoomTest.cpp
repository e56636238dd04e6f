// A room of the real feint-server over real sockets: what its players see when an operator
// changes the room under them.

#include "ServerProcess.h"
#include "TestClient.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <set>

using feint::test::hello;
using feint::test::ServerProcess;
using feint::test::TestClient;
using nlohmann::json;

namespace {

const std::string kRoom = "open_field_dodge";

bool isType(const json& j, const std::string& type) {
    return j.value("type", "") == type;
}

/// Fires from where the shooter's camera is until `count` rockets are accepted (the room
/// refuses shots closer than its interval); each shot waits for its answer.
int fireUntilAccepted(TestClient& shooter, int& seq, int count) {
    int accepted = 0;
    for (int tries = 0; tries < 400 && accepted < count; ++tries) {
        const int s = ++seq;
        shooter.send(
            {{"type", "fire"}, {"seq", s}, {"p", {0, 1200, -12000}}, {"yaw", 0}, {"pitch", 0}});
        const auto ack = shooter.waitJson(
            [&](const json& j) { return isType(j, "fire_ack") && j.value("seq", -1) == s; });
        REQUIRE(ack);
        accepted += ack->value("ok", 0);
    }
    return accepted;
}

}  // namespace

TEST_CASE("Room: an operator resets a crowded room under fire, a spectator gets a new keyframe") {
    ServerProcess server({"--scenario", kRoom, "--planner-threads", "1", "--operator-token", "t"});
    TestClient spectator(server.wsUrl());
    std::size_t seen = 0;
    spectator.send(hello("spectator", kRoom));
    REQUIRE(spectator.waitJson([](const json& j) { return isType(j, "keyframe"); }, 10.0, &seen));

    TestClient op(server.wsUrl());
    op.send({{"type", "hello"}, {"v", 1}, {"role", "operator"}, {"room", kRoom}, {"token", "t"}});
    REQUIRE(op.waitType("welcome"));
    op.send({{"type", "op_fill"}, {"token", "t"}, {"room", kRoom}, {"n", 40}});
    const auto filled = op.waitType("op_ok");
    REQUIRE(filled);
    REQUIRE((*filled)["a"].size() == 36);

    // Rockets in the air over the crowd when the reset comes.
    TestClient shooter(server.wsUrl());
    shooter.send(hello("shooter", kRoom));
    REQUIRE(shooter.waitType("keyframe"));
    int seq = 0;
    shooter.send(
        {{"type", "cam"}, {"seq", ++seq}, {"p", {0, 1200, -12000}}, {"yaw", 0}, {"pitch", 0}});
    REQUIRE(fireUntilAccepted(shooter, seq, 3) == 3);
    REQUIRE(spectator.waitJson(
        [](const json& j) { return isType(j, "events") && j.contains("launch"); }, 10.0, &seen));

    op.send({{"type", "op_reset"}, {"token", "t"}, {"room", kRoom}});
    const auto reset = op.waitJson(
        [](const json& j) { return isType(j, "op_ok") && j.value("op", "") == "op_reset"; });
    REQUIRE(reset);

    // The new world, whole: the scenario's four avatars, each with its segments, no rocket of
    // the old world, every player still there.
    const auto key = spectator.waitJson(
        [](const json& j) {
            return isType(j, "keyframe") && j.contains("avatars") && j["avatars"].size() == 4;
        },
        10.0, &seen);
    REQUIRE(key);
    std::set<int> avatars;
    for (const json& a : (*key)["avatars"]) {
        avatars.insert(a["a"].get<int>());
        CHECK_FALSE(a.contains("pl"));
    }
    CHECK(avatars == std::set<int>{0, 1, 2, 3});
    std::set<int> with_segments;
    for (const json& s : (*key)["seg"]) {
        CHECK(avatars.count(s[0].get<int>()) == 1);
        with_segments.insert(s[0].get<int>());
    }
    CHECK(with_segments == avatars);
    CHECK_FALSE(key->contains("rockets"));
    CHECK((*key)["players"].size() == 3);

    // The room goes on ticking the new world: the spectator's events carry on from the
    // keyframe's time, the shooter fires again, pings are answered.
    const std::int64_t t = (*key)["t"].get<std::int64_t>();
    const auto later = spectator.waitJson(
        [&](const json& j) { return isType(j, "events") && j.contains("seg"); }, 10.0, &seen);
    REQUIRE(later);
    CHECK((*later)["t"].get<std::int64_t>() >= t);
    for (const json& s : (*later)["seg"]) {
        CHECK(avatars.count(s[0].get<int>()) == 1);
    }
    CHECK(fireUntilAccepted(shooter, seq, 1) == 1);
    spectator.send({{"type", "ping"}, {"id", 7}, {"ct", 1}});
    CHECK(spectator.waitJson([](const json& j) { return isType(j, "pong") && j["id"] == 7; }));
    CHECK(spectator.open());
    CHECK(server.stop() == 0);
}

TEST_CASE("Room: knockouts, respawns and rounds reach version 4, version 3 gets the same motion") {
    // One hit knocks out (health 10); the room's launchers fire from 8 m; avatars lie 1 s;
    // rounds of 3 s.
    const std::string room = "knockout_room";
    const std::string path = "room-test-knockout_room.json";
    {
        std::ofstream out(path);
        out << json{{"format", "feint-room"},
                    {"version", 1},
                    {"name", room},
                    {"scene", "open_field"},
                    {"tick_hz", 60},
                    {"avatars", {{"count", 3}, {"spacing_m", 4.0}, {"health", 10}}},
                    {"launcher",
                     {{"enabled", true},
                      {"pitch_deg", 0},
                      {"dist_m", 8},
                      {"speed_mps", 25},
                      {"max_alive", 3},
                      {"min_interval_s", 0.3}}},
                    {"budget", {{"nodes_per_tick", 60}, {"adaptive", true}}},
                    {"game", {{"respawn_s", 1.0}, {"round_s", 3.0}}}}
                   .dump();
    }
    ServerProcess server({"--scenario", path, "--planner-threads", "1"});
    TestClient v4(server.wsUrl());
    TestClient v3(server.wsUrl());
    v4.send({{"type", "hello"},
             {"v", json::array({1, 2, 3, 4})},
             {"role", "spectator"},
             {"room", room}});
    const auto welcome4 = v4.waitType("welcome");
    REQUIRE(welcome4);
    // One hello after the other: two test clients sending at once race on websocketpp's
    // frame header code (a static of its byte-order helper), which ThreadSanitizer reports.
    v3.send(
        {{"type", "hello"}, {"v", json::array({1, 2, 3})}, {"role", "spectator"}, {"room", room}});
    CHECK((*welcome4)["v"] == 4);
    const auto key4 = v4.waitType("keyframe");
    REQUIRE(key4);
    const std::int64_t key4_t = (*key4)["t"];
    CHECK((*key4)["rnd"] == key4_t / 3000 + 1);
    CHECK((*key4)["rend"] == (key4_t / 3000 + 1) * 3000);
    const auto key3 = v3.waitType("keyframe");
    REQUIRE(key3);
    CHECK_FALSE(key3->contains("rnd"));

    // A knockout after both joined (a slow build may join the second late): the hit, the
    // health 0, the knockout and its collapse segment from now.
    const std::int64_t joined_t =
        std::max((*key4)["t"].get<std::int64_t>(), (*key3)["t"].get<std::int64_t>());
    std::size_t seen = 0;
    const auto ko = v4.waitJson(
        [&](const json& j) {
            return isType(j, "events") && j.contains("ko") && j["t"].get<std::int64_t>() > joined_t;
        },
        60.0, &seen);
    REQUIRE(ko);
    const int avatar = (*ko)["ko"][0]["a"];
    CHECK((*ko)["ko"][0]["by"] == 0);  // the room's launcher
    bool collapse = false;
    for (const json& s : (*ko)["seg"]) {
        collapse |= s[0] == avatar && s[2] == 0;
    }
    CHECK(collapse);
    bool zero = false;
    for (const json& h : (*ko)["hp"]) {
        zero |= h["a"] == avatar && h["hp"] == 0;
    }
    CHECK(zero);
    // A second later it stands again: a spawn of the held avatar, full health, a new segment.
    const auto up = v4.waitJson(
        [&](const json& j) {
            if (!isType(j, "events") || !j.contains("spawn")) {
                return false;
            }
            for (const json& s : j["spawn"]) {
                if (s["a"] == avatar) {
                    return true;
                }
            }
            return false;
        },
        10.0, &seen);
    REQUIRE(up);
    const std::int64_t lay_ms = (*up)["t"].get<std::int64_t>() - (*ko)["t"].get<std::int64_t>();
    CHECK(lay_ms >= 1000);
    CHECK(lay_ms <= 1000 + 20);
    // A round turns at its end.
    const auto round =
        v4.waitJson([](const json& j) { return isType(j, "events") && j.contains("rnd"); }, 10.0);
    REQUIRE(round);
    const std::int64_t round_t = (*round)["t"];
    CHECK(round_t % 3000 == 0);
    CHECK((*round)["rnd"] == round_t / 3000 + 1);
    CHECK((*round)["rend"] == round_t + 3000);

    // Version 3, up to the respawn: none of the game's lists, the same collapse as a segment,
    // the respawn as its health.
    const std::int64_t up_t = (*up)["t"];
    REQUIRE(v3.waitJson([&](const json& j) { return isType(j, "events") && j["t"] >= up_t; }));
    bool v3_collapse = false;
    bool v3_up = false;
    for (const TestClient::Frame& f : v3.framesFrom(0)) {
        const json j = json::parse(f.payload, nullptr, false);
        if (f.binary || !isType(j, "events")) {
            continue;
        }
        CHECK_FALSE(j.contains("ko"));
        CHECK_FALSE(j.contains("score"));
        CHECK_FALSE(j.contains("rnd"));
        if (j["t"] == (*ko)["t"] && j.contains("seg")) {
            for (const json& s : j["seg"]) {
                v3_collapse |= s[0] == avatar && s[2] == 0;
            }
        }
        if (j["t"] == up_t && j.contains("hp")) {
            for (const json& h : j["hp"]) {
                v3_up |= h["a"] == avatar && h["hp"] == 100;
            }
        }
        if (j["t"] == up_t) {
            CHECK_FALSE(j.contains("spawn"));
        }
    }
    CHECK(v3_collapse);
    CHECK(v3_up);
}

TEST_CASE("Room: a crossing room serves both groups with their launchers, again after a reset") {
    // The lab's crossing experiment as a room (script.crossing): two groups of 4, a launcher
    // each; its avatars are the room's only ones, ids 0-7.
    const std::string room = "crossing_room";
    const std::string path = "room-test-crossing_room.json";
    {
        std::ofstream out(path);
        out << json{{"format", "feint-room"},
                    {"version", 1},
                    {"name", room},
                    {"scene", "open_field"},
                    {"avatars", {{"health", 100000}}},
                    {"script",
                     {{"crossing",
                       {{"size", 4},
                        {"abreast", 2},
                        {"spacing_m", 2.0},
                        {"gap_m", 6.0},
                        {"rockets",
                         {{"dist_m", 15},
                          {"max_alive", 1},
                          {"min_interval_s", 0.5},
                          {"seed", 5}}}}}}},
                    {"budget", {{"nodes_per_tick", 40}}},
                    {"game", {{"knockouts", false}}}}
                   .dump();
    }
    ServerProcess server({"--scenario", path, "--planner-threads", "1", "--operator-token", "t"});
    TestClient spectator(server.wsUrl());
    std::size_t seen = 0;
    spectator.send(hello("spectator", room));
    const auto wholeKeyframe = [&]() {
        const auto key = spectator.waitJson(
            [](const json& j) { return isType(j, "keyframe") && j.contains("avatars"); }, 10.0,
            &seen);
        REQUIRE(key);
        std::set<int> avatars;
        for (const json& a : (*key)["avatars"]) {
            avatars.insert(a["a"].get<int>());
        }
        CHECK(avatars == std::set<int>{0, 1, 2, 3, 4, 5, 6, 7});
        std::set<int> with_segments;
        for (const json& s : (*key)["seg"]) {
            with_segments.insert(s[0].get<int>());
        }
        CHECK(with_segments == avatars);
    };
    wholeKeyframe();
    // The crossing's launchers fire at them.
    REQUIRE(spectator.waitJson(
        [](const json& j) { return isType(j, "events") && j.contains("launch"); }, 10.0, &seen));

    TestClient op(server.wsUrl());
    op.send({{"type", "hello"}, {"v", 1}, {"role", "operator"}, {"room", room}, {"token", "t"}});
    REQUIRE(op.waitType("welcome"));
    op.send({{"type", "op_reset"}, {"token", "t"}, {"room", room}});
    REQUIRE(op.waitJson(
        [](const json& j) { return isType(j, "op_ok") && j.value("op", "") == "op_reset"; }));
    wholeKeyframe();  // the groups built again, the same ids
    CHECK(server.stop() == 0);
}
