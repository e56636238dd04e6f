#include "net/RoomStream.h"

#include "WorldFixture.h"
#include "protocol/PoseStreamCodec.h"
#include "world/World.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using feint::net::RoomOutput;
using feint::net::RoomStream;
using feint::net::StreamIds;
namespace protocol = feint::protocol;
namespace world = feint::world;

namespace {

/// Three avatars 2 m apart in an empty scene, with the ids a room would give them.
struct Crowd {
    world::Scene scene = world::Scene::parse(feint::test::minimalSceneDocument(), "empty");
    world::World w{scene, feint::test::library(), feint::test::volumes()};
    std::vector<world::AvatarHandle> by_id;
    std::vector<int> by_slot;
    world::FieldBounds bounds;

    Crowd() {
        for (int k = 0; k < 3; ++k) {
            feint::motion::Placement p;
            p.position = {2.0f * k, 1.0f};
            by_id.push_back(*w.spawnAvatar(p, 13));
            by_slot.resize(by_id.back().index + 1, -1);
            by_slot[by_id.back().index] = k;
        }
        bounds.min = {-20.0f, -20.0f};
        bounds.max = {20.0f, 20.0f};
    }
    StreamIds ids() const { return {by_id, by_slot}; }
};

std::vector<RoomOutput> to(const std::vector<RoomOutput>& out, std::uint64_t session) {
    std::vector<RoomOutput> mine;
    for (const RoomOutput& o : out) {
        if (o.session == session) {
            mine.push_back(o);
        }
    }
    return mine;
}

}  // namespace

TEST_CASE(
    "RoomStream: the keyframes asked for in a tick go out at its flush, one of each "
    "version for every session that asked, none to a session closed since") {
    Crowd crowd;
    RoomStream stream(feint::test::library(), crowd.bounds, {});
    stream.open(1, 11, 7, false);
    stream.open(2, 12, 7, false);
    stream.open(3, 13, 5, false);
    stream.open(4, 14, 7, false);
    stream.keyframeDue(1, true);
    stream.keyframeDue(2, false);
    stream.keyframeDue(3, true);
    stream.keyframeDue(4, true);
    stream.close(4);
    REQUIRE(stream.take().empty());  // nothing before the flush

    int built = 0;
    stream.flushKeyframes(crowd.w, crowd.ids(), [&] {
        ++built;
        protocol::Keyframe k;
        k.time_ms = 100;
        return k;
    });
    CHECK(built == 2);  // versions 7 and 5
    const std::vector<RoomOutput> out = stream.take();
    const std::vector<RoomOutput> one = to(out, 1);
    const std::vector<RoomOutput> two = to(out, 2);
    const std::vector<RoomOutput> three = to(out, 3);
    REQUIRE(one.size() == 1);
    REQUIRE(two.size() == 1);
    REQUIRE(three.size() == 1);
    CHECK(to(out, 4).empty());
    CHECK(one[0].payload == two[0].payload);  // the same frame, not a copy
    CHECK(one[0].payload != three[0].payload);
    CHECK(one[0].keyframe);
    CHECK(one[0].joined);
    CHECK(one[0].version == 7);
    CHECK_FALSE(two[0].joined);
    CHECK(three[0].version == 5);
    CHECK_FALSE(one[0].own_stream);

    // Flushed once: the next flush sends nothing.
    stream.flushKeyframes(crowd.w, crowd.ids(), [&] { return protocol::Keyframe{}; });
    CHECK(stream.take().empty());
    CHECK(built == 2);
}

TEST_CASE("RoomStream: a keyframe starts a session's predicted poses over with a key frame") {
    Crowd crowd;
    RoomStream stream(feint::test::library(), crowd.bounds, {});
    stream.open(1, 11, 7, false);
    stream.find(1)->subscriptions.subscribe(protocol::SubscribePoses{30, {}}, crowd.w.time());
    const auto poses = [&](double t_s) {
        crowd.w.step(t_s - crowd.w.time());
        stream.sendPoses(crowd.w, crowd.ids(), static_cast<std::int64_t>(t_s * 1000.0));
        const std::vector<RoomOutput> out = stream.take();
        REQUIRE(out.size() == 1);
        CHECK(out[0].binary);
        CHECK(out[0].droppable);
        return *out[0].payload;
    };
    // A decoder that holds nothing takes a key frame only.
    const auto isKey = [](const std::string& frame) {
        protocol::PoseStreamDecoder fresh;
        return std::holds_alternative<protocol::PoseStreamFrame>(fresh.decode(frame));
    };
    CHECK(isKey(poses(0.1)));
    CHECK_FALSE(isKey(poses(0.2)));
    stream.keyframeDue(1, false);
    stream.flushKeyframes(crowd.w, crowd.ids(), [] { return protocol::Keyframe{}; });
    CHECK(stream.take().size() == 1);
    CHECK(isKey(poses(0.3)));
    CHECK_FALSE(isKey(poses(0.4)));
}

TEST_CASE(
    "RoomStream: a session with an interest holds the whole room from its keyframe, then "
    "its own frames drop what is far from where it looks") {
    Crowd crowd;
    feint::sim::StreamRules rules;
    rules.interest_m = 1.0;  // kept until 6 m away: from x = -5.5, the first avatar only
    RoomStream stream(feint::test::library(), crowd.bounds, rules);
    stream.open(1, 11, 7, true);   // a shooter of version 7: its own stream
    stream.open(2, 12, 7, false);  // a spectator: the broadcasts
    stream.keyframeDue(1, true);
    stream.keyframeDue(2, true);
    stream.flushKeyframes(crowd.w, crowd.ids(), [] { return protocol::Keyframe{}; });
    const std::vector<RoomOutput> joined = stream.take();
    REQUIRE(to(joined, 1).size() == 1);
    CHECK(to(joined, 1)[0].own_stream);
    CHECK_FALSE(to(joined, 2)[0].own_stream);
    CHECK(stream.find(1)->interest.held() == 3);

    int asked = 0;
    crowd.w.step(1.0 / 60.0);
    stream.publishTick(
        crowd.w, protocol::Events{}, {}, {}, {}, crowd.ids(),
        [](world::AvatarHandle) { return std::nullopt; },
        [&](std::uint64_t session) -> std::optional<glm::vec2> {
            ++asked;
            CHECK(session == 1);
            return glm::vec2(-5.5f, 1.0f);
        },
        17);
    CHECK(asked == 1);  // only the session with an interest looks from somewhere
    CHECK(stream.find(1)->interest.held() == 1);
    CHECK(stream.find(1)->interest.holds(0));
    CHECK_FALSE(stream.find(1)->interest.holds(1));
    CHECK_FALSE(stream.find(1)->interest.holds(2));
    // The far avatars' removal goes to the shooter alone; the spectator's tick is a broadcast.
    const std::vector<RoomOutput> tick = stream.take();
    const std::vector<RoomOutput> own = to(tick, 1);
    REQUIRE_FALSE(own.empty());
    CHECK(own.back().payload->find("\"far\"") != std::string::npos);
    CHECK(to(tick, 2).empty());
}
