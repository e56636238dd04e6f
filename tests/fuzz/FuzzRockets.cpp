// libFuzzer target: protocol::decodeRockets on any binary frame. A frame either decodes
// and re-encodes to the very same bytes (the decoder takes only the shortest form), or is
// refused with a known error code.
#include "FuzzCheck.h"
#include "protocol/RocketCodec.h"

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <variant>

using namespace feint::protocol;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const RocketDecodeResult result = decodeRockets(bytes);
    if (const auto* error = std::get_if<ProtocolError>(&result)) {
        FEINT_FUZZ_CHECK(!error->code.empty() && error->code != "internal", error->message.c_str());
        return 0;
    }
    const RocketFrame& frame = std::get<RocketFrame>(result);
    FEINT_FUZZ_CHECK(encodeRockets(frame) == bytes, "re-encoded to other bytes");
    return 0;
}
