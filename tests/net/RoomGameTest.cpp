// The shooter as a game (server/net/RoomGame.h): knockouts and their respawns, scores, rounds.

#include "net/RoomGame.h"

#include <catch2/catch.hpp>

using namespace feint;

TEST_CASE("RoomGame: a hit that takes the health to 0 knocks out, and the avatar respawns later") {
    sim::GameRules rules;
    rules.respawn_s = 3.0;
    net::RoomGame game(rules);
    game.fired(2);
    CHECK_FALSE(game.hit(2, 5, 40.0, 1.0));
    CHECK_FALSE(game.knockedOut(5));
    CHECK(game.hit(2, 5, 0.0, 2.0));
    CHECK(game.knockedOut(5));
    // Rockets that hit it lying score nothing and knock nothing out.
    game.fired(2);
    CHECK_FALSE(game.hit(2, 5, 0.0, 2.5));
    CHECK(game.respawnsDue(4.9).empty());
    CHECK(game.respawnsDue(5.0) == std::vector<protocol::AvatarId>{5});
    CHECK_FALSE(game.knockedOut(5));
    CHECK(game.respawnsDue(10.0).empty());
    const std::vector<protocol::PlayerScore> scores = game.scores();
    REQUIRE(scores.size() == 1);
    CHECK(scores[0].player == 2);
    CHECK(scores[0].shots == 2);
    CHECK(scores[0].hits == 2);
    CHECK(scores[0].knockouts == 1);
}

TEST_CASE("RoomGame: the launcher knocks out and scores nothing, and knockouts may be off") {
    net::RoomGame game;
    game.fired(0);
    CHECK(game.hit(0, 1, 0.0, 1.0));
    CHECK(game.scores().empty());
    CHECK(game.takeChangedScores().empty());
    sim::GameRules off;
    off.knockouts = false;
    net::RoomGame plain(off);
    CHECK_FALSE(plain.hit(4, 1, 0.0, 1.0));
    CHECK_FALSE(plain.knockedOut(1));
    CHECK(plain.scores().at(0).hits == 1);
    CHECK(plain.scores().at(0).knockouts == 0);
}

TEST_CASE("RoomGame: changed scores are handed over once, a player who leaves loses its score") {
    net::RoomGame game;
    game.fired(1);
    game.fired(2);
    game.fired(1);
    std::vector<protocol::PlayerScore> changed = game.takeChangedScores();
    REQUIRE(changed.size() == 2);
    CHECK(changed[0].player == 1);
    CHECK(changed[0].shots == 2);
    CHECK(game.takeChangedScores().empty());
    game.hit(2, 7, 50.0, 1.0);
    changed = game.takeChangedScores();
    REQUIRE(changed.size() == 1);
    CHECK(changed[0].player == 2);
    CHECK(changed[0].hits == 1);
    game.forgetPlayer(1);
    REQUIRE(game.scores().size() == 1);
    CHECK(game.scores()[0].player == 2);
}

TEST_CASE("RoomGame: rounds turn at their end, and every score starts again") {
    net::RoomGame endless;
    CHECK_FALSE(endless.round());
    CHECK_FALSE(endless.roundTurns(1e6));
    sim::GameRules rules;
    rules.round_s = 60.0;
    net::RoomGame game(rules);
    CHECK(game.round() == 1);
    CHECK(game.roundEnd_s() == 60.0);
    game.fired(3);
    CHECK_FALSE(game.roundTurns(59.9));
    CHECK(game.roundTurns(60.0));
    CHECK(game.round() == 2);
    CHECK(game.roundEnd_s() == 120.0);
    CHECK(game.scores().empty());
    CHECK(game.takeChangedScores().empty());
    // A late look (a room that stalled) lands in the round playing then.
    CHECK(game.roundTurns(250.0));
    CHECK(game.round() == 5);
    CHECK(game.roundEnd_s() == 300.0);
}
