#include "VectorFiles.h"
#include "protocol/ContinuationCodec.h"
#include "protocol/JsonCodec.h"
#include "protocol/PoseCodec.h"
#include "protocol/RocketCodec.h"

#include <catch2/catch.hpp>

#include <random>

using namespace feint::protocol;
using feint::protocol::test::base64Decode;
using feint::protocol::test::loadVectors;

namespace {

std::vector<std::string> validFrames(const char* file, bool binary) {
    std::vector<std::string> frames;
    for (const auto& vector : loadVectors(file)) {
        if (!vector["valid"].get<bool>())
            continue;
        const std::string encoded = vector["encoded"].get<std::string>();
        frames.push_back(binary ? base64Decode(encoded) : encoded);
    }
    return frames;
}

std::string mutate(std::string frame, std::mt19937& rng, const std::string& alphabet) {
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
        const std::size_t at = rng() % (frame.size() + 1);
        const char ch = alphabet[rng() % alphabet.size()];
        switch (rng() % 3) {
            case 0:
                if (at < frame.size())
                    frame.erase(at, 1);
                break;
            case 1:
                frame.insert(frame.begin() + static_cast<std::ptrdiff_t>(at), ch);
                break;
            default:
                if (at < frame.size())
                    frame[at] = ch;
                break;
        }
    }
    return frame;
}

// Whatever decodes re-encodes to the same meaning; whatever fails names a known code.
template <class Result, class Decode>
void checkDecoded(const Result& result, Decode decode, int& decoded) {
    if (const auto* error = std::get_if<ProtocolError>(&result)) {
        CHECK(error->code != "internal");
        return;
    }
    ++decoded;
    const auto again = decode(encode(std::get<0>(result)));
    REQUIRE(std::get_if<ProtocolError>(&again) == nullptr);
    CHECK(toMeaning(std::get<0>(again)) == toMeaning(std::get<0>(result)));
}

}  // namespace

TEST_CASE("random mutations of valid JSON frames never throw and re-encode", "[protocol]") {
    std::mt19937 rng(20240607u);
    const std::string alphabet = "{}[]\":,0123456789-.eE truefalsnl\\u";
    std::vector<std::string> frames = validFrames("client.json", false);
    const auto server = validFrames("server.json", false);
    frames.insert(frames.end(), server.begin(), server.end());
    int decoded = 0;
    for (int i = 0; i < 20000; ++i) {
        const std::string text = mutate(frames[rng() % frames.size()], rng, alphabet);
        ClientDecodeResult client;
        ServerDecodeResult from_server;
        REQUIRE_NOTHROW(client = decodeClientMessage(text));
        REQUIRE_NOTHROW(from_server = decodeServerMessage(text));
        checkDecoded(
            client, [](const std::string& t) { return decodeClientMessage(t); }, decoded);
        checkDecoded(
            from_server, [](const std::string& t) { return decodeServerMessage(t); }, decoded);
    }
    CHECK(decoded > 100);
}

TEST_CASE("random byte strings never throw", "[protocol]") {
    std::mt19937 rng(7u);
    for (int i = 0; i < 20000; ++i) {
        std::string bytes(rng() % 200, '\0');
        for (char& c : bytes)
            c = static_cast<char>(rng() & 0xff);
        if (i % 2 == 0 && !bytes.empty())
            bytes[0] = '{';
        REQUIRE_NOTHROW(decodeClientMessage(bytes));
        REQUIRE_NOTHROW(decodeServerMessage(bytes));
        const auto pose = decodePoseSnapshot(bytes);
        REQUIRE(std::get_if<ProtocolError>(&pose) != nullptr);
    }
}

TEST_CASE("random mutations of pose frames never throw and re-encode", "[protocol]") {
    std::mt19937 rng(99u);
    const auto frames = validFrames("pose.json", true);
    std::string alphabet;
    for (int c = 0; c < 256; ++c)
        alphabet.push_back(static_cast<char>(c));
    int decoded = 0;
    for (int i = 0; i < 20000; ++i) {
        const std::string frame = mutate(frames[rng() % frames.size()], rng, alphabet);
        PoseDecodeResult result;
        REQUIRE_NOTHROW(result = decodePoseSnapshot(frame));
        if (const auto* snapshot = std::get_if<PoseSnapshot>(&result)) {
            ++decoded;
            const auto again = decodePoseSnapshot(encodePoseSnapshot(*snapshot));
            REQUIRE(std::get_if<PoseSnapshot>(&again) != nullptr);
            CHECK(std::get<PoseSnapshot>(again).avatars.size() == snapshot->avatars.size());
        }
    }
    CHECK(decoded > 100);
}

namespace {

/// 20000 seeded mutations of the valid frames of `file`: the decoder never throws, and a
/// frame it takes is in its shortest form, so it re-encodes to its bytes.
template <class Frame, class Decode, class Encode>
void mutateBinaryFrames(const char* file, std::uint32_t seed, Decode decode, Encode encode) {
    std::mt19937 rng(seed);
    const auto frames = validFrames(file, true);
    std::string alphabet;
    for (int c = 0; c < 256; ++c)
        alphabet.push_back(static_cast<char>(c));
    int decoded = 0;
    for (int i = 0; i < 20000; ++i) {
        const std::string frame = mutate(frames[rng() % frames.size()], rng, alphabet);
        decltype(decode(frame)) result;
        REQUIRE_NOTHROW(result = decode(frame));
        if (const auto* decoded_frame = std::get_if<Frame>(&result)) {
            ++decoded;
            CHECK(encode(*decoded_frame) == frame);
        }
    }
    CHECK(decoded > 100);
}

}  // namespace

TEST_CASE("random mutations of continuation frames never throw and re-encode", "[protocol]") {
    mutateBinaryFrames<ContinuationFrame>(
        "continuations.json", 7u, [](const std::string& f) { return decodeContinuations(f); },
        [](const ContinuationFrame& f) { return encodeContinuations(f); });
}

TEST_CASE("random mutations of rocket events frames never throw and re-encode", "[protocol]") {
    mutateBinaryFrames<RocketFrame>(
        "rockets.json", 11u, [](const std::string& f) { return decodeRockets(f); },
        [](const RocketFrame& f) { return encodeRockets(f); });
}
