#include "protocol/PoseCodec.h"

#include "protocol/ProtocolVersion.h"

#include "ByteOrder.h"
#include "FrameHeader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>

namespace feint::protocol {
namespace {

constexpr binary::HeaderRules kPoseRules{binary::kKindPose,
                                         static_cast<std::uint8_t>(kPoseFrameVersion),
                                         0,
                                         kPoseHeaderBytes,
                                         "shorter than the pose header",
                                         "not a pose snapshot",
                                         "pose frame of another protocol version"};
constexpr double kSqrt2 = 1.4142135623730951;
constexpr std::uint32_t kComponentMax = 1022;  // 1023 levels: 511 is exactly zero
constexpr double kRootLevels = 65535.0;

using bytes::getU16;
using bytes::getU32;
using bytes::putU16;
using bytes::putU32;

void putF32(std::string& out, float f) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof bits);
    putU32(out, bits);
}

float getF32(std::string_view in, std::size_t at) {
    const std::uint32_t bits = getU32(in, at);
    float f = 0.0f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

std::uint32_t quantizeRoot(float value, float lo, float hi) {
    const double t = (static_cast<double>(value) - lo) / (static_cast<double>(hi) - lo);
    const double q = std::round((std::isnan(t) ? 0.0 : t) * kRootLevels);
    return static_cast<std::uint32_t>(std::clamp(q, 0.0, kRootLevels));
}

float dequantizeRoot(std::uint32_t q, float lo, float hi) {
    return static_cast<float>(lo + q * ((static_cast<double>(hi) - lo) / kRootLevels));
}

std::string path(std::size_t avatar, const char* field) {
    return "/avatars/" + std::to_string(avatar) + "/" + field;
}

PoseDecodeResult decode(std::string_view in, const DecodeLimits& limits) {
    if (const std::optional<ProtocolError> refused = binary::checkHeader(in, limits, kPoseRules)) {
        return *refused;
    }
    PoseSnapshot snapshot;
    snapshot.time_ms = binary::timeOf(in);
    for (int axis = 0; axis < 3; ++axis) {
        snapshot.bounds_min_m[axis] = getF32(in, 8 + 4 * static_cast<std::size_t>(axis));
        snapshot.bounds_max_m[axis] = getF32(in, 20 + 4 * static_cast<std::size_t>(axis));
        const float lo = snapshot.bounds_min_m[axis];
        const float hi = snapshot.bounds_max_m[axis];
        if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
            return ProtocolError{"bad_value", "bounds must be finite with min < max",
                                 "/bounds_max_m/" + std::to_string(axis)};
        }
    }
    const std::size_t count = getU16(in, 32);
    if (in.size() != kPoseHeaderBytes + count * kPoseAvatarBytes) {
        return ProtocolError{"bad_binary",
                             "length does not match " + std::to_string(count) + " avatars",
                             "/avatars"};
    }
    snapshot.avatars.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t at = kPoseHeaderBytes + i * kPoseAvatarBytes;
        AvatarPose& pose = snapshot.avatars[i];
        pose.avatar = static_cast<AvatarId>(getU16(in, at));
        for (int axis = 0; axis < 3; ++axis) {
            pose.root_m[axis] =
                dequantizeRoot(getU16(in, at + 2 + 2 * static_cast<std::size_t>(axis)),
                               snapshot.bounds_min_m[axis], snapshot.bounds_max_m[axis]);
        }
        for (std::size_t part = 0; part < kPartCount; ++part) {
            if (!unpackRotation(getU32(in, at + 8 + 4 * part), pose.rotations[part])) {
                return ProtocolError{"out_of_range", "not a unit quaternion",
                                     path(i, "rotations/") + std::to_string(part)};
            }
        }
    }
    return snapshot;
}

nlohmann::json vec(const glm::vec3& v) {
    return nlohmann::json::array({v.x, v.y, v.z});
}

bool readVec3(const nlohmann::json& j, glm::vec3& out) {
    if (!j.is_array() || j.size() != 3)
        return false;
    for (std::size_t i = 0; i < 3; ++i) {
        if (!j[i].is_number())
            return false;
        out[static_cast<int>(i)] = j[i].get<float>();
    }
    return true;
}

}  // namespace

std::uint32_t packRotation(const glm::quat& rotation) {
    double q[4] = {rotation.x, rotation.y, rotation.z, rotation.w};
    const double length = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!std::isfinite(length) || length < 1e-12) {
        q[0] = q[1] = q[2] = 0.0;
        q[3] = 1.0;
    } else {
        for (double& c : q)
            c /= length;
    }
    int largest = 0;
    for (int i = 1; i < 4; ++i) {
        if (std::fabs(q[i]) > std::fabs(q[largest]))
            largest = i;
    }
    const double sign = q[largest] < 0.0 ? -1.0 : 1.0;
    std::uint32_t bits = static_cast<std::uint32_t>(largest) << 30;
    int shift = 20;
    for (int i = 0; i < 4; ++i) {
        if (i == largest)
            continue;
        const double u = std::round((sign * q[i] * kSqrt2 + 1.0) * 511.0);
        bits |= static_cast<std::uint32_t>(std::clamp(u, 0.0, double(kComponentMax))) << shift;
        shift -= 10;
    }
    return bits;
}

bool unpackRotation(std::uint32_t bits, glm::quat& rotation) {
    const int largest = static_cast<int>(bits >> 30);
    double q[4] = {0.0, 0.0, 0.0, 0.0};
    double sum = 0.0;
    int shift = 20;
    for (int i = 0; i < 4; ++i) {
        if (i == largest)
            continue;
        const std::uint32_t u = (bits >> shift) & 0x3ff;
        shift -= 10;
        if (u > kComponentMax)
            return false;
        q[i] = (u / 511.0 - 1.0) / kSqrt2;
        sum += q[i] * q[i];
    }
    if (sum > 1.0)
        return false;
    q[largest] = std::sqrt(1.0 - sum);
    rotation = glm::quat(static_cast<float>(q[3]), static_cast<float>(q[0]),
                         static_cast<float>(q[1]), static_cast<float>(q[2]));
    return true;
}

std::string encodePoseSnapshot(const PoseSnapshot& snapshot) {
    std::string out;
    const std::size_t count = std::min<std::size_t>(snapshot.avatars.size(), 65535);
    out.reserve(kPoseHeaderBytes + count * kPoseAvatarBytes);
    binary::putHeader(out, binary::kKindPose, static_cast<std::uint8_t>(kPoseFrameVersion), 0,
                      snapshot.time_ms);
    for (int axis = 0; axis < 3; ++axis)
        putF32(out, snapshot.bounds_min_m[axis]);
    for (int axis = 0; axis < 3; ++axis)
        putF32(out, snapshot.bounds_max_m[axis]);
    putU16(out, static_cast<std::uint32_t>(count));
    for (std::size_t i = 0; i < count; ++i) {
        const AvatarPose& pose = snapshot.avatars[i];
        putU16(out, pose.avatar);
        for (int axis = 0; axis < 3; ++axis) {
            putU16(out, quantizeRoot(pose.root_m[axis], snapshot.bounds_min_m[axis],
                                     snapshot.bounds_max_m[axis]));
        }
        for (const glm::quat& rotation : pose.rotations)
            putU32(out, packRotation(rotation));
    }
    return out;
}

PoseDecodeResult decodePoseSnapshot(std::string_view bytes, const DecodeLimits& limits) {
    try {
        return decode(bytes, limits);
    } catch (const std::exception& e) {
        return ProtocolError{"internal", std::string("decoder failure: ") + e.what(), ""};
    }
}

nlohmann::json toMeaning(const PoseSnapshot& snapshot) {
    nlohmann::json avatars = nlohmann::json::array();
    for (const AvatarPose& pose : snapshot.avatars) {
        nlohmann::json rotations = nlohmann::json::array();
        for (const glm::quat& r : pose.rotations) {
            rotations.push_back(nlohmann::json::array({r.x, r.y, r.z, r.w}));
        }
        avatars.push_back(
            {{"avatar", pose.avatar}, {"root_m", vec(pose.root_m)}, {"rotations", rotations}});
    }
    return {{"time_ms", snapshot.time_ms},
            {"bounds_min_m", vec(snapshot.bounds_min_m)},
            {"bounds_max_m", vec(snapshot.bounds_max_m)},
            {"avatars", avatars}};
}

PoseDecodeResult poseSnapshotFromMeaning(const nlohmann::json& meaning) {
    try {
        const auto bad = [](const char* field) {
            return ProtocolError{"bad_value", "not a pose snapshot meaning", field};
        };
        if (!meaning.is_object())
            return bad("");
        PoseSnapshot snapshot;
        if (!meaning.contains("time_ms") || !meaning["time_ms"].is_number_unsigned())
            return bad("/time_ms");
        snapshot.time_ms = meaning["time_ms"].get<std::uint32_t>();
        if (!meaning.contains("bounds_min_m") ||
            !readVec3(meaning["bounds_min_m"], snapshot.bounds_min_m))
            return bad("/bounds_min_m");
        if (!meaning.contains("bounds_max_m") ||
            !readVec3(meaning["bounds_max_m"], snapshot.bounds_max_m))
            return bad("/bounds_max_m");
        if (!meaning.contains("avatars") || !meaning["avatars"].is_array())
            return bad("/avatars");
        for (const auto& a : meaning["avatars"]) {
            AvatarPose pose;
            if (!a.is_object() || !a.contains("avatar") || !a["avatar"].is_number_unsigned() ||
                !a.contains("root_m") || !readVec3(a["root_m"], pose.root_m) ||
                !a.contains("rotations") || !a["rotations"].is_array() ||
                a["rotations"].size() != kPartCount)
                return bad("/avatars");
            pose.avatar = a["avatar"].get<AvatarId>();
            for (std::size_t p = 0; p < kPartCount; ++p) {
                const auto& r = a["rotations"][p];
                if (!r.is_array() || r.size() != 4)
                    return bad("/avatars");
                for (std::size_t c = 0; c < 4; ++c) {
                    if (!r[c].is_number())
                        return bad("/avatars");
                }
                pose.rotations[p] = glm::quat(r[3].get<float>(), r[0].get<float>(),
                                              r[1].get<float>(), r[2].get<float>());
            }
            snapshot.avatars.push_back(pose);
        }
        return snapshot;
    } catch (const std::exception& e) {
        return ProtocolError{"internal", std::string("meaning failure: ") + e.what(), ""};
    }
}

}  // namespace feint::protocol
