// The segment stream of the real feint-server over real sockets: at a size one message cannot
// hold (a room of 5000 avatars, filled by an operator under a spectator's eyes, and joined), and
// version 3's continuations against version 2's segment tuples, and version 5's rocket frames
// against version 4's rocket events.

#include "TestPaths.h"

#include "ServerProcess.h"
#include "TestClient.h"

#include "protocol/ContinuationCodec.h"
#include "protocol/JsonCodec.h"
#include "protocol/PoseCodec.h"
#include "protocol/PoseStreamCodec.h"
#include "protocol/RocketCodec.h"

#include <catch2/catch.hpp>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <chrono>
#include <fstream>
#include <map>
#include <set>
#include <tuple>
#include <vector>

using feint::test::ServerProcess;
using feint::test::TestClient;
using nlohmann::json;

namespace {

const std::string kRoom = "stream_crowd";
constexpr int kBuilt = 4000;   // avatars the room starts with
constexpr int kFilled = 5000;  // avatars after the operator's fill

/// quiet_field grown to kBuilt avatars a metre apart, with slots for kFilled; written next to
/// the test (its working directory is the build tree's).
std::string writeScenario() {
    std::ifstream in(std::string(FEINT_SCENARIOS_DIR) + "/rooms/quiet_field.json");
    json room = json::parse(in);
    room["name"] = kRoom;
    room["description"] = "A crowd larger than one keyframe holds, for the stream's split tests.";
    room["avatars"] = {{"count", kBuilt}, {"max", kFilled}, {"spacing_m", 1.0}, {"health", 100}};
    room["budget"] = {{"nodes_per_tick", 2}};
    const std::string path = kRoom + ".json";
    std::ofstream(path) << room.dump(1);
    return path;
}

json hello2(const std::string& role) {
    json h = {{"type", "hello"}, {"v", json::array({1, 2})}, {"role", role}, {"room", kRoom}};
    if (role == "operator") {
        h["token"] = "t";
    }
    return h;
}

/// Decodes a frame with the C++ codec, as a client does; the error if it refuses it.
std::string refusal(const std::string& frame) {
    const feint::protocol::ServerDecodeResult r = feint::protocol::decodeServerMessage(frame);
    if (const auto* e = std::get_if<feint::protocol::ProtocolError>(&r)) {
        return e->code + " at " + e->field;
    }
    return "";
}

/// What one keyframe, whole or in parts, told a client.
struct Joined {
    std::map<int, int> segments_of;  // avatar -> segments
    int parts = 0;
    std::set<std::int64_t> times;
};

/// Reads one keyframe (all its parts, in order) from frame `seen` on.
Joined readKeyframe(TestClient& c, std::size_t& seen) {
    Joined out;
    int expected_parts = 1;
    for (int part = 0; part < expected_parts; ++part) {
        const auto k = c.waitJson([](const json& j) { return j.value("type", "") == "keyframe"; },
                                  120.0, &seen);
        REQUIRE(k);
        INFO("keyframe part " << part);
        CHECK(refusal(k->dump()).empty());
        if (part == 0) {
            expected_parts = k->value("parts", 1);
        }
        CHECK(k->value("part", 0) == part);
        CHECK(k->value("parts", 1) == expected_parts);
        CHECK((*k)["avatars"].size() <= 1024);
        std::set<int> here;
        for (const json& a : (*k)["avatars"]) {
            CHECK(out.segments_of.count(a["a"].get<int>()) == 0);  // each avatar once
            out.segments_of[a["a"].get<int>()] = 0;
            here.insert(a["a"].get<int>());
        }
        if (k->contains("seg")) {
            CHECK((*k)["seg"].size() <= 4096);
            for (const json& s : (*k)["seg"]) {
                CHECK(here.count(s[0].get<int>()) == 1);  // with its avatar's part
                ++out.segments_of[s[0].get<int>()];
            }
        }
        out.times.insert((*k)["t"].get<std::int64_t>());
        ++out.parts;
    }
    return out;
}

}  // namespace

TEST_CASE("Stream: 5000 avatars, filled in one tick, reach a watcher and a joiner whole") {
    ServerProcess server(
        {"--scenario", writeScenario(), "--planner-threads", "1", "--operator-token", "t"});

    // A watcher of the built room: 4000 avatars, more than one keyframe message holds.
    TestClient watcher(server.wsUrl());
    std::size_t watcher_seen = 0;
    watcher.send(hello2("spectator"));
    REQUIRE(watcher.waitType("welcome", 60.0));
    const Joined built = readKeyframe(watcher, watcher_seen);
    CHECK(built.parts == 4);
    CHECK(built.times.size() == 1);
    CHECK(built.segments_of.size() == static_cast<std::size_t>(kBuilt));

    // The operator fills the room up to 5000 in one tick: 1000 spawns, each with its segments.
    TestClient op(server.wsUrl());
    op.send(hello2("operator"));
    REQUIRE(op.waitType("welcome", 60.0));
    op.send({{"type", "op_fill"}, {"token", "t"}, {"room", kRoom}, {"n", kFilled}});
    const auto filled = op.waitType("op_ok", 120.0);
    REQUIRE(filled);
    REQUIRE((*filled)["a"].size() == static_cast<std::size_t>(kFilled - kBuilt));

    // The watcher hears of every new avatar and its first segment, in events messages that
    // each fit the protocol's lists (its codec refuses any that does not).
    std::set<int> spawned;
    std::set<int> with_segment;
    while (spawned.size() < static_cast<std::size_t>(kFilled - kBuilt) ||
           with_segment.size() < static_cast<std::size_t>(kFilled - kBuilt)) {
        const auto ev = watcher.waitJson(
            [](const json& j) { return j.value("type", "") == "events"; }, 120.0, &watcher_seen);
        REQUIRE(ev);
        REQUIRE(refusal(ev->dump()).empty());
        for (const json& s : ev->value("spawn", json::array())) {
            spawned.insert(s["a"].get<int>());
        }
        for (const json& s : ev->value("seg", json::array())) {
            if (s[0].get<int>() >= kBuilt) {
                with_segment.insert(s[0].get<int>());
            }
        }
    }
    CHECK(*spawned.begin() == kBuilt);
    CHECK(*spawned.rbegin() == kFilled - 1);

    // A joiner gets every avatar, each with its segments, in parts of one time.
    TestClient joiner(server.wsUrl());
    std::size_t joiner_seen = 0;
    joiner.send(hello2("spectator"));
    const auto welcome = joiner.waitType("welcome", 60.0);
    REQUIRE(welcome);
    CHECK((*welcome)["v"] == 2);
    const Joined all = readKeyframe(joiner, joiner_seen);
    CHECK(all.parts == 5);
    CHECK(all.times.size() == 1);
    REQUIRE(all.segments_of.size() == static_cast<std::size_t>(kFilled));
    CHECK(all.segments_of.begin()->first == 0);
    CHECK(all.segments_of.rbegin()->first == kFilled - 1);
    int without = 0;
    for (const auto& [a, n] : all.segments_of) {
        without += n == 0 ? 1 : 0;
    }
    CHECK(without == 0);
    CHECK(joiner.open());
    CHECK(server.stop() == 0);
}

namespace {

/// A segment as both versions name it: (server time t, avatar, clip, dt).
using Named = std::tuple<std::int64_t, int, int, int>;

/// What a spectator of `version` heard in the ticks after its keyframe, up to `until_ms`: the
/// segments it was sent, as tuples and (version 3) as continuations, with where each tick's
/// frames stood in its stream.
struct Heard {
    std::multiset<Named> tuples;
    std::multiset<Named> continuations;
    std::set<std::int64_t> ticks;                         // events or continuation times
    std::map<std::int64_t, std::size_t> first_events;     // t -> index of its first events
    std::map<std::int64_t, std::size_t> continuation_at;  // t -> index of its frame
    int refused = 0;
};

Heard listen(TestClient& c, std::int64_t from_ms, std::int64_t until_ms) {
    Heard h;
    std::size_t seen = 0;
    bool done = false;
    while (!done) {
        REQUIRE(c.waitFor([&] { return c.frameCountLocked() > seen; }, 20.0));
        const std::vector<TestClient::Frame> frames = c.framesFrom(seen);
        for (const TestClient::Frame& f : frames) {
            const std::size_t index = seen++;
            std::int64_t t = 0;
            if (f.binary) {
                const auto r = feint::protocol::decodeContinuations(f.payload);
                const auto* frame = std::get_if<feint::protocol::ContinuationFrame>(&r);
                if (frame == nullptr) {
                    ++h.refused;
                    continue;
                }
                t = frame->time_ms;
                if (t <= from_ms || t > until_ms) {
                    done = done || t > until_ms;
                    continue;
                }
                h.continuation_at[t] = index;
                for (const auto& k : frame->continuations) {
                    h.continuations.insert({t, k.avatar, k.clip, k.start_offset_ms});
                }
            } else {
                const json j = json::parse(f.payload);
                if (j.value("type", "") != "events") {
                    continue;
                }
                if (!refusal(f.payload).empty()) {
                    ++h.refused;
                }
                t = j["t"].get<std::int64_t>();
                if (t <= from_ms || t > until_ms) {
                    done = done || t > until_ms;
                    continue;
                }
                h.first_events.emplace(t, index);
                for (const json& s : j.value("seg", json::array())) {
                    h.tuples.insert({t, s[0].get<int>(), s[1].get<int>(), s[2].get<int>()});
                }
            }
            h.ticks.insert(t);
        }
    }
    return h;
}

}  // namespace

TEST_CASE(
    "Stream: version 3 sends version 2's segments as continuations, before each tick's "
    "events") {
    // The exits graph: pieces that go on (left out by both versions) and transitions from the
    // middle of clips, continued after implicit pieces.
    ServerProcess server(
        {"--scenario", "arena_crowd", "--motion-graph", "exits", "--planner-threads", "1"});
    TestClient v2(server.wsUrl());
    TestClient v3(server.wsUrl());
    v2.send({{"type", "hello"}, {"v", 2}, {"role", "spectator"}, {"room", "arena_crowd"}});
    v3.send({{"type", "hello"},
             {"v", json::array({1, 2, 3})},
             {"role", "spectator"},
             {"room", "arena_crowd"}});
    const auto w2 = v2.waitType("welcome");
    const auto w3 = v3.waitType("welcome");
    REQUIRE(w2);
    REQUIRE(w3);
    CHECK((*w2)["v"] == 2);
    CHECK((*w3)["v"] == 3);
    const auto k2 = v2.waitType("keyframe");
    const auto k3 = v3.waitType("keyframe");
    REQUIRE(k2);
    REQUIRE(k3);
    // Three seconds of the stream that both were joined for.
    const std::int64_t from =
        std::max((*k2)["t"].get<std::int64_t>(), (*k3)["t"].get<std::int64_t>());
    const std::int64_t until = from + 3000;
    const Heard h2 = listen(v2, from, until);
    const Heard h3 = listen(v3, from, until);
    CHECK(h2.refused == 0);
    CHECK(h3.refused == 0);
    CHECK(h2.continuations.empty());
    // Nothing spawns in these seconds: every segment of version 2 continues one before it.
    CHECK(h3.tuples.empty());
    CHECK(h3.continuations.size() > 20);
    CHECK(h3.continuations == h2.tuples);
    // Each tick's continuations come before its events.
    for (const auto& [t, at] : h3.continuation_at) {
        auto it = h3.first_events.find(t);
        if (it != h3.first_events.end()) {
            CHECK(at < it->second);
        }
    }
}

namespace {

/// A tick's rocket events as one client heard them: (t, rocket) of launches, (t, rocket, how,
/// avatar) of ends, (t, avatar) -> its last health.
struct HeardRockets {
    std::set<std::tuple<std::int64_t, int>> launches;
    std::set<std::tuple<std::int64_t, int, std::string, int>> ends;
    std::map<std::tuple<std::int64_t, int>, double> health;
    std::map<std::int64_t, std::size_t> frame_at;         // t -> index of its rocket frame
    std::map<std::int64_t, std::size_t> continuation_at;  // t -> index of its continuation frame
    std::map<std::int64_t, std::size_t> first_events;     // t -> index of its first events
    int json_rocket_lists = 0;  // events messages of version 5 that still carry launch/end/hp
    int refused = 0;
};

void heardRocketEvents(HeardRockets& h, std::int64_t t, const json& launched, const json& ended,
                       const json& health) {
    for (const json& l : launched) {
        h.launches.insert({t, l["rocket"].get<int>()});
    }
    for (const json& e : ended) {
        h.ends.insert(
            {t, e["rocket"].get<int>(), e["outcome"].get<std::string>(), e.value("avatar", -1)});
    }
    for (const json& hp : health) {
        h.health[{t, hp["avatar"].get<int>()}] = hp["health"].get<double>();
    }
}

HeardRockets listenRockets(TestClient& c, std::int64_t from_ms, std::int64_t until_ms) {
    HeardRockets h;
    std::size_t seen = 0;
    bool done = false;
    while (!done) {
        REQUIRE(c.waitFor([&] { return c.frameCountLocked() > seen; }, 20.0));
        for (const TestClient::Frame& f : c.framesFrom(seen)) {
            const std::size_t index = seen++;
            if (f.binary && feint::protocol::binaryFrameKind(f.payload) == 2) {
                const auto r = feint::protocol::decodeContinuations(f.payload);
                if (const auto* frame = std::get_if<feint::protocol::ContinuationFrame>(&r)) {
                    h.continuation_at[frame->time_ms] = index;
                } else {
                    ++h.refused;
                }
                continue;
            }
            std::int64_t t = 0;
            json meaning;
            if (f.binary) {
                const auto r = feint::protocol::decodeRockets(f.payload);
                const auto* frame = std::get_if<feint::protocol::RocketFrame>(&r);
                if (frame == nullptr) {
                    ++h.refused;
                    continue;
                }
                t = frame->time_ms;
                h.frame_at[t] = index;
                meaning = feint::protocol::toMeaning(*frame);
            } else {
                const auto r = feint::protocol::decodeServerMessage(f.payload);
                const auto* message = std::get_if<feint::protocol::ServerMessage>(&r);
                if (message == nullptr) {
                    ++h.refused;
                    continue;
                }
                if (std::get_if<feint::protocol::Events>(message) == nullptr) {
                    continue;
                }
                meaning = feint::protocol::toMeaning(*message);
                t = meaning["time_ms"].get<std::int64_t>();
                h.first_events.emplace(t, index);
            }
            if (t <= from_ms || t > until_ms) {
                done = done || t > until_ms;
                continue;
            }
            if (!f.binary && (!meaning["launched"].empty() || !meaning["ended"].empty() ||
                              !meaning["health"].empty())) {
                ++h.json_rocket_lists;
            }
            heardRocketEvents(h, t, meaning["launched"], meaning["ended"], meaning["health"]);
        }
    }
    return h;
}

}  // namespace

TEST_CASE(
    "Stream: version 5 sends a tick's launches, ends and health in a rocket frame, between its "
    "continuations and its events") {
    // arena_crowd's launchers fire about a rocket a second at its avatars.
    ServerProcess server({"--scenario", "arena_crowd", "--planner-threads", "1"});
    TestClient v4(server.wsUrl());
    TestClient v5(server.wsUrl());
    v4.send({{"type", "hello"}, {"v", 4}, {"role", "spectator"}, {"room", "arena_crowd"}});
    v5.send({{"type", "hello"},
             {"v", json::array({1, 2, 3, 4, 5})},
             {"role", "spectator"},
             {"room", "arena_crowd"}});
    const auto w4 = v4.waitType("welcome");
    const auto w5 = v5.waitType("welcome");
    REQUIRE(w4);
    REQUIRE(w5);
    CHECK((*w4)["v"] == 4);
    CHECK((*w5)["v"] == 5);
    const auto k4 = v4.waitType("keyframe");
    const auto k5 = v5.waitType("keyframe");
    REQUIRE(k4);
    REQUIRE(k5);
    const std::int64_t from =
        std::max((*k4)["t"].get<std::int64_t>(), (*k5)["t"].get<std::int64_t>());
    const std::int64_t until = from + 8000;
    const HeardRockets h4 = listenRockets(v4, from, until);
    const HeardRockets h5 = listenRockets(v5, from, until);
    CHECK(h4.refused == 0);
    CHECK(h5.refused == 0);
    CHECK(h4.frame_at.empty());
    CHECK(h5.json_rocket_lists == 0);
    CHECK(h4.launches.size() >= 3);
    CHECK(h4.ends.size() >= 2);
    // The same events, tick by tick; version 4's several health changes of one avatar in a
    // tick are its last.
    CHECK(h5.launches == h4.launches);
    CHECK(h5.ends == h4.ends);
    CHECK(h5.health == h4.health);
    // Each rocket frame after its tick's continuations and before its events.
    for (const auto& [t, at] : h5.frame_at) {
        if (const auto c = h5.continuation_at.find(t); c != h5.continuation_at.end()) {
            CHECK(c->second < at);
        }
        if (const auto e = h5.first_events.find(t); e != h5.first_events.end()) {
            CHECK(at < e->second);
        }
    }
}

namespace {

const std::string kInterestRoom = "interest_crowd";
constexpr double kInterestM = 10.0;
constexpr int kInterestAvatars = 64;

/// quiet_field with 400 avatars 3 m apart (about 60 m across), interest within 10 m, 64 at most.
std::string writeInterestScenario(double budget_bytes_per_s = 0.0) {
    std::ifstream in(std::string(FEINT_SCENARIOS_DIR) + "/rooms/quiet_field.json");
    json room = json::parse(in);
    room["name"] = kInterestRoom;
    room["description"] = "A crowd wider than a client's interest, for the interest tests.";
    room["avatars"] = {{"count", 400}, {"spacing_m", 3.0}, {"health", 100}};
    room["budget"] = {{"nodes_per_tick", 2}};
    room["stream"] = {{"interest_m", kInterestM},
                      {"interest_avatars", kInterestAvatars},
                      {"interest_bytes_per_s", budget_bytes_per_s}};
    const std::string path = kInterestRoom + (budget_bytes_per_s > 0.0 ? "_budget" : "") + ".json";
    std::ofstream(path) << room.dump(1);
    return path;
}

/// Where each avatar of a keyframe stands: the start of the segment it plays (the last one
/// started by the keyframe's time).
std::map<int, glm::vec2> keyframePositions(const json& keyframe) {
    std::map<int, std::pair<int, glm::vec2>> best;  // avatar -> (dt, position)
    for (const json& s : keyframe.value("seg", json::array())) {
        const int a = s[0].get<int>();
        const int dt = s[2].get<int>();
        const glm::vec2 p(s[3].get<float>() / 1000.0f, s[4].get<float>() / 1000.0f);
        auto it = best.find(a);
        if (it == best.end() || (dt <= 0 && (it->second.first > 0 || dt > it->second.first))) {
            best[a] = {dt, p};
        }
    }
    std::map<int, glm::vec2> out;
    for (const auto& [a, e] : best) {
        out[a] = e.second;
    }
    return out;
}

/// Follows a client's stream as a client of protocol 6 holds avatars: the keyframe's, then
/// spawns and `far`. Every segment, continuation, health change or knockout must be of an
/// avatar held by then; an avatar that comes in must bring its segments.
struct Holding {
    std::set<int> held;
    int errors = 0;
    std::vector<std::string> first_errors;
    int far = 0;
    std::vector<std::pair<std::int64_t, std::set<int>>> after_far;  // (t, held) at each far
    std::map<int, glm::vec2> entered;                               // avatar -> where it came in
    std::size_t bytes = 0;

    void error(const std::string& what) {
        ++errors;
        if (first_errors.size() < 5) {
            first_errors.push_back(what);
        }
    }
    void expectHeld(int a, const char* what) {
        if (held.count(a) == 0) {
            error(std::string(what) + " of avatar " + std::to_string(a) + ", not held");
        }
    }
};

void follow(TestClient& c, Holding& h, std::size_t& seen, std::int64_t until_ms) {
    bool done = false;
    while (!done) {
        REQUIRE(c.waitFor([&] { return c.frameCountLocked() > seen; }, 20.0));
        for (const TestClient::Frame& f : c.framesFrom(seen)) {
            ++seen;
            h.bytes += f.payload.size();
            if (f.binary && feint::protocol::binaryFrameKind(f.payload) == 2) {
                const auto r = feint::protocol::decodeContinuations(f.payload);
                const auto* frame = std::get_if<feint::protocol::ContinuationFrame>(&r);
                REQUIRE(frame != nullptr);
                done = done || frame->time_ms > until_ms;
                for (const auto& k : frame->continuations) {
                    h.expectHeld(k.avatar, "a continuation");
                }
                continue;
            }
            if (f.binary) {
                const auto r = feint::protocol::decodeRockets(f.payload);
                const auto* frame = std::get_if<feint::protocol::RocketFrame>(&r);
                REQUIRE(frame != nullptr);
                for (const auto& hp : frame->health) {
                    h.expectHeld(hp.avatar, "a health change");
                }
                continue;
            }
            REQUIRE(refusal(f.payload).empty());
            const json j = json::parse(f.payload);
            if (j.value("type", "") != "events") {
                continue;
            }
            const std::int64_t t = j["t"].get<std::int64_t>();
            done = done || t > until_ms;
            std::map<int, glm::vec2> brought;  // this message's segments, by avatar
            for (const json& s : j.value("seg", json::array())) {
                brought[s[0].get<int>()] = {s[3].get<float>() / 1000.0f,
                                            s[4].get<float>() / 1000.0f};
            }
            for (const json& a : j.value("spawn", json::array())) {
                const int id = a["a"].get<int>();
                if (h.held.count(id) == 0) {
                    if (brought.count(id) == 0) {
                        h.error("avatar " + std::to_string(id) + " came in without segments");
                    } else {
                        h.entered[id] = brought[id];
                    }
                    h.held.insert(id);
                }
            }
            for (const auto& [id, p] : brought) {
                h.expectHeld(id, "a segment");
            }
            for (const json& k : j.value("ko", json::array())) {
                h.expectHeld(k["a"].get<int>(), "a knockout");
            }
            for (const json& a : j.value("rm", json::array())) {
                h.held.erase(a.get<int>());
            }
            if (j.contains("far")) {
                for (const json& a : j["far"]) {
                    h.expectHeld(a.get<int>(), "far");
                    h.held.erase(a.get<int>());
                    ++h.far;
                }
                h.after_far.emplace_back(t, h.held);
            }
        }
    }
}

json helloAs(const std::string& role, int version) {
    return {{"type", "hello"}, {"v", version}, {"role", role}, {"room", kInterestRoom}};
}

}  // namespace

TEST_CASE(
    "Stream: a pilot and a shooter of version 6 get the avatars around them; a spectator the "
    "whole room") {
    ServerProcess server(
        {"--scenario", writeInterestScenario(), "--planner-threads", "1", "--seed", "3"});
    TestClient pilot(server.wsUrl());
    TestClient shooter(server.wsUrl());
    TestClient watcher(server.wsUrl());
    json pilot_hello = helloAs("pilot", 6);
    pilot_hello["a"] = 210;
    pilot.send(pilot_hello);
    shooter.send(helloAs("shooter", 6));
    watcher.send(helloAs("spectator", 6));
    for (TestClient* c : {&pilot, &shooter, &watcher}) {
        const auto w = c->waitType("welcome", 60.0);
        REQUIRE(w);
        CHECK((*w)["v"] == 6);
    }
    std::size_t pilot_seen = 0;
    std::size_t shooter_seen = 0;
    std::size_t watcher_seen = 0;
    const auto kp = pilot.waitJson([](const json& j) { return j.value("type", "") == "keyframe"; },
                                   60.0, &pilot_seen);
    const auto ks = shooter.waitJson(
        [](const json& j) { return j.value("type", "") == "keyframe"; }, 60.0, &shooter_seen);
    const auto kw = watcher.waitJson(
        [](const json& j) { return j.value("type", "") == "keyframe"; }, 60.0, &watcher_seen);
    REQUIRE(kp);
    REQUIRE(ks);
    REQUIRE(kw);
    REQUIRE(!kp->contains("parts"));  // 400 avatars: one keyframe
    const std::map<int, glm::vec2> at = keyframePositions(*kp);
    REQUIRE(at.size() == 400);
    REQUIRE(at.count(210) == 1);
    Holding hp;
    Holding hs;
    Holding hw;
    for (const auto& [a, p] : at) {
        hp.held.insert(a);
        hs.held.insert(a);
        hw.held.insert(a);
    }
    // The shooter looks from one corner of the crowd, then from its middle.
    glm::vec2 lo(1e9f);
    glm::vec2 hi(-1e9f);
    for (const auto& [a, p] : at) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::vec2 corner = lo;
    const glm::vec2 middle = 0.5f * (lo + hi);
    shooter.send({{"type", "cam"},
                  {"seq", 1},
                  {"p", {std::lround(corner.x * 1000), 1600, std::lround(corner.y * 1000)}},
                  {"yaw", 0},
                  {"pitch", 0}});
    const std::int64_t t0 = (*kp)["t"].get<std::int64_t>();
    follow(pilot, hp, pilot_seen, t0 + 3000);
    follow(shooter, hs, shooter_seen, t0 + 1500);
    shooter.send({{"type", "cam"},
                  {"seq", 2},
                  {"p", {std::lround(middle.x * 1000), 1600, std::lround(middle.y * 1000)}},
                  {"yaw", 0},
                  {"pitch", 0}});
    const std::size_t entered_before = hs.entered.size();
    follow(shooter, hs, shooter_seen, t0 + 4000);
    follow(watcher, hw, watcher_seen, t0 + 3000);

    INFO("pilot: " << (hp.first_errors.empty() ? "" : hp.first_errors.front()));
    INFO("shooter: " << (hs.first_errors.empty() ? "" : hs.first_errors.front()));
    CHECK(hp.errors == 0);
    CHECK(hs.errors == 0);
    CHECK(hw.errors == 0);
    // The pilot: its keyframe's crowd narrowed to those near its avatar, in the first far.
    REQUIRE(!hp.after_far.empty());
    const std::set<int>& near = hp.after_far.front().second;
    CHECK(hp.far >= 300);
    CHECK(near.size() <= static_cast<std::size_t>(kInterestAvatars));
    const glm::vec2 me = at.at(210);
    int should = 0;
    for (const auto& [a, p] : at) {
        const float d = glm::length(p - me);
        if (near.count(a) != 0) {
            CHECK(d < kInterestM + 5.0 + 2.0);  // within keep_m, and its walk since
        } else if (d < kInterestM - 2.0) {
            ++should;
        }
    }
    CHECK(should == 0);  // every avatar well within the radius is held
    CHECK(near.count(210) == 1);
    for (const auto& [t, held] : hp.after_far) {
        CHECK(held.size() <= static_cast<std::size_t>(kInterestAvatars));
    }
    // The shooter: avatars came into its view as it moved, where it looks.
    CHECK(hs.entered.size() > entered_before + 10);
    for (const auto& [a, p] : hs.entered) {
        CHECK(glm::length(p - middle) < kInterestM + 2.0);
    }
    // The spectator: the whole room, nothing far; the pilot's stream a fraction of it.
    CHECK(hw.far == 0);
    CHECK(hw.held.size() == 400);
    INFO("pilot " << hp.bytes << " B, spectator " << hw.bytes << " B over 3 s (about 1:4 here)");
    CHECK(hp.bytes * 2 < hw.bytes);
}

TEST_CASE(
    "Stream: a pilot of version 6 whose stream costs more than its budget gets fewer avatars") {
    // 100 B/s: less than the 64 nearest avatars cost, even standing.
    ServerProcess server(
        {"--scenario", writeInterestScenario(100.0), "--planner-threads", "1", "--seed", "3"});
    TestClient pilot(server.wsUrl());
    json hello = helloAs("pilot", 6);
    hello["a"] = 210;
    pilot.send(hello);
    std::size_t seen = 0;
    const auto k = pilot.waitJson([](const json& j) { return j.value("type", "") == "keyframe"; },
                                  60.0, &seen);
    REQUIRE(k);
    const std::map<int, glm::vec2> at = keyframePositions(*k);
    Holding h;
    for (const auto& [a, p] : at) {
        h.held.insert(a);
    }
    follow(pilot, h, seen, (*k)["t"].get<std::int64_t>() + 6000);
    INFO((h.first_errors.empty() ? "" : h.first_errors.front()));
    CHECK(h.errors == 0);
    // From the 64 of its cap down toward the budget's floor (16), the nearest kept.
    REQUIRE(h.after_far.size() >= 2);
    CHECK(h.after_far.front().second.size() > 32);
    CHECK(h.held.size() < 32);
    CHECK(h.held.size() >= 16);
    CHECK(h.held.count(210) == 1);
    for (const int a : h.held) {
        CHECK(glm::length(at.at(a) - at.at(210)) < kInterestM);
    }
}

namespace {

/// The binary frames a client holds of one kind (byte 1) and format (byte 2) after its frame
/// `after` (all: -1), in order, with the index of each among all its frames.
std::vector<std::pair<std::size_t, std::string>> binaryFramesOf(TestClient& c, int kind, int format,
                                                                long after = -1) {
    std::vector<std::pair<std::size_t, std::string>> out;
    const auto frames = c.framesFrom(0);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const std::string& p = frames[i].payload;
        if (static_cast<long>(i) > after && frames[i].binary && p.size() > 2 && p[1] == kind &&
            p[2] == format) {
            out.emplace_back(i, p);
        }
    }
    return out;
}

/// binaryFramesOf once there are at least n of them, or when timeout_s has passed.
std::vector<std::pair<std::size_t, std::string>> waitBinaryFrames(TestClient& c, int kind,
                                                                  int format, std::size_t n,
                                                                  long after, double timeout_s) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
        auto frames = binaryFramesOf(c, kind, format, after);
        const auto left =
            std::chrono::duration<double>(deadline - std::chrono::steady_clock::now());
        if (frames.size() >= n || left.count() <= 0.0) {
            return frames;
        }
        const std::size_t count = c.frameCount();
        c.waitFor([&] { return c.frameCountLocked() > count; }, left.count());
    }
}

}  // namespace

TEST_CASE(
    "Stream: a spectator of version 7 gets its sampled poses as predicted frames of at most 32 "
    "bytes an avatar, a key frame again after the room's reset") {
    ServerProcess server(
        {"--scenario", "arena_crowd", "--planner-threads", "1", "--operator-token", "t"});
    TestClient v7(server.wsUrl());
    TestClient v6(server.wsUrl());
    v7.send({{"type", "hello"}, {"v", 7}, {"role", "spectator"}, {"room", "arena_crowd"}});
    v6.send({{"type", "hello"}, {"v", 6}, {"role", "spectator"}, {"room", "arena_crowd"}});
    for (TestClient* c : {&v7, &v6}) {
        REQUIRE(c->waitType("keyframe", 30.0));
        c->send({{"type", "sub_pose"}, {"hz", 10}});
    }
    constexpr std::size_t kFrames = 40;
    const auto predicted = waitBinaryFrames(v7, 1, 2, kFrames, -1, 60.0);
    const auto sampled = waitBinaryFrames(v6, 1, 1, kFrames, -1, 60.0);
    REQUIRE(predicted.size() >= kFrames);
    REQUIRE(sampled.size() >= kFrames);
    CHECK(binaryFramesOf(v7, 1, 1).empty());  // version 7 gets format 2 only

    feint::protocol::PoseStreamDecoder decoder;
    std::size_t bytes = 0;
    std::size_t records = 0;
    for (std::size_t i = 0; i < predicted.size(); ++i) {
        const auto r = decoder.decode(predicted[i].second);
        const auto* e = std::get_if<feint::protocol::ProtocolError>(&r);
        INFO("frame " << i << ": " << (e != nullptr ? e->code + " " + e->message : ""));
        REQUIRE(e == nullptr);
        const auto& frame = std::get<feint::protocol::PoseStreamFrame>(r);
        CHECK(frame.key == (i == 0));
        CHECK(frame.seq == i);
        CHECK(frame.avatars.size() == 12);
        if (!frame.key) {
            bytes += predicted[i].second.size();
            records += frame.avatars.size();
        }
    }
    const double per_avatar = static_cast<double>(bytes) / static_cast<double>(records);
    INFO("predicted: " << per_avatar << " bytes an avatar (frame header included)");
    CHECK(per_avatar <= 32.0);
    for (const auto& [index, frame] : sampled) {
        const auto r = feint::protocol::decodePoseSnapshot(frame);
        REQUIRE(std::holds_alternative<feint::protocol::PoseSnapshot>(r));
        CHECK(frame.size() ==
              feint::protocol::kPoseHeaderBytes + 12 * feint::protocol::kPoseAvatarBytes);
    }

    // The operator's reset sends every session a keyframe: the next pose frame is a key frame.
    const std::size_t before_reset = v7.frameCount();
    TestClient op(server.wsUrl());
    op.send({{"type", "hello"},
             {"v", 7},
             {"role", "operator"},
             {"room", "arena_crowd"},
             {"token", "t"}});
    REQUIRE(op.waitType("welcome"));
    op.send({{"type", "op_reset"}, {"token", "t"}, {"room", "arena_crowd"}});
    std::size_t seen = before_reset;
    REQUIRE(
        v7.waitJson([](const json& j) { return j.value("type", "") == "keyframe"; }, 30.0, &seen));
    const std::size_t reset_at = seen - 1;
    const auto after = waitBinaryFrames(v7, 1, 2, 3, static_cast<long>(reset_at), 30.0);
    REQUIRE(after.size() >= 3);
    // Frames sent before the keyframe still follow the chain; the decoder takes them in order.
    for (const auto& f : binaryFramesOf(v7, 1, 2)) {
        if (f.first > predicted.back().first && f.first < reset_at) {
            REQUIRE(
                std::holds_alternative<feint::protocol::PoseStreamFrame>(decoder.decode(f.second)));
        }
    }
    for (std::size_t i = 0; i < after.size(); ++i) {
        const auto r = decoder.decode(after[i].second);
        REQUIRE(std::holds_alternative<feint::protocol::PoseStreamFrame>(r));
        CHECK(std::get<feint::protocol::PoseStreamFrame>(r).key == (i == 0));
    }
    CHECK(server.stop() == 0);
}
