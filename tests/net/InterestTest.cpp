// A client's interest (protocol 6): which avatars it holds as they move, and the tick it gets.

#include "net/Interest.h"

#include <catch2/catch.hpp>

using namespace feint;
using net::Interest;
using net::InterestChange;
using net::InterestRules;
using Positions = std::vector<std::optional<glm::vec2>>;

namespace {

/// Avatars 0..n-1 on a line along x, a metre apart; id 3 has no avatar.
Positions line(int n) {
    Positions p(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        p[static_cast<std::size_t>(i)] = glm::vec2(static_cast<float>(i), 0.0f);
    }
    p[3].reset();
    return p;
}

}  // namespace

TEST_CASE("Interest: the avatars near the centre, kept until beyond keep_m, the nearest at most") {
    const InterestRules rules{5.0, 7.0, 100};
    Positions p = line(20);
    // After a keyframe it holds them all: around x = 0 those within keep_m stay (6 and 7),
    // 8..19 go far.
    Interest all;
    all.holdAll(p);
    CHECK(all.held() == 19);
    InterestChange c = all.update(p, glm::vec2(0.0f), rules);
    CHECK(c.entered.empty());
    CHECK(c.far.size() == 12);
    CHECK(c.far.front() == 8);
    CHECK(all.holds(7));
    // From nothing, around x = 0: 0..5 come in (3 has no avatar).
    Interest interest;
    c = interest.update(p, glm::vec2(0.0f), rules);
    CHECK(c.entered == std::vector<protocol::AvatarId>{0, 1, 2, 4, 5});
    CHECK(interest.held() == 5);
    CHECK_FALSE(interest.holds(3));
    // The centre moves 2 m: 6 and 7 come in, 0..5 stay (within keep_m).
    c = interest.update(p, glm::vec2(2.0f, 0.0f), rules);
    CHECK(c.entered == std::vector<protocol::AvatarId>{6, 7});
    CHECK(c.far.empty());
    // 4 m on: 0 (6 m away) stays, as near as keep_m allows; then at 8 m on it goes.
    c = interest.update(p, glm::vec2(6.0f, 0.0f), rules);
    CHECK(interest.holds(0));
    c = interest.update(p, glm::vec2(8.0f, 0.0f), rules);
    CHECK_FALSE(interest.holds(0));
    CHECK(std::find(c.far.begin(), c.far.end(), 0) != c.far.end());
    // A cap of 3: the nearest 3.
    Interest capped;
    capped.holdAll(p);
    c = capped.update(p, glm::vec2(10.0f, 0.0f), InterestRules{5.0, 7.0, 3});
    CHECK(capped.held() == 3);
    CHECK(capped.holds(9));
    CHECK(capped.holds(10));
    CHECK(capped.holds(11));
    // No centre: the whole room, whatever the cap.
    Interest whole;
    c = whole.update(p, std::nullopt, InterestRules{5.0, 7.0, 3});
    CHECK(c.entered.size() == 19);
    CHECK(whole.held() == 19);
}

TEST_CASE(
    "Interest: a client's tick keeps what it holds and the rockets near it, spawns what entered, "
    "drops what left") {
    const InterestRules rules{5.0, 7.0, 100};
    Interest interest;
    const Positions p = line(20);
    (void)interest.update(p, glm::vec2(0.0f), rules);  // holds 0, 1, 2, 4, 5
    net::VersionedTick tick;
    tick.events.time_ms = 1000;
    tick.continuations = protocol::ContinuationFrame{1000, {{1, 7, 0}, {6, 7, 0}, {9, 8, 2}}};
    // Rockets: 50 near, 51 far off, 52 far off but the client's own (player 7), 53 passing by
    // from 23 m away; the ends of 40 (in flight at its keyframe) and of 41 (never sent to it).
    tick.rockets = protocol::rocketFrame(1000,
                                         {{50, 0, {0.0f, 1.0f, 0.0f}, {}, 1000},
                                          {51, 0, {30.0f, 1.0f, 30.0f}, {0.0f, 0.0f, 20.0f}, 1000},
                                          {52, 7, {30.0f, 1.0f, 30.0f}, {0.0f, 0.0f, 20.0f}, 1000},
                                          {53, 0, {-20.0f, 1.0f, 1.0f}, {20.0f, 0.0f, 0.0f}, 2000}},
                                         {{40, protocol::RocketOutcome::Expired, {}, {}, {}, {}},
                                          {41, protocol::RocketOutcome::Expired, {}, {}, {}, {}}},
                                         {{2, 90.0f}, {9, 80.0f}});
    interest.holdRockets({40});
    tick.events.knockouts = {{9, 0}, {4, 1}};
    tick.events.removed = {5, 11};
    tick.events.spawned = {{19, 100.0f, std::nullopt}};
    // The centre moves 3 m: 6, 7 and 8 enter; nothing goes far (0 is 3 m away).
    const InterestChange change = interest.update(p, glm::vec2(3.0f, 0.0f), rules);
    REQUIRE(change.entered == std::vector<protocol::AvatarId>{6, 7, 8});
    CHECK(interest.reach() == Approx(7.0));  // 8 is 5 m off, 5 m beyond it: keep_m bounds it
    const net::VersionedTick mine =
        net::forInterest(tick, interest, change, {{6, 100.0f, std::nullopt}},
                         {protocol::SegmentEvent{6, 13, -100, {}, std::nullopt}}, 7);
    // Continuations of held avatars only: not 9 (far off), not 6 (its spawn carries them).
    REQUIRE(mine.continuations);
    REQUIRE(mine.continuations->continuations.size() == 1);
    CHECK(mine.continuations->continuations[0].avatar == 1);
    // The rockets that fly near it and its own, the ends of those it knows; the health of held
    // avatars.
    REQUIRE(mine.rockets);
    REQUIRE(mine.rockets->launched.size() == 3);
    CHECK(mine.rockets->launched[0].rocket == 50);
    CHECK(mine.rockets->launched[1].rocket == 52);
    CHECK(mine.rockets->launched[2].rocket == 53);
    REQUIRE(mine.rockets->ended.size() == 1);
    CHECK(mine.rockets->ended[0].rocket == 40);
    CHECK(interest.takesEnd(53));  // its end will follow
    CHECK_FALSE(interest.takesEnd(51));
    REQUIRE(mine.rockets->health.size() == 1);
    CHECK(mine.rockets->health[0].avatar == 2);
    REQUIRE(mine.events.knockouts.size() == 1);
    CHECK(mine.events.knockouts[0].avatar == 4);
    // The room's spawn of 19 (not held) is left out; 6 enters with its segment.
    REQUIRE(mine.events.spawned.size() == 1);
    CHECK(mine.events.spawned[0].avatar == 6);
    REQUIRE(mine.events.segments.size() == 1);
    CHECK(mine.events.segments[0].avatar == 6);
    // 5 is removed and was held: rm, and dropped; 11 was not held.
    CHECK(mine.events.removed == std::vector<protocol::AvatarId>{5});
    CHECK_FALSE(interest.holds(5));
    CHECK(mine.events.far.empty());
}

TEST_CASE(
    "Interest: under a byte budget it narrows while its stream costs more, and widens again") {
    const InterestRules rules{1000.0, 1005.0, 100, 1000.0};  // everyone near; 1000 B/s
    Positions p(200);
    for (std::size_t i = 0; i < p.size(); ++i) {
        p[i] = glm::vec2(static_cast<float>(i), 0.0f);
    }
    Interest interest;
    interest.holdAll(p);
    double t = 0.0;
    (void)interest.update(p, glm::vec2(0.0f), rules, t);
    CHECK(interest.held() == 100);
    // A stream at 4000 B/s: narrower at each update, to 16 at least, the nearest.
    std::size_t last = interest.cap();
    for (int i = 0; i < 12; ++i) {
        interest.sent(1000);
        t += 0.25;
        (void)interest.update(p, glm::vec2(0.0f), rules, t);
        CHECK(interest.cap() <= last);
        last = interest.cap();
    }
    CHECK(interest.cap() == net::kInterestMinAvatars);
    CHECK(interest.held() == net::kInterestMinAvatars);
    CHECK(interest.holds(15));
    CHECK_FALSE(interest.holds(16));
    CHECK(interest.bytesPerSecond() > 3000.0);
    // Quiet: once under 80% of the budget it widens, back to its cap.
    for (int i = 0; i < 60; ++i) {
        interest.sent(100);
        t += 0.25;
        (void)interest.update(p, glm::vec2(0.0f), rules, t);
    }
    CHECK(interest.cap() == 100);
    CHECK(interest.held() == 100);
    // Without a budget the cap is the rules' whatever the bytes.
    Interest free;
    free.holdAll(p);
    for (int i = 0; i < 8; ++i) {
        free.sent(100000);
        (void)free.update(p, glm::vec2(0.0f), InterestRules{1000.0, 1005.0, 100}, 0.25 * i);
    }
    CHECK(free.cap() == 100);
}
