// libFuzzer target: protocol::decodeServerMessage on any text frame (every server message
// type). A frame either decodes, re-encodes and decodes again to the same meaning, or is
// refused with a known error code; it never throws, crashes or leaks.
#include "FuzzCheck.h"
#include "protocol/JsonCodec.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <variant>

using namespace feint::protocol;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const ServerDecodeResult result = decodeServerMessage(text);
    if (const auto* error = std::get_if<ProtocolError>(&result)) {
        FEINT_FUZZ_CHECK(!error->code.empty() && error->code != "internal", error->message.c_str());
        return 0;
    }
    const ServerMessage& message = std::get<ServerMessage>(result);
    const ServerDecodeResult again = decodeServerMessage(encode(message));
    const auto* again_error = std::get_if<ProtocolError>(&again);
    FEINT_FUZZ_CHECK(again_error == nullptr, again_error->message.c_str());
    FEINT_FUZZ_CHECK(toMeaning(std::get<ServerMessage>(again)) == toMeaning(message),
                     toMeaning(message).dump().c_str());
    return 0;
}
