#include "VectorFiles.h"
#include "protocol/ContinuationCodec.h"
#include "protocol/JsonCodec.h"
#include "protocol/PoseCodec.h"
#include "protocol/PoseStreamCodec.h"
#include "protocol/RocketCodec.h"

#include <catch2/catch.hpp>

using namespace feint::protocol;
using feint::protocol::test::base64Decode;
using feint::protocol::test::loadVectors;
using feint::protocol::test::sameMeaning;

namespace {

// Checks one JSON vector with the decoder, encoder and meaning functions of one direction.
template <class Decode, class FromMeaning>
void checkJsonVector(const nlohmann::json& vector, Decode decode, FromMeaning fromMeaning) {
    INFO(vector["name"].get<std::string>());
    const auto result = decode(vector["encoded"].template get<std::string>());
    if (!vector["valid"].get<bool>()) {
        const auto* error = std::get_if<ProtocolError>(&result);
        REQUIRE(error != nullptr);
        CHECK(error->code == vector["error"]["code"]);
        CHECK(error->field == vector["error"]["field"]);
        CHECK_FALSE(error->message.empty());
        return;
    }
    const auto* error = std::get_if<ProtocolError>(&result);
    REQUIRE(error == nullptr);
    const auto& message = std::get<0>(result);
    INFO("meaning: " << toMeaning(message).dump());
    CHECK(toMeaning(message) == vector["decoded"]);
    // encode(decoded) decodes to the same meaning again.
    const auto rebuilt = fromMeaning(vector["decoded"]);
    REQUIRE(std::get_if<ProtocolError>(&rebuilt) == nullptr);
    const std::string text = encode(std::get<0>(rebuilt));
    INFO("re-encoded: " << text);
    const auto again = decode(text);
    REQUIRE(std::get_if<ProtocolError>(&again) == nullptr);
    CHECK(toMeaning(std::get<0>(again)) == vector["decoded"]);
}

}  // namespace

TEST_CASE("every client vector decodes to its meaning or to its error", "[protocol]") {
    const auto vectors = loadVectors("client.json");
    REQUIRE(vectors.size() > 20);
    for (const auto& vector : vectors) {
        checkJsonVector(
            vector, [](const std::string& t) { return decodeClientMessage(t); },
            [](const nlohmann::json& m) { return clientMessageFromMeaning(m); });
    }
}

TEST_CASE("every server vector decodes to its meaning or to its error", "[protocol]") {
    const auto vectors = loadVectors("server.json");
    REQUIRE(vectors.size() > 10);
    for (const auto& vector : vectors) {
        checkJsonVector(
            vector, [](const std::string& t) { return decodeServerMessage(t); },
            [](const nlohmann::json& m) { return serverMessageFromMeaning(m); });
    }
}

TEST_CASE("every valid vector re-encodes as compact JSON with its fields in order", "[protocol]") {
    // The encoder writes text straight; it must be what the JSON library would print for the
    // same document: compact, keys in the order written, "type" first.
    auto check = [](const nlohmann::json& vector, const auto& message) {
        INFO(vector["name"].get<std::string>());
        const std::string text = encode(message);
        INFO(text);
        const nlohmann::ordered_json parsed = nlohmann::ordered_json::parse(text);
        CHECK(parsed.dump() == text);
        CHECK(parsed.begin().key() == "type");
    };
    for (const auto& vector : loadVectors("client.json")) {
        const auto m = decodeClientMessage(vector["encoded"].get<std::string>());
        if (const auto* message = std::get_if<0>(&m)) {
            check(vector, *message);
        }
    }
    for (const auto& vector : loadVectors("server.json")) {
        const auto m = decodeServerMessage(vector["encoded"].get<std::string>());
        if (const auto* message = std::get_if<0>(&m)) {
            check(vector, *message);
        }
    }
}

TEST_CASE("names with quotes, backslashes, controls and any bytes encode as valid JSON",
          "[protocol]") {
    Events events;
    events.time_ms = 5;
    const std::vector<std::string> names = {"plain",
                                            "say \"hi\"",
                                            "back\\slash",
                                            "tab\there",
                                            "caf\xC3\xA9",
                                            "bad\xFF"
                                            "byte"};
    for (const std::string& name : names) {
        events.joined.push_back({1, Role::Shooter, name});
    }
    const std::string text = encode(ServerMessage(events));
    INFO(text);
    const nlohmann::json parsed = nlohmann::json::parse(text);
    REQUIRE(parsed["join"].size() == names.size());
    for (std::size_t i = 0; i + 1 < names.size(); ++i) {
        CHECK(parsed["join"][i]["name"] == names[i]);
    }
    // Bytes that are not UTF-8 are replaced, as the JSON library replaces them.
    CHECK(parsed["join"].back()["name"] ==
          "bad\xEF\xBF\xBD"
          "byte");
}

namespace {

/// Every binary vector of `file`: a refused one gives its error code and field; a valid one
/// decodes, and `check(decoded, vector, bytes)` checks its meaning and re-encoding.
template <class Frame, class Decode, class Check>
void checkBinaryVectors(const char* file, std::size_t at_least, Decode decode, Check check) {
    const auto vectors = loadVectors(file);
    REQUIRE(vectors.size() > at_least);
    for (const auto& vector : vectors) {
        INFO(vector["name"].get<std::string>());
        const std::string bytes = base64Decode(vector["encoded"].get<std::string>());
        const auto result = decode(bytes);
        if (!vector["valid"].get<bool>()) {
            const auto* error = std::get_if<ProtocolError>(&result);
            REQUIRE(error != nullptr);
            CHECK(error->code == vector["error"]["code"]);
            CHECK(error->field == vector["error"]["field"]);
            continue;
        }
        REQUIRE(std::get_if<ProtocolError>(&result) == nullptr);
        check(std::get<Frame>(result), vector, bytes);
    }
}

}  // namespace

TEST_CASE("every pose vector decodes to its meaning and re-encodes to its bytes", "[protocol]") {
    checkBinaryVectors<PoseSnapshot>(
        "pose.json", 5, [](const std::string& b) { return decodePoseSnapshot(b); },
        [](const PoseSnapshot& snapshot, const nlohmann::json& vector, const std::string& bytes) {
            CHECK(sameMeaning(toMeaning(snapshot), vector["decoded"], 1e-6));
            const auto rebuilt = poseSnapshotFromMeaning(vector["decoded"]);
            REQUIRE(std::get_if<ProtocolError>(&rebuilt) == nullptr);
            CHECK(encodePoseSnapshot(std::get<PoseSnapshot>(rebuilt)) == bytes);
        });
}

TEST_CASE("every continuation vector decodes to its meaning and re-encodes to its bytes",
          "[protocol]") {
    checkBinaryVectors<ContinuationFrame>(
        "continuations.json", 10, [](const std::string& b) { return decodeContinuations(b); },
        [](const ContinuationFrame& frame, const nlohmann::json& vector, const std::string& bytes) {
            CHECK(toMeaning(frame) == vector["decoded"]);
            CHECK(binaryFrameKind(bytes) == 2);
            const auto rebuilt = continuationsFromMeaning(vector["decoded"]);
            REQUIRE(std::get_if<ProtocolError>(&rebuilt) == nullptr);
            CHECK(encodeContinuations(std::get<ContinuationFrame>(rebuilt)) == bytes);
        });
}

TEST_CASE("a typical continuation costs 3 bytes in a tick's frame", "[protocol]") {
    // A crowd's tick: 30 of 1000 avatars go on, ids about 33 apart, starts within the tick.
    ContinuationFrame frame;
    frame.time_ms = 3600000;
    const std::size_t empty = encodeContinuations(frame).size();
    CHECK(empty == kContinuationHeaderBytes + 1);
    for (int i = 0; i < 30; ++i) {
        frame.continuations.push_back(
            {static_cast<AvatarId>(7 + 33 * i), 11 + i % 20, (i * 7) % 17});
    }
    const std::size_t full = encodeContinuations(frame).size();
    CHECK(full - empty == 3 * 30);
}

TEST_CASE("every rocket events vector decodes to its meaning and re-encodes to its bytes",
          "[protocol]") {
    checkBinaryVectors<RocketFrame>(
        "rockets.json", 20, [](const std::string& b) { return decodeRockets(b); },
        [](const RocketFrame& frame, const nlohmann::json& vector, const std::string& bytes) {
            CHECK(sameMeaning(toMeaning(frame), vector["decoded"], 1e-6));
            CHECK(binaryFrameKind(bytes) == 3);
            CHECK(encodeRockets(frame) == bytes);
            const auto rebuilt = rocketsFromMeaning(vector["decoded"]);
            REQUIRE(std::get_if<ProtocolError>(&rebuilt) == nullptr);
            CHECK(encodeRockets(std::get<RocketFrame>(rebuilt)) == bytes);
        });
}

TEST_CASE("a rocket's launch and hit cost a third of their JSON in a rocket frame", "[protocol]") {
    // A tick of a busy room: 8 launches 10-20 m out at 20 m/s, 8 hits, their health.
    Events events;
    events.time_ms = 3600000;
    for (int i = 0; i < 8; ++i) {
        const auto rocket = static_cast<RocketId>(4000 + 3 * i);
        const auto avatar = static_cast<AvatarId>(100 + 37 * i);
        const float x = -12.345f + 3.1f * static_cast<float>(i);
        events.launched.push_back(
            {rocket, static_cast<PlayerId>(1 + i), {x, 1.2f, 15.5f}, {0.0f, 0.5f, -20.0f}, 2500});
        events.ended.push_back(
            {rocket - 30, RocketOutcome::Hit, {x, 1.1f, 2.25f}, avatar, 2, 10.0f});
        events.health.push_back({avatar, 90.0f});
    }
    Events rest;
    rest.time_ms = events.time_ms;
    const std::size_t json =
        encode(ServerMessage(events)).size() - encode(ServerMessage(rest)).size();
    const RocketFrame frame = rocketFrame(static_cast<std::uint32_t>(events.time_ms),
                                          events.launched, events.ended, events.health);
    const std::size_t binary = encodeRockets(frame).size();
    INFO("JSON " << json << " B, frame " << binary << " B");
    CHECK(binary * 3 < json);
    // Each list by id, one health record an avatar: it decodes to the same events.
    const auto decoded = decodeRockets(encodeRockets(frame));
    REQUIRE(std::get_if<RocketFrame>(&decoded) != nullptr);
    CHECK(toMeaning(std::get<RocketFrame>(decoded)) == toMeaning(frame));
}

TEST_CASE("a rocket frame keeps each list by id and an avatar's last health", "[protocol]") {
    const RocketFrame frame = rocketFrame(
        10, {{9, 1, {}, {}, 100}, {3, 2, {}, {}, 100}},
        {{8, RocketOutcome::Expired, {}, {}, {}, {}}, {2, RocketOutcome::Obstacle, {}, {}, {}, {}}},
        {{5, 90.0f}, {2, 50.0f}, {5, 80.0f}});
    REQUIRE(frame.launched.size() == 2);
    CHECK(frame.launched[0].rocket == 3);
    CHECK(frame.ended[0].rocket == 2);
    REQUIRE(frame.health.size() == 2);
    CHECK(frame.health[0].avatar == 2);
    CHECK(frame.health[1].avatar == 5);
    CHECK(frame.health[1].health == 80.0f);
}

TEST_CASE("a typical segment event costs at most 32 bytes in a batch", "[protocol]") {
    // Avatar 12, clip 11, starting 33 ms after the tick, 20 m out, an arbitrary heading.
    Events events;
    events.time_ms = 3600000;
    const std::string empty = encode(ServerMessage(events));
    SegmentEvent segment;
    segment.avatar = 12;
    segment.clip = 11;
    segment.start_offset_ms = 33;
    segment.start = GroundTransform{{-20.123f, 14.5f}, -2.3562f};
    events.segments.push_back(segment);
    const std::string one = encode(ServerMessage(events));
    events.segments.push_back(segment);
    const std::string two = encode(ServerMessage(events));
    INFO(one);
    CHECK(two.size() - one.size() <= 32);        // each further event in the same message
    CHECK(one.size() - empty.size() <= 32 + 8);  // the first adds the "seg" key
}

TEST_CASE(
    "every predicted pose sequence decodes frame by frame to its meanings, refuses what it "
    "must without losing what it holds, and re-encodes to its bytes",
    "[protocol]") {
    const nlohmann::json sequences = loadVectors("pose-stream.json");
    REQUIRE(sequences.is_array());
    std::size_t valid_frames = 0;
    std::size_t refused_frames = 0;
    for (const nlohmann::json& sequence : sequences) {
        INFO(sequence["name"].get<std::string>());
        PoseStreamDecoder decoder;
        std::vector<std::pair<std::string, nlohmann::json>> decoded;  // bytes, meaning
        for (const nlohmann::json& vector : sequence["frames"]) {
            const std::string bytes = base64Decode(vector["encoded"].get<std::string>());
            const PoseStreamDecodeResult result = decoder.decode(bytes);
            if (!vector["valid"].get<bool>()) {
                ++refused_frames;
                const auto* error = std::get_if<ProtocolError>(&result);
                REQUIRE(error != nullptr);
                CHECK(error->code == vector["error"]["code"]);
                CHECK(error->field == vector["error"]["field"]);
                continue;
            }
            ++valid_frames;
            const auto* error = std::get_if<ProtocolError>(&result);
            INFO((error != nullptr ? error->code + " at " + error->field + ": " + error->message
                                   : std::string()));
            REQUIRE(error == nullptr);
            const PoseStreamFrame& frame = std::get<PoseStreamFrame>(result);
            CHECK(toMeaning(frame) == vector["decoded"]);
            decoded.emplace_back(bytes, vector["decoded"]);
        }
        if (!sequence.value("encodes", false)) {
            continue;
        }
        PoseStreamEncoder encoder;
        for (std::size_t i = 0; i < decoded.size(); ++i) {
            PoseStreamFrame meaning;
            REQUIRE(poseStreamFromMeaning(decoded[i].second, meaning));
            if (meaning.key && i > 0) {
                encoder.reset();
            }
            std::vector<std::pair<AvatarId, QuantizedPose>> states;
            for (const PredictedAvatar& a : meaning.avatars) {
                states.emplace_back(a.avatar, a.pose);
            }
            CHECK(encoder.encode(meaning.time_ms, states) == decoded[i].first);
        }
    }
    CHECK(valid_frames >= 10);
    CHECK(refused_frames >= 20);
}
