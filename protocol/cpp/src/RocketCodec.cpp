#include "protocol/RocketCodec.h"

#include "FieldRules.h"
#include "FrameHeader.h"
#include "Varint.h"
#include "protocol/JsonCodec.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace feint::protocol {
namespace {

using detail::kHealth;
using detail::kMaxHealthTenths;
using detail::kMaxId16;
using detail::kMaxMillimetres;
using detail::kMaxOffsetMs;
using detail::kMaxSpeedMmps;
using detail::kMaxU32;
using detail::kMetres;

constexpr binary::HeaderRules kRocketRules{binary::kKindRockets,
                                           static_cast<std::uint8_t>(kRocketFrameVersion),
                                           0,
                                           kRocketHeaderBytes + 3,
                                           "shorter than the rocket events header",
                                           "not a rocket events frame",
                                           "rocket events frame of another format version"};
constexpr std::uint32_t kMaxPart = 15;
// The fewest bytes a record takes: a frame's count beyond what is left cannot be right.
constexpr std::size_t kMinLaunchBytes = 9;
constexpr std::size_t kMinEndBytes = 5;
constexpr std::size_t kMinHealthBytes = 2;

/// A value in wire units, rounded and clamped as the JSON writer does.
std::int64_t wire(double value, double scale, std::int64_t lo, std::int64_t hi) {
    const double scaled = std::isnan(value) ? 0.0 : std::round(value * scale);
    return static_cast<std::int64_t>(
        std::clamp(scaled, static_cast<double>(lo), static_cast<double>(hi)));
}

void putSigned(std::string& out, std::int64_t v) {
    varint::put(out, varint::zigzag(static_cast<std::int32_t>(v)));
}

void putVec(std::string& out, const glm::vec3& v, std::int64_t max) {
    for (int k = 0; k < 3; ++k) {
        putSigned(out, wire(v[k], kMetres, -max, max));
    }
}

ProtocolError error(std::string code, std::string message, std::string field) {
    return ProtocolError{std::move(code), std::move(message), std::move(field)};
}

/// Reads the records of one frame in order, keeping the first failure.
class Reader {
  public:
    explicit Reader(std::string_view in) : m_in(in) {}

    std::size_t left() const { return m_in.size() - m_at; }
    bool done() const { return m_at == m_in.size(); }
    bool failed() const { return m_error.has_value(); }
    ProtocolError takeError() { return std::move(*m_error); }
    void fail(std::string code, std::string message, std::string field) {
        if (!m_error) {
            m_error = error(std::move(code), std::move(message), std::move(field));
        }
    }

    /// The next varint; false (and the failure kept) when it is not one or a read failed before.
    bool next(std::uint32_t& v, const std::string& field, const char* message = "not a varint") {
        if (failed()) {
            return false;
        }
        if (!varint::get(m_in, m_at, v)) {
            fail("bad_binary", message, field);
            return false;
        }
        return true;
    }

    /// An unsigned varint of at most `max`.
    std::uint32_t unsignedValue(std::int64_t max, const std::string& field) {
        std::uint32_t v = 0;
        if (!next(v, field)) {
            return 0;
        }
        if (v > max) {
            fail("out_of_range", "above " + std::to_string(max), field);
            return 0;
        }
        return v;
    }

    /// A zigzag varint within ±max.
    std::int64_t signedValue(std::int64_t max, const std::string& field) {
        std::uint32_t v = 0;
        if (!next(v, field)) {
            return 0;
        }
        const std::int64_t value = varint::unzigzag(v);
        if (value < -max || value > max) {
            fail("out_of_range", "beyond ±" + std::to_string(max), field);
            return 0;
        }
        return value;
    }

    /// Three zigzag varints within ±max, in metres (or m/s).
    glm::vec3 vec(std::int64_t max, const std::string& field) {
        glm::vec3 v{0.0f};
        for (int k = 0; k < 3; ++k) {
            v[k] = static_cast<float>(
                static_cast<double>(signedValue(max, field + "/" + std::to_string(k))) / kMetres);
        }
        return v;
    }

    /// The id of record `i` of a list from its delta: the previous id plus it, at most `max`,
    /// strictly increasing.
    std::int64_t id(std::int64_t previous, std::size_t i, std::int64_t max,
                    const std::string& field, const char* order_message) {
        std::uint32_t delta = 0;
        if (!next(delta, field)) {
            return 0;
        }
        const std::int64_t id = (i == 0 ? 0 : previous) + delta;
        if (id > max) {
            fail("out_of_range", "id above " + std::to_string(max), field);
            return 0;
        }
        if (i > 0 && delta == 0) {
            fail("bad_value", order_message, field);
            return 0;
        }
        return id;
    }

    /// A list's count, checked against the bytes left.
    std::uint32_t count(const char* list, std::size_t min_record_bytes, const char* what) {
        std::uint32_t n = 0;
        if (!next(n, list, "the count is not a varint")) {
            return 0;
        }
        if (n > left() / min_record_bytes) {
            fail("bad_binary", "length does not match " + std::to_string(n) + " " + what, list);
            return 0;
        }
        return n;
    }

  private:
    std::string_view m_in;
    std::size_t m_at = kRocketHeaderBytes;
    std::optional<ProtocolError> m_error;
};

std::string path(const char* list, std::size_t i, const char* field) {
    return std::string(list) + "/" + std::to_string(i) + "/" + field;
}

}  // namespace

RocketFrame rocketFrame(std::uint32_t time_ms, std::vector<RocketLaunched> launched,
                        std::vector<RocketEnded> ended, const std::vector<HealthChanged>& health) {
    RocketFrame frame;
    frame.time_ms = time_ms;
    const auto by_rocket = [](const auto& a, const auto& b) { return a.rocket < b.rocket; };
    std::sort(launched.begin(), launched.end(), by_rocket);
    std::sort(ended.begin(), ended.end(), by_rocket);
    frame.launched = std::move(launched);
    frame.ended = std::move(ended);
    std::map<AvatarId, float> last;
    for (const HealthChanged& h : health) {
        last[h.avatar] = h.health;
    }
    for (const auto& [avatar, hp] : last) {
        frame.health.push_back({avatar, hp});
    }
    return frame;
}

std::string encodeRockets(const RocketFrame& frame) {
    std::string out;
    out.reserve(kRocketHeaderBytes + 3 + 24 * frame.launched.size() + 16 * frame.ended.size() +
                4 * frame.health.size());
    binary::putHeader(out, binary::kKindRockets, static_cast<std::uint8_t>(kRocketFrameVersion), 0,
                      frame.time_ms);
    varint::put(out, static_cast<std::uint32_t>(frame.launched.size()));
    RocketId rocket = 0;
    for (const RocketLaunched& l : frame.launched) {
        varint::put(out, l.rocket - rocket);
        rocket = l.rocket;
        varint::put(out, l.shooter);
        putVec(out, l.position_m, kMaxMillimetres);
        putVec(out, l.velocity_mps, kMaxSpeedMmps);
        varint::put(
            out, static_cast<std::uint32_t>(std::clamp<std::int64_t>(l.life_ms, 0, kMaxOffsetMs)));
    }
    varint::put(out, static_cast<std::uint32_t>(frame.ended.size()));
    rocket = 0;
    for (const RocketEnded& e : frame.ended) {
        varint::put(out, e.rocket - rocket);
        rocket = e.rocket;
        varint::put(out, static_cast<std::uint32_t>(e.outcome));
        putVec(out, e.position_m, kMaxMillimetres);
        if (e.outcome == RocketOutcome::Hit) {
            varint::put(out, e.avatar.value_or(0));
            varint::put(
                out, static_cast<std::uint32_t>(std::clamp<int>(e.part.value_or(0), 0, kMaxPart)));
            varint::put(out, static_cast<std::uint32_t>(
                                 wire(e.damage.value_or(0.0f), kHealth, 0, kMaxHealthTenths)));
        }
    }
    varint::put(out, static_cast<std::uint32_t>(frame.health.size()));
    AvatarId avatar = 0;
    for (const HealthChanged& h : frame.health) {
        varint::put(out, static_cast<std::uint32_t>(h.avatar - avatar));
        avatar = h.avatar;
        varint::put(out, static_cast<std::uint32_t>(wire(h.health, kHealth, 0, kMaxHealthTenths)));
    }
    return out;
}

RocketDecodeResult decodeRockets(std::string_view in, const DecodeLimits& limits) {
    if (const std::optional<ProtocolError> refused =
            binary::checkHeader(in, limits, kRocketRules)) {
        return *refused;
    }
    RocketFrame frame;
    frame.time_ms = binary::timeOf(in);
    Reader r(in);
    const char* const kRocketOrder = "rockets must be in increasing order";

    const std::uint32_t launches = r.count("/launched", kMinLaunchBytes, "launches");
    std::int64_t rocket = 0;
    for (std::uint32_t i = 0; i < launches && !r.failed(); ++i) {
        RocketLaunched l;
        rocket = r.id(rocket, i, kMaxU32, path("/launched", i, "rocket"), kRocketOrder);
        l.rocket = static_cast<RocketId>(rocket);
        l.shooter =
            static_cast<PlayerId>(r.unsignedValue(kMaxId16, path("/launched", i, "shooter")));
        l.position_m = r.vec(kMaxMillimetres, path("/launched", i, "position_m"));
        l.velocity_mps = r.vec(kMaxSpeedMmps, path("/launched", i, "velocity_mps"));
        l.life_ms =
            static_cast<int>(r.unsignedValue(kMaxOffsetMs, path("/launched", i, "life_ms")));
        frame.launched.push_back(l);
    }

    const std::uint32_t ends = r.count("/ended", kMinEndBytes, "ends");
    rocket = 0;
    for (std::uint32_t i = 0; i < ends && !r.failed(); ++i) {
        RocketEnded e;
        rocket = r.id(rocket, i, kMaxU32, path("/ended", i, "rocket"), kRocketOrder);
        e.rocket = static_cast<RocketId>(rocket);
        const std::string how_field = path("/ended", i, "outcome");
        const std::uint32_t how =
            r.unsignedValue(std::numeric_limits<std::uint32_t>::max(), how_field);
        if (how >= kRocketOutcomeNames.size()) {
            r.fail("bad_value", "unknown outcome", how_field);
            break;
        }
        e.outcome = static_cast<RocketOutcome>(how);
        e.position_m = r.vec(kMaxMillimetres, path("/ended", i, "position_m"));
        if (e.outcome == RocketOutcome::Hit) {
            e.avatar =
                static_cast<AvatarId>(r.unsignedValue(kMaxId16, path("/ended", i, "avatar")));
            e.part = static_cast<int>(r.unsignedValue(kMaxPart, path("/ended", i, "part")));
            e.damage = static_cast<float>(
                r.unsignedValue(kMaxHealthTenths, path("/ended", i, "damage")) / kHealth);
        }
        frame.ended.push_back(e);
    }

    const std::uint32_t changes = r.count("/health", kMinHealthBytes, "health changes");
    std::int64_t avatar = 0;
    for (std::uint32_t i = 0; i < changes && !r.failed(); ++i) {
        HealthChanged h;
        avatar = r.id(avatar, i, kMaxId16, path("/health", i, "avatar"),
                      "one health record an avatar, in increasing order");
        h.avatar = static_cast<AvatarId>(avatar);
        h.health = static_cast<float>(
            r.unsignedValue(kMaxHealthTenths, path("/health", i, "health")) / kHealth);
        frame.health.push_back(h);
    }
    if (r.failed()) {
        return r.takeError();
    }
    if (!r.done()) {
        return error("bad_binary", "bytes after the last health record", "/health");
    }
    return frame;
}

Events asEvents(const RocketFrame& frame) {
    Events events;
    events.time_ms = frame.time_ms;
    events.launched = frame.launched;
    events.ended = frame.ended;
    events.health = frame.health;
    return events;
}

nlohmann::json toMeaning(const RocketFrame& frame) {
    const nlohmann::json events = toMeaning(ServerMessage(asEvents(frame)));
    return {{"time_ms", frame.time_ms},
            {"launched", events.at("launched")},
            {"ended", events.at("ended")},
            {"health", events.at("health")}};
}

RocketDecodeResult rocketsFromMeaning(const nlohmann::json& meaning) {
    if (!meaning.is_object()) {
        return error("not_an_object", "a frame's meaning is an object", "");
    }
    // The lists are an events message's: read them as one, then check the frame's order.
    nlohmann::json events = {{"type", "events"}};
    for (const char* key : {"time_ms", "launched", "ended", "health"}) {
        if (meaning.contains(key)) {
            events[key] = meaning.at(key);
        }
    }
    ServerDecodeResult decoded = serverMessageFromMeaning(events);
    if (const auto* err = std::get_if<ProtocolError>(&decoded)) {
        return *err;
    }
    const auto* e = std::get_if<Events>(&std::get<ServerMessage>(decoded));
    if (e == nullptr || e->time_ms > static_cast<std::int64_t>(kMaxU32)) {
        return error("bad_value", "time_ms must be an unsigned 32-bit integer", "/time_ms");
    }
    RocketFrame frame;
    frame.time_ms = static_cast<std::uint32_t>(e->time_ms);
    frame.launched = e->launched;
    frame.ended = e->ended;
    frame.health = e->health;
    for (std::size_t i = 1; i < frame.launched.size(); ++i) {
        if (frame.launched[i].rocket <= frame.launched[i - 1].rocket) {
            return error("bad_value", "rockets must be in increasing order",
                         path("/launched", i, "rocket"));
        }
    }
    for (std::size_t i = 1; i < frame.ended.size(); ++i) {
        if (frame.ended[i].rocket <= frame.ended[i - 1].rocket) {
            return error("bad_value", "rockets must be in increasing order",
                         path("/ended", i, "rocket"));
        }
    }
    for (std::size_t i = 1; i < frame.health.size(); ++i) {
        if (frame.health[i].avatar <= frame.health[i - 1].avatar) {
            return error("bad_value", "one health record an avatar, in increasing order",
                         path("/health", i, "avatar"));
        }
    }
    return frame;
}

}  // namespace feint::protocol
