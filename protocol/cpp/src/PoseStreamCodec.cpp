#include "protocol/PoseStreamCodec.h"

#include "BitStream.h"
#include "FrameHeader.h"
#include "Varint.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <exception>

namespace feint::protocol {
namespace {

constexpr std::uint8_t kFlagKey = 0x01;
constexpr binary::HeaderRules kPoseStreamRules{
    binary::kKindPose,
    static_cast<std::uint8_t>(kPoseStreamFrameVersion),
    kFlagKey,
    binary::kHeaderBytes + 2,  // a seq and a count at least
    "shorter than the pose header",
    "not a pose snapshot",
    "pose frame of another format",
    "flags other than key must be 0"};
constexpr std::uint32_t kMaxAvatars = 65536;
constexpr std::uint32_t kMaxExtrapolationMs = 60000;
constexpr int kRootBits = 24;
constexpr int kComponentBits = 11;
/// A whole record's values: 3 roots and 16 rotations of 4 components.
constexpr int kWholeBits = 3 * kRootBits + static_cast<int>(kPartCount) * 4 * kComponentBits;
// A rotation rounded component by component has a length of 1023 ± 1: a little slack.
constexpr std::int64_t kMinLength2 = 1021 * 1021;
constexpr std::int64_t kMaxLength2 = 1025 * 1025;

/// A pose's integers in the wire's order: 3 roots, then 16 rotations of x, y, z, w.
constexpr std::size_t kValueCount = 3 + 4 * kPartCount;

std::int32_t& valueAt(QuantizedPose& pose, std::size_t i) {
    return i < 3 ? pose.root_mm[i] : pose.rotations[(i - 3) / 4][(i - 3) % 4];
}
std::int32_t valueAt(const QuantizedPose& pose, std::size_t i) {
    return i < 3 ? pose.root_mm[i] : pose.rotations[(i - 3) / 4][(i - 3) % 4];
}
std::int32_t limitOf(std::size_t i) {
    return i < 3 ? kRootLimitMm : kRotationUnits;
}
int wholeWidthOf(std::size_t i) {
    return i < 3 ? kRootBits : kComponentBits;
}

std::int32_t signExtend(std::uint32_t bits, int width) {
    const std::uint32_t sign = 1u << (width - 1);
    return static_cast<std::int32_t>((bits ^ sign)) - static_cast<std::int32_t>(sign);
}

bool validRotation(const std::array<std::int32_t, 4>& q) {
    std::int64_t length2 = 0;
    for (std::int32_t c : q) {
        if (c < -kRotationUnits || c > kRotationUnits) {
            return false;
        }
        length2 += static_cast<std::int64_t>(c) * c;
    }
    return length2 >= kMinLength2 && length2 <= kMaxLength2;
}

/// floor(n / d) for d > 0.
std::int64_t floorDiv(std::int64_t n, std::int64_t d) {
    const std::int64_t q = n / d;
    return (n % d != 0 && n < 0) ? q - 1 : q;
}

int residualBits(const QuantizedPose& pose, const QuantizedPose& predicted) {
    int bits = 0;
    for (std::size_t i = 0; i < kValueCount; ++i) {
        bits += bits::BitWriter::signedBits(valueAt(pose, i) - valueAt(predicted, i));
    }
    return bits;
}

ProtocolError refused(const char* code, std::string message, std::string field) {
    return ProtocolError{code, std::move(message), std::move(field)};
}

std::string avatarField(std::size_t i, const std::string& rest) {
    return "/avatars/" + std::to_string(i) + "/" + rest;
}

/// The field of a record's k-th integer: its root, or the rotation it belongs to.
std::string valueField(std::size_t i, std::size_t k) {
    return avatarField(i, k < 3 ? "root_mm" : "rotations/" + std::to_string((k - 3) / 4));
}

const char* predictionName(PosePrediction p) {
    switch (p) {
        case PosePrediction::None:
            return "none";
        case PosePrediction::Hold:
            return "hold";
        case PosePrediction::Extrapolate:
            return "extrapolate";
    }
    return "none";
}

PoseStreamDecodeResult decodeFrame(std::string_view in, const DecodeLimits& limits,
                                   const PoseHistory& held, PoseHistory& next) {
    if (const std::optional<ProtocolError> header =
            binary::checkHeader(in, limits, kPoseStreamRules)) {
        return *header;
    }
    const std::uint8_t flags = binary::flagsOf(in);
    PoseStreamFrame frame;
    frame.key = (flags & kFlagKey) != 0;
    frame.time_ms = binary::timeOf(in);
    std::size_t at = binary::kHeaderBytes;
    std::uint32_t count = 0;
    if (!varint::get(in, at, frame.seq)) {
        return refused("bad_binary", "seq is not a varint", "/seq");
    }
    if (!varint::get(in, at, count)) {
        return refused("bad_binary", "avatar count is not a varint", "/avatars");
    }
    if (count > kMaxAvatars) {
        return refused("out_of_range", "more than 65536 avatars", "/avatars");
    }
    const PoseHistory empty;
    const PoseHistory& base = frame.key ? empty : held;
    if (!frame.key && (!held.holds() || frame.seq != held.seq() + 1)) {
        return refused("bad_reference",
                       held.holds() ? "frame " + std::to_string(frame.seq) + " does not follow " +
                                          std::to_string(held.seq())
                                    : "no frame held to predict from: wait for a key frame",
                       "/seq");
    }
    bits::BitReader r(in, at);
    std::int64_t id = -1;
    // Each record holds at least 3 bits: a count beyond the frame's bits is cut short below.
    frame.avatars.reserve(std::min<std::size_t>(count, (in.size() - at) * 8 / 3));
    for (std::uint32_t i = 0; i < count; ++i) {
        PredictedAvatar a;
        std::uint32_t delta = 0;
        std::uint32_t prediction = 0;
        if (!r.getUnsigned(delta)) {
            return refused("bad_binary", "avatar id cut short", avatarField(i, "avatar"));
        }
        id += static_cast<std::int64_t>(delta) + 1;
        if (id > 65535) {
            return refused("out_of_range", "avatar id above 65535", avatarField(i, "avatar"));
        }
        a.avatar = static_cast<AvatarId>(id);
        if (!r.get(2, prediction)) {
            return refused("bad_binary", "prediction cut short", avatarField(i, "prediction"));
        }
        if (prediction > 2) {
            return refused("bad_value", "prediction 3 does not exist",
                           avatarField(i, "prediction"));
        }
        a.prediction = static_cast<PosePrediction>(prediction);
        if (a.prediction == PosePrediction::None) {
            for (std::size_t k = 0; k < kValueCount; ++k) {
                std::uint32_t raw = 0;
                if (!r.get(wholeWidthOf(k), raw)) {
                    return refused("bad_binary", "pose cut short", valueField(i, k));
                }
                const std::int32_t value = signExtend(raw, wholeWidthOf(k));
                if (value < -limitOf(k)) {
                    return refused("out_of_range", "a value beyond its range", valueField(i, k));
                }
                valueAt(a.pose, k) = value;
            }
        } else {
            const PoseHistory::Entry* entry = base.find(a.avatar);
            if (entry == nullptr ||
                (a.prediction == PosePrediction::Extrapolate && !entry->has_before)) {
                return refused("bad_reference",
                               std::string("avatar ") + std::to_string(a.avatar) +
                                   " has no state held to " + predictionName(a.prediction),
                               avatarField(i, "prediction"));
            }
            a.pose = base.predict(*entry, a.prediction, frame.time_ms);
            for (std::size_t k = 0; k < kValueCount; ++k) {
                std::int64_t residual = 0;
                if (!r.getSigned(residual)) {
                    return refused("bad_binary", "residuals cut short", valueField(i, k));
                }
                const std::int64_t value = valueAt(a.pose, k) + residual;
                if (value < -limitOf(k) || value > limitOf(k)) {
                    return refused("out_of_range", "a value beyond its range", valueField(i, k));
                }
                valueAt(a.pose, k) = static_cast<std::int32_t>(value);
            }
        }
        for (std::size_t part = 0; part < kPartCount; ++part) {
            if (!validRotation(a.pose.rotations[part])) {
                return refused("out_of_range", "not a unit quaternion in 1/1023",
                               avatarField(i, "rotations/" + std::to_string(part)));
            }
        }
        frame.avatars.push_back(a);
    }
    if (!r.atPaddedEnd()) {
        return refused("bad_binary", "bytes or bits after the last avatar", "/avatars");
    }
    next = base.after(frame);
    return frame;
}

}  // namespace

QuantizedPose quantizePose(const AvatarPose& pose, const QuantizedPose* near) {
    QuantizedPose q;
    for (std::size_t i = 0; i < 3; ++i) {
        const double mm =
            std::round(static_cast<double>(pose.root_m[static_cast<int>(i)]) * 1000.0);
        q.root_mm[i] = static_cast<std::int32_t>(
            std::isfinite(mm) ? std::clamp<double>(mm, -kRootLimitMm, kRootLimitMm) : 0.0);
    }
    for (std::size_t part = 0; part < kPartCount; ++part) {
        const glm::quat& r = pose.rotations[part];
        double c[4] = {r.x, r.y, r.z, r.w};
        const double length = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
        if (!std::isfinite(length) || length < 1e-12) {
            c[0] = c[1] = c[2] = 0.0;
            c[3] = 1.0;
        } else {
            for (double& v : c) {
                v /= length;
            }
        }
        double side = c[3];
        if (near != nullptr) {
            side = 0.0;
            for (std::size_t k = 0; k < 4; ++k) {
                side += c[k] * near->rotations[part][k];
            }
        }
        const double sign = side < 0.0 ? -1.0 : 1.0;
        for (std::size_t k = 0; k < 4; ++k) {
            q.rotations[part][k] =
                static_cast<std::int32_t>(std::round(sign * c[k] * kRotationUnits));
        }
    }
    return q;
}

AvatarPose dequantizePose(AvatarId avatar, const QuantizedPose& pose) {
    AvatarPose out;
    out.avatar = avatar;
    for (std::size_t i = 0; i < 3; ++i) {
        out.root_m[static_cast<int>(i)] = static_cast<float>(pose.root_mm[i] / 1000.0);
    }
    for (std::size_t part = 0; part < kPartCount; ++part) {
        const auto& c = pose.rotations[part];
        const double length =
            std::sqrt(static_cast<double>(c[0]) * c[0] + static_cast<double>(c[1]) * c[1] +
                      static_cast<double>(c[2]) * c[2] + static_cast<double>(c[3]) * c[3]);
        const double s = length > 0.0 ? 1.0 / length : 0.0;
        out.rotations[part] = glm::quat(static_cast<float>(c[3] * s), static_cast<float>(c[0] * s),
                                        static_cast<float>(c[1] * s), static_cast<float>(c[2] * s));
    }
    return out;
}

PoseSnapshot toSnapshot(const PoseStreamFrame& frame) {
    PoseSnapshot snapshot;
    snapshot.time_ms = frame.time_ms;
    snapshot.avatars.reserve(frame.avatars.size());
    for (const PredictedAvatar& a : frame.avatars) {
        snapshot.avatars.push_back(dequantizePose(a.avatar, a.pose));
    }
    return snapshot;
}

// ---- history -------------------------------------------------------------------------------

const PoseHistory::Entry* PoseHistory::find(AvatarId avatar) const {
    const auto it = std::lower_bound(m_entries.begin(), m_entries.end(), avatar,
                                     [](const Entry& e, AvatarId id) { return e.avatar < id; });
    return it != m_entries.end() && it->avatar == avatar ? &*it : nullptr;
}

QuantizedPose PoseHistory::predict(const Entry& entry, PosePrediction prediction,
                                   std::uint32_t time_ms) const {
    if (prediction != PosePrediction::Extrapolate || !entry.has_before) {
        return entry.last;
    }
    const std::uint32_t dt1 = time_ms - m_time_ms;
    const std::uint32_t dt0 = m_time_ms - m_before_time_ms;
    if (dt0 == 0 || dt0 > kMaxExtrapolationMs || dt1 > kMaxExtrapolationMs) {
        return entry.last;
    }
    // last + (last − before) · dt1 / dt0, rounded half up, clamped to the value's range: at an
    // even rate (dt1 = dt0) exactly 2 · last − before.
    QuantizedPose p = entry.last;
    if (dt1 == dt0) {
        for (std::size_t k = 0; k < kValueCount; ++k) {
            const std::int64_t v =
                2 * static_cast<std::int64_t>(valueAt(entry.last, k)) - valueAt(entry.before, k);
            valueAt(p, k) =
                static_cast<std::int32_t>(std::clamp<std::int64_t>(v, -limitOf(k), limitOf(k)));
        }
        return p;
    }
    for (std::size_t k = 0; k < kValueCount; ++k) {
        const std::int64_t v = valueAt(entry.last, k);
        const std::int64_t velocity = v - valueAt(entry.before, k);
        const std::int64_t step =
            floorDiv(2 * velocity * dt1 + dt0, 2 * static_cast<std::int64_t>(dt0));
        valueAt(p, k) =
            static_cast<std::int32_t>(std::clamp<std::int64_t>(v + step, -limitOf(k), limitOf(k)));
    }
    return p;
}

PoseHistory PoseHistory::after(const PoseStreamFrame& frame) const {
    PoseHistory next;
    next.m_holds = true;
    next.m_seq = frame.seq;
    next.m_time_ms = frame.time_ms;
    next.m_before_time_ms = m_time_ms;
    next.m_entries.reserve(frame.avatars.size());
    for (const PredictedAvatar& a : frame.avatars) {
        Entry e;
        e.avatar = a.avatar;
        e.last = a.pose;
        if (a.prediction != PosePrediction::None) {
            if (const Entry* held = find(a.avatar)) {
                e.before = held->last;
                e.has_before = true;
            }
        }
        next.m_entries.push_back(e);
    }
    return next;
}

// ---- encoder -------------------------------------------------------------------------------

std::string PoseStreamEncoder::encode(const PoseSnapshot& snapshot) {
    std::vector<std::pair<AvatarId, QuantizedPose>> avatars;
    avatars.reserve(snapshot.avatars.size());
    std::vector<const AvatarPose*> sorted;
    sorted.reserve(snapshot.avatars.size());
    for (const AvatarPose& a : snapshot.avatars) {
        sorted.push_back(&a);
    }
    std::stable_sort(sorted.begin(), sorted.end(), [](const AvatarPose* a, const AvatarPose* b) {
        return a->avatar < b->avatar;
    });
    for (const AvatarPose* a : sorted) {
        if (!avatars.empty() && avatars.back().first == a->avatar) {
            continue;
        }
        const PoseHistory::Entry* held = m_history.find(a->avatar);
        avatars.emplace_back(a->avatar, quantizePose(*a, held != nullptr ? &held->last : nullptr));
    }
    return encode(snapshot.time_ms, avatars);
}

std::string PoseStreamEncoder::encode(
    std::uint32_t time_ms, const std::vector<std::pair<AvatarId, QuantizedPose>>& avatars) {
    PoseStreamFrame frame;
    frame.time_ms = time_ms;
    frame.seq = m_next_seq++;
    frame.key = !m_history.holds();
    frame.avatars.reserve(avatars.size());
    std::string out;
    out.reserve(16 + avatars.size() * 32);
    binary::putHeader(out, binary::kKindPose, static_cast<std::uint8_t>(kPoseStreamFrameVersion),
                      frame.key ? kFlagKey : 0, time_ms);
    varint::put(out, frame.seq);
    varint::put(out, static_cast<std::uint32_t>(avatars.size()));
    bits::BitWriter w(out);
    std::int64_t previous = -1;
    for (const auto& [id, pose] : avatars) {
        if (static_cast<std::int64_t>(id) <= previous) {
            continue;
        }
        PredictedAvatar a;
        a.avatar = id;
        a.pose = pose;
        QuantizedPose predicted;
        int best = kWholeBits;
        if (const PoseHistory::Entry* entry = frame.key ? nullptr : m_history.find(id)) {
            for (PosePrediction p : {PosePrediction::Hold, PosePrediction::Extrapolate}) {
                if (p == PosePrediction::Extrapolate && !entry->has_before) {
                    continue;
                }
                const QuantizedPose candidate = m_history.predict(*entry, p, time_ms);
                const int bits = residualBits(pose, candidate);
                if (bits <= best) {
                    best = bits;
                    a.prediction = p;
                    predicted = candidate;
                }
            }
        }
        w.putUnsigned(static_cast<std::uint32_t>(id - previous - 1));
        previous = id;
        w.put(static_cast<std::uint32_t>(a.prediction), 2);
        for (std::size_t k = 0; k < kValueCount; ++k) {
            if (a.prediction == PosePrediction::None) {
                const int width = wholeWidthOf(k);
                w.put(static_cast<std::uint32_t>(valueAt(pose, k)) & ((1u << width) - 1), width);
            } else {
                w.putSigned(valueAt(pose, k) - valueAt(predicted, k));
            }
        }
        frame.avatars.push_back(a);
    }
    w.flush();
    m_history = m_history.after(frame);
    m_last = std::move(frame);
    return out;
}

// ---- decoder -------------------------------------------------------------------------------

PoseStreamDecodeResult PoseStreamDecoder::decode(std::string_view bytes,
                                                 const DecodeLimits& limits) {
    try {
        PoseHistory next;
        PoseStreamDecodeResult result = decodeFrame(bytes, limits, m_history, next);
        if (std::holds_alternative<PoseStreamFrame>(result)) {
            m_history = std::move(next);
        }
        return result;
    } catch (const std::exception& e) {
        return ProtocolError{"internal", std::string("decoder failure: ") + e.what(), ""};
    }
}

// ---- meaning -------------------------------------------------------------------------------

nlohmann::json toMeaning(const PoseStreamFrame& frame) {
    nlohmann::json avatars = nlohmann::json::array();
    for (const PredictedAvatar& a : frame.avatars) {
        nlohmann::json rotations = nlohmann::json::array();
        for (const auto& r : a.pose.rotations) {
            rotations.push_back(r);
        }
        avatars.push_back({{"avatar", a.avatar},
                           {"prediction", predictionName(a.prediction)},
                           {"root_mm", a.pose.root_mm},
                           {"rotations", rotations}});
    }
    return {
        {"time_ms", frame.time_ms}, {"seq", frame.seq}, {"key", frame.key}, {"avatars", avatars}};
}

bool poseStreamFromMeaning(const nlohmann::json& meaning, PoseStreamFrame& frame) {
    try {
        if (!meaning.is_object() || !meaning.contains("time_ms") ||
            !meaning["time_ms"].is_number_unsigned() || !meaning.contains("avatars") ||
            !meaning["avatars"].is_array()) {
            return false;
        }
        frame = PoseStreamFrame{};
        frame.time_ms = meaning["time_ms"].get<std::uint32_t>();
        frame.key = meaning.value("key", false);
        frame.seq = meaning.value("seq", 0u);
        for (const auto& j : meaning["avatars"]) {
            PredictedAvatar a;
            if (!j.is_object() || !j.contains("avatar") || !j["avatar"].is_number_unsigned() ||
                !j.contains("root_mm") || !j.contains("rotations") || !j["rotations"].is_array() ||
                j["rotations"].size() != kPartCount) {
                return false;
            }
            if (j["avatar"].get<std::uint64_t>() > 65535) {
                return false;
            }
            a.avatar = j["avatar"].get<AvatarId>();
            a.pose.root_mm = j["root_mm"].get<std::array<std::int32_t, 3>>();
            for (std::size_t part = 0; part < kPartCount; ++part) {
                a.pose.rotations[part] = j["rotations"][part].get<std::array<std::int32_t, 4>>();
            }
            const std::string p = j.value("prediction", std::string("none"));
            if (p != "none" && p != "hold" && p != "extrapolate") {
                return false;
            }
            a.prediction = p == "hold"          ? PosePrediction::Hold
                           : p == "extrapolate" ? PosePrediction::Extrapolate
                                                : PosePrediction::None;
            frame.avatars.push_back(a);
        }
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace feint::protocol
