#pragma once

#include <optional>
#include <vector>

namespace feint::protocol {

/// The protocol version this codec speaks.
inline constexpr int kProtocolVersion = 1;

/// Every version this codec speaks, newest first.
std::vector<int> supportedVersions();

/// The version to use with a client offering `offered`: the highest one both sides speak, or
/// nothing (the server then answers with an `unsupported_version` error).
std::optional<int> negotiateVersion(const std::vector<int>& offered,
                                    const std::vector<int>& supported = supportedVersions());

}  // namespace feint::protocol
