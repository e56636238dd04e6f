#pragma once

#include <optional>
#include <vector>

namespace feint::protocol {

/// The newest protocol version this codec speaks (7: sampled poses as predicted pose frames,
/// frame format 2; 6: pilots and shooters get the avatars of their
/// interest only; 5: rocket launches, ends and health changes in
/// a binary frame; 4: knockouts, respawns, scores and rounds;
/// 3: segments that follow their predecessor
/// sent as binary continuations; 2: predictable segments left out of events, split keyframes;
/// 1: every segment sent).
inline constexpr int kProtocolVersion = 7;
/// The format version of sampled pose frames (byte 2 of a frame) up to version 6; version 7
/// sends format 2 (protocol/PoseStreamCodec.h).
inline constexpr int kPoseFrameVersion = 1;

/// Every version this codec speaks, newest first.
std::vector<int> supportedVersions();

/// The version to use with a client offering `offered`: the highest one both sides speak, or
/// nothing (the server then answers with an `unsupported_version` error).
std::optional<int> negotiateVersion(const std::vector<int>& offered,
                                    const std::vector<int>& supported = supportedVersions());

}  // namespace feint::protocol
