#pragma once

#include "protocol/DecodeLimits.h"
#include "protocol/PoseSnapshot.h"
#include "protocol/ProtocolError.h"

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace feint::protocol {

/// The format version of predicted pose frames (byte 2), sent to sessions of protocol 7.
inline constexpr int kPoseStreamFrameVersion = 2;
/// A rotation component's unit: 1/1023.
inline constexpr std::int32_t kRotationUnits = 1023;
/// The largest root coordinate, in millimetres (24 bits, two's complement).
inline constexpr std::int32_t kRootLimitMm = (1 << 23) - 1;

/// One avatar's pose in the integers predicted pose frames carry, which both ends hold
/// exactly: the root in millimetres, each rotation's x, y, z, w in 1/1023 (a unit quaternion
/// rounded component by component, so its length is 1023 ± 1).
struct QuantizedPose {
    std::array<std::int32_t, 3> root_mm{};
    std::array<std::array<std::int32_t, 4>, kPartCount> rotations{};

    bool operator==(const QuantizedPose& o) const {
        return root_mm == o.root_mm && rotations == o.rotations;
    }
};

/// What an avatar's record in a frame is predicted from (protocol/README.md, "Predicted poses").
enum class PosePrediction : std::uint8_t {
    None = 0,         ///< sent whole
    Hold = 1,         ///< its state in the frame before
    Extrapolate = 2,  ///< its states in the two frames before, extrapolated to this one's time
};

struct PredictedAvatar {
    AvatarId avatar = 0;
    PosePrediction prediction = PosePrediction::None;
    QuantizedPose pose;
};

/// One predicted pose frame: a session's snapshot, coded against the one before.
struct PoseStreamFrame {
    std::uint32_t time_ms = 0;  ///< room clock of the sample
    std::uint32_t seq = 0;      ///< the session's frame counter: a frame not key follows seq − 1
    bool key = false;           ///< predicted from nothing: the decoder starts over here
    std::vector<PredictedAvatar> avatars;  ///< by id, strictly increasing
};

using PoseStreamDecodeResult = std::variant<PoseStreamFrame, ProtocolError>;

/// A pose in the frame's integers. Each rotation takes the sign of the two that lies nearer
/// `near` (the same part's rotation there), or with w ≥ 0 without one; a zero or non-finite
/// quaternion is the identity, a root coordinate beyond the limit is clamped to it, a
/// non-finite one is 0.
QuantizedPose quantizePose(const AvatarPose& pose, const QuantizedPose* near = nullptr);
/// The pose the integers stand for (each rotation normalised).
AvatarPose dequantizePose(AvatarId avatar, const QuantizedPose& pose);
/// A frame's poses as a snapshot of its time (its bounds unused).
PoseSnapshot toSnapshot(const PoseStreamFrame& frame);

/// What both ends hold between frames: every avatar of the last frame, with its state in the
/// frame before if it was there too.
class PoseHistory {
  public:
    struct Entry {
        AvatarId avatar = 0;
        QuantizedPose last;
        QuantizedPose before;
        bool has_before = false;
    };

    /// Nothing held: the next frame must be a key frame.
    void clear() { *this = PoseHistory{}; }
    bool holds() const { return m_holds; }
    std::uint32_t seq() const { return m_seq; }
    /// The held entry of an avatar, or nullptr.
    const Entry* find(AvatarId avatar) const;
    /// The prediction of `entry` for a frame at `time_ms` (clamped to the frame's ranges).
    QuantizedPose predict(const Entry& entry, PosePrediction prediction,
                          std::uint32_t time_ms) const;
    /// The history after `frame`.
    PoseHistory after(const PoseStreamFrame& frame) const;

  private:
    bool m_holds = false;
    std::uint32_t m_seq = 0;
    std::uint32_t m_time_ms = 0;         // of the last frame
    std::uint32_t m_before_time_ms = 0;  // of the frame before it
    std::vector<Entry> m_entries;        // by avatar, strictly increasing
};

/// A session's predicted pose frames: each frame after the first is coded against the ones
/// before, which the session's decoder holds exactly. A frame the session misses breaks the
/// chain until reset() (the server resets at every keyframe it sends the session).
class PoseStreamEncoder {
  public:
    /// The next frame is a key frame, every avatar sent whole.
    void reset() { m_history.clear(); }
    /// Encodes a snapshot's avatars (sorted by id, the first of each id kept).
    std::string encode(const PoseSnapshot& snapshot);
    /// Encodes exact states, by id strictly increasing (a record whose id is not above the one
    /// before is left out); each avatar gets the prediction that takes the fewest bits (on a
    /// tie the later of Extrapolate, Hold, None).
    std::string encode(std::uint32_t time_ms,
                       const std::vector<std::pair<AvatarId, QuantizedPose>>& avatars);
    /// The frame encode() last wrote.
    const PoseStreamFrame& lastFrame() const { return m_last; }

  private:
    PoseHistory m_history;
    std::uint32_t m_next_seq = 0;
    PoseStreamFrame m_last;
};

/// The client's end of a session's predicted pose frames. A refused frame changes nothing it
/// holds; a frame that does not follow the one it holds is refused (`bad_reference`) until the
/// next key frame.
class PoseStreamDecoder {
  public:
    PoseStreamDecodeResult decode(std::string_view bytes,
                                  const DecodeLimits& limits = kServerLimits);
    bool holds() const { return m_history.holds(); }

  private:
    PoseHistory m_history;
};

/// The plain-JSON meaning of a frame, as in protocol/vectors/pose-stream.json.
nlohmann::json toMeaning(const PoseStreamFrame& frame);
/// A frame's time and avatars from its meaning, as PoseStreamEncoder::encode takes them.
/// Never throws; false on anything that is not a frame's meaning.
bool poseStreamFromMeaning(const nlohmann::json& meaning, PoseStreamFrame& frame);

}  // namespace feint::protocol
