#pragma once

#include <string>

namespace feint::protocol {

/// Why a frame was refused: what every decoder returns instead of throwing, and what the server
/// sends back in an `error` message. Codes are listed in protocol/README.md ("Errors").
struct ProtocolError {
    std::string code;     ///< machine-readable, snake_case (e.g. "missing_field")
    std::string message;  ///< for humans
    std::string field;    ///< JSON Pointer of the offending field ("" for the whole frame)

    bool operator==(const ProtocolError& other) const {
        return code == other.code && message == other.message && field == other.field;
    }
};

}  // namespace feint::protocol
