// libFuzzer target: protocol::decodePoseSnapshot on any binary frame. A frame either decodes
// and survives re-encoding (same avatars, same time), or is refused with a known error code.
#include "FuzzCheck.h"
#include "protocol/PoseCodec.h"

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <variant>

using namespace feint::protocol;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const PoseDecodeResult result = decodePoseSnapshot(bytes);
    if (const auto* error = std::get_if<ProtocolError>(&result)) {
        FEINT_FUZZ_CHECK(!error->code.empty() && error->code != "internal", error->message.c_str());
        return 0;
    }
    const PoseSnapshot& snapshot = std::get<PoseSnapshot>(result);
    const PoseDecodeResult again = decodePoseSnapshot(encodePoseSnapshot(snapshot));
    const auto* again_error = std::get_if<ProtocolError>(&again);
    FEINT_FUZZ_CHECK(again_error == nullptr, again_error->message.c_str());
    const PoseSnapshot& decoded = std::get<PoseSnapshot>(again);
    FEINT_FUZZ_CHECK(decoded.avatars.size() == snapshot.avatars.size(), "avatar count");
    FEINT_FUZZ_CHECK(decoded.time_ms == snapshot.time_ms, "time");
    for (std::size_t i = 0; i < snapshot.avatars.size(); ++i) {
        FEINT_FUZZ_CHECK(decoded.avatars[i].avatar == snapshot.avatars[i].avatar, "avatar id");
    }
    return 0;
}
