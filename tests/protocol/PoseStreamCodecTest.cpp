#include "protocol/PoseStreamCodec.h"

#include <catch2/catch.hpp>

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <random>
#include <string>

using namespace feint::protocol;

namespace {

/// A walking figure: the root moves at 1.4 m/s along a slow curve, every joint swings about
/// its own axis at the stride's frequency (about 1 Hz) by up to 40 degrees.
AvatarPose walking(AvatarId avatar, double t) {
    AvatarPose pose;
    pose.avatar = avatar;
    const double heading = 0.2 * t + avatar;
    pose.root_m = {static_cast<float>(avatar * 2.0 + 1.4 * t * std::sin(heading)),
                   static_cast<float>(0.95 + 0.03 * std::sin(6.0 * t)),
                   static_cast<float>(1.4 * t * std::cos(heading))};
    pose.rotations[0] = glm::angleAxis(static_cast<float>(heading), glm::vec3(0.0f, 1.0f, 0.0f));
    for (std::size_t p = 1; p < kPartCount; ++p) {
        const glm::vec3 axis = glm::normalize(glm::vec3(1.0f, 0.3f * p, 0.1f * (p % 3)));
        const double swing = 0.7 * std::sin(6.2 * t + 0.4 * p) / (1.0 + 0.1 * p);
        pose.rotations[p] = glm::angleAxis(static_cast<float>(swing), axis);
    }
    return pose;
}

PoseSnapshot walkingSnapshot(std::size_t avatars, std::uint32_t time_ms) {
    PoseSnapshot s;
    s.time_ms = time_ms;
    for (std::size_t i = 0; i < avatars; ++i) {
        s.avatars.push_back(walking(static_cast<AvatarId>(3 * i + 1), time_ms / 1000.0));
    }
    return s;
}

PoseStreamFrame frameOf(const PoseStreamDecodeResult& r) {
    if (const auto* e = std::get_if<ProtocolError>(&r)) {
        FAIL("refused: " << e->code << " " << e->message << " at " << e->field);
    }
    return std::get<PoseStreamFrame>(r);
}

double angleDeg(const glm::quat& a, const glm::quat& b) {
    const double d = std::min(1.0, std::fabs(static_cast<double>(glm::dot(a, b))));
    return 2.0 * std::acos(d) * 180.0 / 3.14159265358979;
}

}  // namespace

TEST_CASE(
    "predicted pose frames carry a walking crowd exactly, in fewer bytes than sampled "
    "pose frames and fewer the higher the rate",
    "[protocol]") {
    // The synthetic swing is harsher than the library's clips (whose figure tests/net holds).
    double coarser = 72.0;  // format 1's bytes an avatar
    for (const std::uint32_t period_ms : {100u, 50u, 33u}) {
        PoseStreamEncoder encoder;
        PoseStreamDecoder decoder;
        std::size_t predicted_bytes = 0;
        std::size_t frames = 0;
        double worst_deg = 0.0;
        double worst_root_m = 0.0;
        for (std::uint32_t t = 0; t <= 20000; t += period_ms) {
            const PoseSnapshot sent = walkingSnapshot(50, t);
            const std::string bytes = encoder.encode(sent);
            const PoseStreamFrame got = frameOf(decoder.decode(bytes));
            CHECK(got.key == (t == 0));
            REQUIRE(got.avatars.size() == sent.avatars.size());
            for (std::size_t i = 0; i < got.avatars.size(); ++i) {
                CHECK(got.avatars[i].pose == encoder.lastFrame().avatars[i].pose);
                const AvatarPose back = dequantizePose(got.avatars[i].avatar, got.avatars[i].pose);
                worst_root_m = std::max(
                    worst_root_m,
                    static_cast<double>(glm::length(back.root_m - sent.avatars[i].root_m)));
                for (std::size_t p = 0; p < kPartCount; ++p) {
                    worst_deg = std::max(worst_deg,
                                         angleDeg(back.rotations[p], sent.avatars[i].rotations[p]));
                }
            }
            if (t > 2 * period_ms) {
                predicted_bytes += bytes.size();
                ++frames;
            }
        }
        const double per_avatar = static_cast<double>(predicted_bytes) / (frames * 50.0);
        INFO("period " << period_ms << " ms: " << per_avatar << " bytes an avatar");
        CHECK(per_avatar < coarser);
        coarser = per_avatar;
        CHECK(worst_deg <= 0.12);
        CHECK(worst_root_m <= 0.0009);
    }
}

TEST_CASE("a key frame sends every avatar whole, and reset starts the chain over", "[protocol]") {
    PoseStreamEncoder encoder;
    PoseStreamDecoder decoder;
    const std::string key = encoder.encode(walkingSnapshot(3, 0));
    const PoseStreamFrame first = frameOf(decoder.decode(key));
    CHECK(first.key);
    CHECK(first.seq == 0);
    for (const PredictedAvatar& a : first.avatars) {
        CHECK(a.prediction == PosePrediction::None);
    }
    const PoseStreamFrame second = frameOf(decoder.decode(encoder.encode(walkingSnapshot(3, 50))));
    CHECK_FALSE(second.key);
    CHECK(second.seq == 1);
    CHECK(second.avatars[0].prediction == PosePrediction::Hold);
    const PoseStreamFrame third = frameOf(decoder.decode(encoder.encode(walkingSnapshot(3, 100))));
    CHECK(third.avatars[0].prediction == PosePrediction::Extrapolate);
    encoder.reset();
    const PoseStreamFrame again = frameOf(decoder.decode(encoder.encode(walkingSnapshot(3, 150))));
    CHECK(again.key);
    CHECK(again.seq == 3);
    CHECK(again.avatars[0].prediction == PosePrediction::None);
}

TEST_CASE("a missed predicted pose frame is refused until a key frame, and nothing held changes",
          "[protocol]") {
    PoseStreamEncoder encoder;
    PoseStreamDecoder decoder;
    std::vector<std::string> frames;
    for (std::uint32_t t = 0; t < 300; t += 50) {
        frames.push_back(encoder.encode(walkingSnapshot(4, t)));
    }
    frameOf(decoder.decode(frames[0]));
    frameOf(decoder.decode(frames[1]));
    const auto skipped = decoder.decode(frames[3]);
    REQUIRE(std::holds_alternative<ProtocolError>(skipped));
    CHECK(std::get<ProtocolError>(skipped).code == "bad_reference");
    CHECK(std::get<ProtocolError>(skipped).field == "/seq");
    // Nothing held changed: the frame that follows still decodes, exactly.
    const PoseStreamFrame next = frameOf(decoder.decode(frames[2]));
    CHECK(next.seq == 2);
    // A fresh decoder holds nothing: only a key frame starts it.
    PoseStreamDecoder late;
    CHECK(std::holds_alternative<ProtocolError>(late.decode(frames[4])));
    encoder.reset();
    frameOf(late.decode(encoder.encode(walkingSnapshot(4, 300))));
    CHECK(late.holds());
}

TEST_CASE("an avatar that jumps is sent whole, one that appears whole, one that leaves forgotten",
          "[protocol]") {
    PoseStreamEncoder encoder;
    PoseStreamDecoder decoder;
    // Avatar 4 (the second) respawns 50 m away, turned, at 50 ms and walks on from there.
    const auto respawned = [](PoseSnapshot s) {
        s.avatars[1].root_m += glm::vec3(40.0f, 0.0f, -30.0f);
        for (glm::quat& r : s.avatars[1].rotations) {
            r = glm::angleAxis(2.5f, glm::vec3(0.0f, 0.0f, 1.0f)) * r;
        }
        return s;
    };
    frameOf(decoder.decode(encoder.encode(walkingSnapshot(2, 0))));
    PoseSnapshot s = respawned(walkingSnapshot(2, 50));
    s.avatars.push_back(walking(100, 0.05));
    const PoseStreamFrame f = frameOf(decoder.decode(encoder.encode(s)));
    REQUIRE(f.avatars.size() == 3);
    CHECK(f.avatars[0].prediction == PosePrediction::Hold);
    CHECK(f.avatars[1].prediction == PosePrediction::None);
    CHECK(f.avatars[2].prediction == PosePrediction::None);
    // Avatar 1 (the first) leaves; when it comes back it is sent whole.
    PoseSnapshot later = respawned(walkingSnapshot(2, 100));
    later.avatars.erase(later.avatars.begin());
    const PoseStreamFrame without = frameOf(decoder.decode(encoder.encode(later)));
    CHECK(without.avatars[0].prediction == PosePrediction::Hold);  // its history started at 50
    const PoseStreamFrame back =
        frameOf(decoder.decode(encoder.encode(respawned(walkingSnapshot(2, 150)))));
    CHECK(back.avatars[0].prediction == PosePrediction::None);
    CHECK(back.avatars[1].prediction == PosePrediction::Extrapolate);
}

TEST_CASE("a rotation is quantized on the side of the one held, so q and -q cost the same",
          "[protocol]") {
    AvatarPose pose = walking(7, 1.0);
    const QuantizedPose near = quantizePose(pose);
    AvatarPose flipped = pose;
    for (glm::quat& r : flipped.rotations) {
        r = -r;
    }
    CHECK(quantizePose(flipped, &near) == near);
    for (const auto& r : quantizePose(flipped).rotations) {
        CHECK(r[3] >= 0);  // without a state held: w >= 0
    }
}

TEST_CASE(
    "mutated predicted pose frames are refused or decoded, never thrown, and a refusal "
    "changes nothing held",
    "[protocol]") {
    std::mt19937 rng(7u);
    PoseStreamEncoder encoder;
    std::vector<std::string> frames;
    for (std::uint32_t t = 0; t < 500; t += 50) {
        frames.push_back(encoder.encode(walkingSnapshot(3, t)));
    }
    int refused = 0;
    for (int round = 0; round < 3000; ++round) {
        PoseStreamDecoder decoder;
        const std::size_t at = 1 + rng() % (frames.size() - 1);
        for (std::size_t i = 0; i < at; ++i) {
            frameOf(decoder.decode(frames[i]));
        }
        std::string bad = frames[at];
        switch (rng() % 3) {
            case 0:
                bad[rng() % bad.size()] ^= static_cast<char>(1u << (rng() % 8));
                break;
            case 1:
                bad.resize(rng() % bad.size());
                break;
            default:
                bad.insert(bad.begin() + static_cast<std::ptrdiff_t>(rng() % bad.size()),
                           static_cast<char>(rng()));
                break;
        }
        const PoseStreamDecodeResult r = decoder.decode(bad);
        if (std::holds_alternative<ProtocolError>(r)) {
            ++refused;
            CHECK(std::get<ProtocolError>(r).code != "internal");
            // The true frame still follows what the decoder holds.
            frameOf(decoder.decode(frames[at]));
        }
    }
    CHECK(refused > 2000);
}
