// libFuzzer target: protocol::PoseStreamDecoder (protocol 7's predicted pose frames) on any
// frame that comes after a chain of two true ones. A frame either decodes to states that an
// encoder holding the same chain carries again exactly, or is refused with a known error code
// and changes nothing held: the chain's true next frame still decodes.
#include "FuzzCheck.h"
#include "protocol/PoseStreamCodec.h"

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

using namespace feint::protocol;

namespace {

/// Three avatars (ids 2, 5, 9) swinging every joint, at time t.
PoseSnapshot swinging(std::uint32_t time_ms) {
    PoseSnapshot s;
    s.time_ms = time_ms;
    const double t = time_ms / 1000.0;
    for (const AvatarId id : {AvatarId{2}, AvatarId{5}, AvatarId{9}}) {
        AvatarPose pose;
        pose.avatar = id;
        pose.root_m = {static_cast<float>(id + 1.4 * t), 0.95f, static_cast<float>(-id * t)};
        for (std::size_t p = 0; p < kPartCount; ++p) {
            pose.rotations[p] = glm::angleAxis(static_cast<float>(0.6 * std::sin(6.0 * t + p)),
                                               glm::normalize(glm::vec3(1.0f, 0.2f * p, 0.3f)));
        }
        s.avatars.push_back(pose);
    }
    return s;
}

struct Chain {
    std::vector<std::string> frames;  // key at 0 ms, then 50 and 100 ms
    Chain() {
        PoseStreamEncoder encoder;
        for (const std::uint32_t t : {0u, 50u, 100u}) {
            frames.push_back(encoder.encode(swinging(t)));
        }
    }
};

PoseStreamDecoder holding(const Chain& chain) {
    PoseStreamDecoder decoder;
    for (std::size_t i = 0; i < 2; ++i) {
        FEINT_FUZZ_CHECK(std::holds_alternative<PoseStreamFrame>(decoder.decode(chain.frames[i])),
                         "the true chain");
    }
    return decoder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const Chain chain;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    PoseStreamDecoder decoder = holding(chain);
    const PoseStreamDecodeResult result = decoder.decode(bytes);
    if (const auto* error = std::get_if<ProtocolError>(&result)) {
        FEINT_FUZZ_CHECK(!error->code.empty() && error->code != "internal", error->message.c_str());
        FEINT_FUZZ_CHECK(std::holds_alternative<PoseStreamFrame>(decoder.decode(chain.frames[2])),
                         "a refused frame changed what the decoder holds");
        return 0;
    }
    // Carried again by an encoder that holds the same chain, to a decoder that holds it too.
    const PoseStreamFrame& frame = std::get<PoseStreamFrame>(result);
    PoseStreamEncoder encoder;
    encoder.encode(swinging(0));
    encoder.encode(swinging(50));
    if (frame.key) {
        encoder.reset();
    }
    std::vector<std::pair<AvatarId, QuantizedPose>> states;
    for (const PredictedAvatar& a : frame.avatars) {
        states.emplace_back(a.avatar, a.pose);
    }
    PoseStreamDecoder again = holding(chain);
    const PoseStreamDecodeResult second = again.decode(encoder.encode(frame.time_ms, states));
    const auto* again_error = std::get_if<ProtocolError>(&second);
    FEINT_FUZZ_CHECK(again_error == nullptr, again_error->message.c_str());
    const PoseStreamFrame& carried = std::get<PoseStreamFrame>(second);
    FEINT_FUZZ_CHECK(carried.avatars.size() == frame.avatars.size(), "avatar count");
    for (std::size_t i = 0; i < frame.avatars.size(); ++i) {
        FEINT_FUZZ_CHECK(carried.avatars[i].avatar == frame.avatars[i].avatar, "avatar id");
        FEINT_FUZZ_CHECK(carried.avatars[i].pose == frame.avatars[i].pose, "state");
    }
    return 0;
}
