// A room of the real feint-server over real sockets: what its players see when an operator
// changes the room under them.

#include "ServerProcess.h"
#include "TestClient.h"

#include <catch2/catch.hpp>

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
