#include "bot/PilotRoute.h"
#include "bot/RoleMix.h"
#include "bot/ServerUrl.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace feint::bot;

TEST_CASE("PilotRoute: parses command:seconds lists and names the bad item") {
    const PilotRoute r = PilotRoute::parse("forward:2,left:1.5,none:0.5");
    REQUIRE(r.legs.size() == 3);
    CHECK(r.legs[0].command == feint::protocol::Command::Forward);
    CHECK(r.legs[1].seconds == Approx(1.5));
    CHECK(r.legs[2].command == feint::protocol::Command::None);
    CHECK(PilotRoute::parse("random").legs.empty());
    CHECK_THROWS_WITH(PilotRoute::parse("forward:2,jump:1"),
                      Catch::Contains("--route item 1 'jump:1'") && Catch::Contains("command"));
    CHECK_THROWS_WITH(PilotRoute::parse("back:-1"),
                      Catch::Contains("item 0") && Catch::Contains("seconds"));
    CHECK_THROWS_WITH(PilotRoute::parse("back"), Catch::Contains("command:seconds"));
    CHECK_THROWS(PilotRoute::parse(""));
}

TEST_CASE("RoleMix: largest remainders, interleaved, and errors naming the item") {
    const RoleMix mix = RoleMix::parse("watch:0.7,fire:0.1,aim:0.1,pilot:0.1");
    const std::vector<BotMode> modes = mix.assign(200);
    REQUIRE(modes.size() == 200);
    CHECK(std::count(modes.begin(), modes.end(), BotMode::Watch) == 140);
    CHECK(std::count(modes.begin(), modes.end(), BotMode::Fire) == 20);
    CHECK(std::count(modes.begin(), modes.end(), BotMode::Pilot) == 20);
    // Every mode comes early in a ramp.
    CHECK(modes[0] == BotMode::Watch);
    CHECK(modes[1] == BotMode::Fire);
    CHECK(modes[3] == BotMode::Pilot);
    const std::vector<BotMode> three = RoleMix::parse("watch:1,fire:1").assign(3);
    CHECK(std::count(three.begin(), three.end(), BotMode::Watch) +
              std::count(three.begin(), three.end(), BotMode::Fire) ==
          3);
    CHECK_THROWS_WITH(RoleMix::parse("watch:1,dance:1"), Catch::Contains("--mix item 1"));
    CHECK_THROWS_WITH(RoleMix::parse("watch:0"), Catch::Contains("positive weight"));
    CHECK_THROWS_WITH(RoleMix::parse("watch:1,watch:2"), Catch::Contains("twice"));
}

TEST_CASE("ServerUrl: ws URLs only") {
    const auto u = ServerUrl::parse("ws://127.0.0.1:8080/ws");
    REQUIRE(u);
    CHECK(u->host == "127.0.0.1");
    CHECK(u->port == "8080");
    CHECK(u->path == "/ws");
    CHECK(u->webSocketUrl() == "ws://127.0.0.1:8080/ws");
    CHECK(ServerUrl::parse("ws://localhost/ws")->port == "80");
    CHECK_FALSE(ServerUrl::parse("http://localhost:1/ws"));
    CHECK_FALSE(ServerUrl::parse("ws://:80/ws"));
    CHECK_FALSE(ServerUrl::parse("ws://h:8x/ws"));
}
