// The stream's splitting (server/net/Stream.h): messages within the protocol's list limits that
// add up, in order, to what was to be sent; which segments a client predicts; and what each
// protocol version is sent of a tick.

#include "net/Stream.h"

#include "protocol/JsonCodec.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>

using namespace feint;
using protocol::Events;
using protocol::Keyframe;

namespace {

protocol::SegmentEvent segment(protocol::AvatarId a, int clip) {
    protocol::SegmentEvent s;
    s.avatar = a;
    s.clip = clip;
    return s;
}

/// Every message decodes (so its lists are within the limits).
template <class M>
void checkDecodes(const std::vector<M>& messages) {
    for (const M& m : messages) {
        const std::string frame = protocol::encode(protocol::ServerMessage(m));
        const protocol::ServerDecodeResult r = protocol::decodeServerMessage(frame);
        const auto* e = std::get_if<protocol::ProtocolError>(&r);
        INFO((e != nullptr ? e->code + " at " + e->field : std::string()));
        CHECK(e == nullptr);
    }
}

}  // namespace

TEST_CASE("splitEvents: nothing to say is no message, what fits is one message as it is") {
    Events empty;
    empty.time_ms = 5;
    CHECK(net::splitEvents(empty).empty());
    Events small = empty;
    small.spawned.push_back({3, 100.0f, std::nullopt});
    small.segments.push_back(segment(3, 1));
    small.removed.push_back(2);
    const std::vector<Events> out = net::splitEvents(small);
    REQUIRE(out.size() == 1);
    CHECK(protocol::encode(protocol::ServerMessage(out[0])) ==
          protocol::encode(protocol::ServerMessage(small)));
}

TEST_CASE("splitEvents: long lists go on in further messages of the same time, in order") {
    Events big;
    big.time_ms = 1234;
    for (int i = 0; i < 300; ++i) {
        big.joined.push_back({static_cast<protocol::PlayerId>(i + 1), protocol::Role::Bot, "b"});
    }
    for (int i = 0; i < 2500; ++i) {
        big.spawned.push_back({static_cast<protocol::AvatarId>(i), 100.0f, std::nullopt});
        big.segments.push_back(segment(static_cast<protocol::AvatarId>(i), 1 + i % 7));
        big.segments.push_back(segment(static_cast<protocol::AvatarId>(i), 2));
    }
    big.health.push_back({7, 50.0f});
    big.removed.push_back(9);
    big.left.push_back(4);
    const std::vector<Events> out = net::splitEvents(big);
    // 256 + 44 joins; 1024 + 1024 + 452 spawns from the second message on; the segments go on
    // in the fourth: 1024 in each of the fourth to the seventh, 904 in the eighth.
    REQUIRE(out.size() == 8);
    CHECK(out[1].joined.size() == 44);
    CHECK(out[3].spawned.size() == 452);
    CHECK(out[3].segments.size() == 1024);
    CHECK(out[7].segments.size() == 904);
    CHECK(out[7].left.size() == 1);
    checkDecodes(out);
    // Concatenated in order, list by list, the messages are the original lists; and no
    // message holds items of a list before one that a later message goes on with.
    Events sum;
    int list_at = 0;
    for (const Events& e : out) {
        CHECK(e.time_ms == 1234);
        const int first = !e.joined.empty()     ? 0
                          : !e.spawned.empty()  ? 1
                          : !e.segments.empty() ? 2
                                                : 3;
        CHECK(first >= list_at);
        list_at = !e.left.empty() || !e.removed.empty() || !e.health.empty() ? 3
                  : !e.segments.empty()                                      ? 2
                  : !e.spawned.empty()                                       ? 1
                                                                             : 0;
        sum.joined.insert(sum.joined.end(), e.joined.begin(), e.joined.end());
        sum.spawned.insert(sum.spawned.end(), e.spawned.begin(), e.spawned.end());
        sum.segments.insert(sum.segments.end(), e.segments.begin(), e.segments.end());
        sum.health.insert(sum.health.end(), e.health.begin(), e.health.end());
        sum.removed.insert(sum.removed.end(), e.removed.begin(), e.removed.end());
        sum.left.insert(sum.left.end(), e.left.begin(), e.left.end());
    }
    sum.time_ms = big.time_ms;
    CHECK(protocol::encode(protocol::ServerMessage(sum)) ==
          protocol::encode(protocol::ServerMessage(big)));
}

TEST_CASE("splitKeyframe: parts within the limits, each avatar with its segments, numbered") {
    Keyframe k;
    k.time_ms = 77;
    for (int i = 0; i < 2100; ++i) {
        const auto a = static_cast<protocol::AvatarId>(i);
        k.avatars.push_back({a, 100.0f, std::nullopt});
        // Avatars 0..999 have 3 segments each: 3000 of them, so the segments fill a part
        // before its avatars do.
        for (int s = 0; s < (i < 1000 ? 3 : 1); ++s) {
            k.segments.push_back(segment(a, 1 + s));
        }
    }
    for (int r = 0; r < 5000; ++r) {
        protocol::RocketLaunched l;
        l.rocket = static_cast<protocol::RocketId>(r);
        k.rockets.push_back(l);
    }
    k.players.push_back({1, protocol::Role::Spectator, "s"});
    const std::vector<Keyframe> parts = net::splitKeyframe(k);
    REQUIRE(parts.size() >= 3);
    checkDecodes(parts);
    std::size_t avatars = 0;
    std::size_t segments = 0;
    std::size_t rockets = 0;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const Keyframe& p = parts[i];
        CHECK(p.time_ms == 77);
        CHECK(p.part == static_cast<int>(i));
        CHECK(p.parts == static_cast<int>(parts.size()));
        for (const protocol::SegmentEvent& s : p.segments) {
            const bool listed = std::any_of(p.avatars.begin(), p.avatars.end(),
                                            [&](const auto& a) { return a.avatar == s.avatar; });
            CHECK(listed);
        }
        avatars += p.avatars.size();
        segments += p.segments.size();
        rockets += p.rockets.size();
    }
    CHECK(avatars == k.avatars.size());
    CHECK(segments == k.segments.size());
    CHECK(rockets == k.rockets.size());
    CHECK(parts[0].players.size() == 1);
    // A keyframe that fits is one whole message, without part numbers.
    Keyframe small;
    small.avatars.push_back({0, 100.0f, std::nullopt});
    const std::vector<Keyframe> one = net::splitKeyframe(small);
    REQUIRE(one.size() == 1);
    CHECK_FALSE(one[0].part);
    CHECK_FALSE(one[0].parts);
}

TEST_CASE("tickBroadcasts: each version its stream, continuations before the events") {
    Events events;
    events.time_ms = 5000;
    events.removed.push_back(9);
    // Avatar 3 spawned (its segment a tuple in every version), 1 goes on predictably, 2 and 4
    // continue (4 twice in the tick), listed out of avatar order.
    std::vector<net::TickSegment> segments;
    const auto add = [&](protocol::AvatarId a, int clip, int dt, bool predictable,
                         bool continuation) {
        protocol::SegmentEvent s = segment(a, clip);
        s.start_offset_ms = dt;
        segments.push_back({s, predictable, continuation});
    };
    add(3, 13, 0, false, false);
    add(4, 5, 2, false, true);
    add(1, 7, 4, true, true);
    add(2, 6, 8, false, true);
    add(4, 8, 40, false, true);
    const std::vector<net::RoomOutput> outs = net::tickBroadcasts(events, segments, {1, 2, 3});
    std::map<int, std::vector<const net::RoomOutput*>> by_version;
    for (const net::RoomOutput& o : outs) {
        CHECK(o.session == 0);
        CHECK(o.droppable);
        by_version[o.version].push_back(&o);
    }
    REQUIRE(by_version.size() == 3);
    const auto events_of = [](const net::RoomOutput* o) {
        return std::get<Events>(
            std::get<protocol::ServerMessage>(protocol::decodeServerMessage(*o->payload)));
    };
    // Version 1: one events message with all five segments; 2: four (the predictable one out).
    REQUIRE(by_version[1].size() == 1);
    CHECK(events_of(by_version[1][0]).segments.size() == 5);
    REQUIRE(by_version[2].size() == 1);
    CHECK(events_of(by_version[2][0]).segments.size() == 4);
    // Version 3: the continuation frame, by avatar, then the events with the spawn's segment.
    REQUIRE(by_version[3].size() == 2);
    REQUIRE(by_version[3][0]->binary);
    const auto frame = std::get<protocol::ContinuationFrame>(
        protocol::decodeContinuations(*by_version[3][0]->payload));
    CHECK(frame.time_ms == 5000);
    REQUIRE(frame.continuations.size() == 3);
    CHECK(frame.continuations[0].avatar == 2);
    CHECK(frame.continuations[1].avatar == 4);
    CHECK(frame.continuations[1].clip == 5);
    CHECK(frame.continuations[2].avatar == 4);
    CHECK(frame.continuations[2].clip == 8);
    const Events v3 = events_of(by_version[3][1]);
    REQUIRE(v3.segments.size() == 1);
    CHECK(v3.segments[0].avatar == 3);
    CHECK(v3.removed == std::vector<protocol::AvatarId>{9});
}

TEST_CASE("tickBroadcasts: an avatar's two continuations within a millisecond go as tuples") {
    Events events;
    events.time_ms = 100;
    std::vector<net::TickSegment> segments;
    for (const int clip : {5, 6}) {
        protocol::SegmentEvent s = segment(4, clip);
        s.start_offset_ms = 3;
        segments.push_back({s, false, true});
    }
    const std::vector<net::RoomOutput> outs = net::tickBroadcasts(events, segments, {3});
    REQUIRE(outs.size() == 1);
    CHECK_FALSE(outs[0].binary);
    const Events e = std::get<Events>(
        std::get<protocol::ServerMessage>(protocol::decodeServerMessage(*outs[0].payload)));
    CHECK(e.segments.size() == 2);
}

TEST_CASE("tickBroadcasts: version 4 hears of knockouts, scores and rounds, older versions not") {
    Events events;
    events.time_ms = 61000;
    events.health.push_back({4, 0.0f});
    events.knockouts.push_back({4, 3});
    events.scores.push_back({3, 12, 10, 1});
    events.spawned.push_back({7, 100.0f, std::nullopt});  // a respawn: clients hold avatar 7
    events.spawned.push_back({9, 100.0f, std::nullopt});  // a new avatar
    events.round = 2;
    events.round_end_ms = 120000;
    std::vector<net::TickSegment> segments;
    segments.push_back({segment(4, 120), false, false});
    segments.push_back({segment(7, 13), false, false});
    segments.push_back({segment(9, 13), false, false});
    const std::vector<net::RoomOutput> outs = net::tickBroadcasts(events, segments, {3, 4}, {7});
    std::map<int, Events> by_version;
    for (const net::RoomOutput& o : outs) {
        REQUIRE_FALSE(o.binary);
        by_version[o.version] = std::get<Events>(
            std::get<protocol::ServerMessage>(protocol::decodeServerMessage(*o.payload)));
    }
    REQUIRE(by_version.size() == 2);
    const Events& v4 = by_version[4];
    REQUIRE(v4.knockouts.size() == 1);
    CHECK(v4.knockouts[0].avatar == 4);
    CHECK(v4.knockouts[0].by == 3);
    REQUIRE(v4.scores.size() == 1);
    CHECK(v4.scores[0].knockouts == 1);
    CHECK(v4.round == 2);
    CHECK(v4.round_end_ms == 120000);
    CHECK(v4.spawned.size() == 2);
    CHECK(v4.health.size() == 1);
    CHECK(v4.segments.size() == 3);
    // Version 3: the same motion; the respawn is its health, the new avatar still a spawn.
    const Events& v3 = by_version[3];
    CHECK(v3.knockouts.empty());
    CHECK(v3.scores.empty());
    CHECK_FALSE(v3.round);
    CHECK_FALSE(v3.round_end_ms);
    REQUIRE(v3.spawned.size() == 1);
    CHECK(v3.spawned[0].avatar == 9);
    REQUIRE(v3.health.size() == 2);
    CHECK(v3.health[1].avatar == 7);
    CHECK(v3.health[1].health == 100.0f);
    CHECK(v3.segments.size() == 3);
}

TEST_CASE("splitEvents: a new round goes in the first message, before the scores it resets") {
    Events big;
    big.time_ms = 4000;
    for (int i = 0; i < 300; ++i) {
        big.scores.push_back({static_cast<protocol::PlayerId>(i + 1), 1, 0, 0});
    }
    big.round = 3;
    big.round_end_ms = 6000;
    const std::vector<Events> out = net::splitEvents(big);
    REQUIRE(out.size() == 2);
    checkDecodes(out);
    CHECK(out[0].round == 3);
    CHECK(out[0].round_end_ms == 6000);
    CHECK_FALSE(out[1].round);
    CHECK(out[0].scores.size() == protocol::kMaxEventPlayers);
    CHECK(out[1].scores.size() == 300 - protocol::kMaxEventPlayers);
    // A round alone is something to say.
    Events round_only;
    round_only.time_ms = 8000;
    round_only.round = 4;
    round_only.round_end_ms = 10000;
    CHECK(net::splitEvents(round_only).size() == 1);
}

TEST_CASE("keyframeFrames: the round and scores go to version 4 in part 0, not to older versions") {
    Keyframe k;
    k.time_ms = 65000;
    k.players.push_back({3, protocol::Role::Shooter, "ann"});
    k.scores.push_back({3, 5, 2, 0});
    k.round = 1;
    k.round_end_ms = 180000;
    const auto decoded = [](const std::shared_ptr<const std::string>& frame) {
        return std::get<Keyframe>(
            std::get<protocol::ServerMessage>(protocol::decodeServerMessage(*frame)));
    };
    const auto v4 = net::keyframeFrames(k, 4);
    REQUIRE(v4.size() == 1);
    CHECK(decoded(v4[0]).scores.size() == 1);
    CHECK(decoded(v4[0]).round == 1);
    for (const int version : {1, 2, 3}) {
        const auto old = net::keyframeFrames(k, version);
        REQUIRE(old.size() == 1);
        CHECK(decoded(old[0]).scores.empty());
        CHECK_FALSE(decoded(old[0]).round);
        CHECK(decoded(old[0]).players.size() == 1);
    }
}
