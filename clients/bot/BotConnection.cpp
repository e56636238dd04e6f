#include "bot/BotConnection.h"

#include "motion/ForwardKinematics.h"
#include "protocol/JsonCodec.h"
#include "protocol/PoseCodec.h"
#include "protocol/ProtocolVersion.h"
#include "protocol/RocketCodec.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace feint::bot {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDefaultRoomSpeedMps = 25.0;  // arena_crowd's fire speed, until one is seen
constexpr double kEyeHeightM = 1.7;
constexpr double kCameraPeriodMs = 100.0;  // 10 Hz: under the protocol's 20 Hz
constexpr double kAimToleranceRad = 3.0 * kPi / 180.0;
constexpr double kTurnRateRadPerS = kPi;  // a player turns at most half a turn a second

float wrapPi(float a) {
    while (a > kPi) {
        a -= static_cast<float>(2.0 * kPi);
    }
    while (a < -kPi) {
        a += static_cast<float>(2.0 * kPi);
    }
    return a;
}

bool reconnectable(int code) {
    return code == 1001 || code == 1012 || code == 1013 || code == 1006;
}

}  // namespace

BotConnection::BotConnection(WsClient& client, SharedData& shared, const BotSettings& settings,
                             int index, BotMode mode, std::uint32_t seed,
                             std::chrono::steady_clock::time_point epoch, Fatal fatal)
    : m_client(client),
      m_shared(shared),
      m_settings(settings),
      m_index(index),
      m_mode(mode),
      m_epoch(epoch),
      m_fatal(std::move(fatal)),
      m_rng(seed),
      m_model({settings.pitch_deg, settings.dist_m,
               settings.speed_mps > 0.0 ? settings.speed_mps : kDefaultRoomSpeedMps,
               seed * 7919u + 1u}),
      m_route(PilotRoute::parse(settings.route)) {}

void BotConnection::start(double now_ms) {
    m_now_ms = now_ms;
    std::error_code ec;
    WsClient::connection_ptr con = m_client.get_connection(m_shared.server().webSocketUrl(), ec);
    if (ec) {
        m_fatal("cannot open " + m_shared.server().webSocketUrl() + ": " + ec.message());
        m_state = State::Done;
        return;
    }
    con->set_open_handshake_timeout(10000);
    con->set_close_handshake_timeout(2000);
    // No Nagle: a fire request goes out at once, not after the ACK of the frame before it.
    con->set_tcp_pre_init_handler([this](websocketpp::connection_hdl h) {
        std::error_code e;
        WsClient::connection_ptr c = m_client.get_con_from_hdl(h, e);
        if (!e && c) {
            c->get_socket().set_option(asio::ip::tcp::no_delay(true), e);
        }
    });
    con->set_open_handler([this](websocketpp::connection_hdl) { onOpen(); });
    con->set_close_handler([this](websocketpp::connection_hdl) { onClose(false); });
    con->set_fail_handler([this](websocketpp::connection_hdl) { onClose(true); });
    con->set_message_handler(
        [this](websocketpp::connection_hdl, WsClient::message_ptr m) { onMessage(m); });
    m_hdl = con->get_handle();
    m_state = State::Connecting;
    m_we_closed = false;
    m_client.connect(con);
}

void BotConnection::onOpen() {
    m_now_ms = clockMs();
    m_state = State::Open;
    m_open_since_ms = m_now_ms;
    protocol::Hello hello;
    hello.versions = protocol::supportedVersions();
    switch (m_mode) {
        case BotMode::Fire:
        case BotMode::Aim:
            hello.role = protocol::Role::Shooter;
            break;
        case BotMode::Pilot:
            hello.role = protocol::Role::Pilot;
            if (m_settings.avatar >= 0) {
                hello.avatar = static_cast<protocol::AvatarId>(m_settings.avatar);
            }
            break;
        case BotMode::Watch:
            hello.role = protocol::Role::Spectator;
            break;
    }
    hello.room = m_settings.room;
    hello.name = m_settings.name + " " + std::to_string(m_index);
    send(hello);
    m_next_ping_ms = m_now_ms;
}

void BotConnection::onClose(bool failed) {
    m_now_ms = clockMs();
    std::error_code ec;
    WsClient::connection_ptr con = m_client.get_con_from_hdl(m_hdl, ec);
    const int code = failed || !con ? 1006 : static_cast<int>(con->get_remote_close_code());
    if (m_state == State::Open || m_state == State::Joined || m_state == State::Closing) {
        m_stats.connected_s += (m_now_ms - m_open_since_ms) / 1000.0;
    }
    const bool was_joined = m_state == State::Joined || m_state == State::Open;
    m_welcome.reset();
    m_poses = protocol::PoseStreamDecoder{};  // the next connection's frames start with a key
    m_clock.reset();
    m_pings.clear();
    m_stats.unacked += static_cast<long long>(m_pending_acks.size());
    m_pending_acks.clear();
    m_pending_sent_ms.clear();
    if (m_we_closed) {
        m_state = State::Done;
        return;
    }
    if (was_joined || !failed) {
        ++m_stats.disconnects;
        ++m_stats.close_codes[code];
    }
    if (!m_draining && reconnectable(code) && !m_settings.unsafe_flood) {
        // Exponential backoff with jitter: 0.25 s, 0.5 s, ... up to 8 s.
        const double base = 250.0 * std::pow(2.0, std::min(m_backoff_step, 5));
        std::uniform_real_distribution<double> jitter(0.75, 1.25);
        m_reconnect_at_ms = m_now_ms + base * jitter(m_rng);
        ++m_backoff_step;
        m_state = State::Idle;
        return;
    }
    if (!was_joined && failed && m_stats.connects == 0 && !m_draining) {
        m_fatal("cannot connect to " + m_shared.server().webSocketUrl());
    }
    m_state = State::Done;
}

void BotConnection::send(const protocol::ClientMessage& message) {
    std::error_code ec;
    m_client.send(m_hdl, protocol::encode(message), websocketpp::frame::opcode::text, ec);
}

void BotConnection::closeNow(std::uint16_t code, const std::string& reason) {
    m_we_closed = true;
    m_state = State::Closing;
    std::error_code ec;
    m_client.close(m_hdl, code, reason, ec);
    if (ec) {
        m_state = State::Done;
    }
}

void BotConnection::abort() {
    if (m_state == State::Open || m_state == State::Joined) {
        closeNow(websocketpp::close::status::normal, "bot done");
    } else if (m_state == State::Connecting || m_state == State::Closing) {
        m_we_closed = true;
        std::error_code ec;
        WsClient::connection_ptr con = m_client.get_con_from_hdl(m_hdl, ec);
        if (con) {
            con->terminate(ec);
        }
    } else {
        m_state = State::Done;
    }
}

double BotConnection::clockMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - m_epoch)
        .count();
}

double BotConnection::serverNowS() const {
    return (m_now_ms + m_clock.offsetMs().value_or(0.0)) / 1000.0;
}

void BotConnection::onMessage(WsClient::message_ptr message) {
    m_now_ms = clockMs();
    const std::string& payload = message->get_payload();
    m_stats.bytes_received += static_cast<long long>(payload.size());
    ++m_stats.messages_received;
    if (message->get_opcode() == websocketpp::frame::opcode::binary) {
        const int kind = protocol::binaryFrameKind(payload);
        if (kind == 2) {
            onContinuations(payload);
        } else if (kind == 3) {
            onRockets(payload);
        } else {
            onPoses(payload);  // refuses anything that is not a pose frame either
        }
        return;
    }
    protocol::ServerDecodeResult decoded = protocol::decodeServerMessage(payload);
    if (const auto* err = std::get_if<protocol::ProtocolError>(&decoded)) {
        m_stats.protocolError("undecodable server frame: " + err->code + " at '" + err->field +
                              "': " + err->message);
        return;
    }
    handle(std::get<protocol::ServerMessage>(decoded));
}

void BotConnection::handle(const protocol::ServerMessage& message) {
    if (const auto* w = std::get_if<protocol::Welcome>(&message)) {
        onWelcome(*w);
        return;
    }
    if (const auto* e = std::get_if<protocol::ErrorMessage>(&message)) {
        ++m_stats.server_errors[e->code];
        m_stats.protocolError("server error " + e->code + " at '" + e->field + "': " + e->message);
        return;
    }
    if (!m_welcome) {
        m_stats.protocolError(std::string("'") + std::string(protocol::typeOf(message)) +
                              "' before welcome");
        return;
    }
    if (const auto* p = std::get_if<protocol::Pong>(&message)) {
        auto it = m_pings.find(p->id);
        if (it == m_pings.end()) {
            m_stats.protocolError("pong for an unknown ping " + std::to_string(p->id));
            return;
        }
        m_stats.rtt_ms.add(m_now_ms - it->second);
        m_clock.addSample(it->second, m_now_ms, static_cast<double>(p->server_time_ms));
        m_pings.erase(it);
        return;
    }
    if (const auto* k = std::get_if<protocol::Keyframe>(&message)) {
        onKeyframe(*k);
        return;
    }
    if (const auto* ev = std::get_if<protocol::Events>(&message)) {
        onEvents(*ev);
        return;
    }
    if (const auto* f = std::get_if<protocol::FireResult>(&message)) {
        onFireResult(*f);
        return;
    }
    // tree and op_ok are not asked for by the bot.
    m_stats.protocolError(std::string("unexpected '") + std::string(protocol::typeOf(message)) +
                          "'");
}

void BotConnection::onWelcome(const protocol::Welcome& welcome) {
    if (m_welcome) {
        m_stats.protocolError("connection " + std::to_string(m_index) + " (" +
                              std::string(modeName(m_mode)) + "): second welcome, player " +
                              std::to_string(welcome.player) + " after " +
                              std::to_string(m_welcome->player));
        return;
    }
    m_welcome = welcome;
    ++m_stats.connects;
    if (m_stats.connects > 1) {
        ++m_stats.reconnects;
    }
    m_backoff_step = 0;
    const bool needs_library = m_mode != BotMode::Watch ||
                               (m_settings.load ? m_settings.load_pose_hz : m_settings.pose_hz) > 0;
    try {
        if (needs_library) {
            m_library = &m_shared.library(welcome.library_url);
        }
        if (m_mode == BotMode::Pilot) {
            m_scene = &m_shared.scene(welcome.scene_url);
        }
    } catch (const std::exception& e) {
        m_fatal(e.what());
        abort();
    }
}

void BotConnection::onKeyframe(const protocol::Keyframe& keyframe) {
    // A split keyframe comes in parts 0 .. parts-1, in order; the state is whole with the last.
    const int part = keyframe.part.value_or(0);
    if (part != 0 && part != m_keyframe_next_part) {
        m_stats.protocolError("keyframe part " + std::to_string(part) + " where part " +
                              std::to_string(m_keyframe_next_part) + " was due");
    }
    m_mirror.applyKeyframe(keyframe);
    m_latest_t_ms = static_cast<double>(keyframe.time_ms);
    if (part == 0) {
        m_keyframe_rockets.clear();
    }
    for (const protocol::RocketLaunched& r : keyframe.rockets) {
        m_keyframe_rockets.insert(r.rocket);
    }
    if (keyframe.parts && part + 1 < *keyframe.parts) {
        m_keyframe_next_part = part + 1;
        return;
    }
    m_keyframe_next_part = 0;
    // Own rockets that ended while we did not hear (disconnected, or updates skipped): the
    // keyframe no longer lists them.
    const std::set<protocol::RocketId> live = std::move(m_keyframe_rockets);
    m_keyframe_rockets.clear();
    for (auto it = m_outstanding.begin(); it != m_outstanding.end();) {
        if (live.count(it->first) == 0) {
            ++m_stats.unseen;
            it = m_outstanding.erase(it);
        } else {
            it->second.launched = true;  // its launch event may have been skipped
            ++it;
        }
    }
    if (m_state == State::Open) {
        m_state = State::Joined;
        const int hz = m_settings.load ? m_settings.load_pose_hz : m_settings.pose_hz;
        if (m_mode == BotMode::Watch && hz > 0) {
            protocol::SubscribePoses sub;
            sub.rate_hz = std::min(hz, 30);
            if (m_settings.target >= 0) {
                sub.avatars.push_back(static_cast<protocol::AvatarId>(m_settings.target));
            }
            send(sub);
        }
    }
    m_last_events_ms = m_now_ms;
    m_last_stream_ms = m_now_ms;
    m_last_stream_t_ms = keyframe.time_ms;
}

void BotConnection::streamFrame(std::int64_t time_ms) {
    if (m_last_stream_ms >= 0.0) {
        const double gap = m_now_ms - m_last_stream_ms;
        m_stats.max_stream_gap_ms = std::max(m_stats.max_stream_gap_ms, gap);
        m_stats.max_stream_delay_ms = std::max(
            m_stats.max_stream_delay_ms, gap - static_cast<double>(time_ms - m_last_stream_t_ms));
    }
    m_last_stream_ms = m_now_ms;
    m_last_stream_t_ms = time_ms;
}

void BotConnection::onEvents(const protocol::Events& events) {
    ++m_stats.events_messages;
    streamFrame(events.time_ms);
    if (m_last_events_ms >= 0.0) {
        m_stats.max_event_gap_ms = std::max(m_stats.max_event_gap_ms, m_now_ms - m_last_events_ms);
    }
    m_last_events_ms = m_now_ms;
    if (const auto offset = m_clock.offsetMs()) {
        m_stats.event_latency_ms.add(m_now_ms + *offset - static_cast<double>(events.time_ms));
    }
    for (const protocol::AvatarSpawned& a : events.spawned) {
        m_stats.respawns_seen += m_mirror.has(a.avatar) ? 1 : 0;
    }
    m_mirror.applyEvents(events);
    m_latest_t_ms = static_cast<double>(events.time_ms);
    const protocol::PlayerId me = m_welcome->player;
    for (const protocol::KnockedOut& k : events.knockouts) {
        ++m_stats.knockouts_seen;
        m_stats.knockouts += k.by == me ? 1 : 0;
    }
    for (const protocol::RocketLaunched& l : events.launched) {
        if (l.shooter != me) {
            continue;
        }
        m_stats.speed_observed_mps = glm::length(l.velocity_mps);
        m_last_launch_t_ms = std::max(m_last_launch_t_ms, static_cast<double>(events.time_ms));
        auto it = m_outstanding.find(l.rocket);
        if (it == m_outstanding.end()) {
            m_launched_early.emplace(l.rocket, m_now_ms);
            continue;
        }
        if (it->second.launched) {
            m_stats.protocolError("rocket " + std::to_string(l.rocket) + " launched twice");
        } else {
            m_stats.fire_to_launch_ms.add(m_now_ms - it->second.sent_ms);
        }
        it->second.launched = true;
        // On the server's clock: a bot that reads late (a busy machine) still waits until the
        // stream it reads has passed the rocket's end.
        it->second.deadline_ms = static_cast<double>(events.time_ms) + l.life_ms + 2000.0;
    }
    for (const protocol::RocketEnded& e : events.ended) {
        auto it = m_outstanding.find(e.rocket);
        if (it == m_outstanding.end()) {
            if (m_ended.count(e.rocket) != 0) {
                m_stats.protocolError("rocket " + std::to_string(e.rocket) + " ended twice");
            }
            continue;  // someone else's
        }
        if (!it->second.launched) {
            m_stats.protocolError("rocket " + std::to_string(e.rocket) + " ended, never launched");
        }
        switch (e.outcome) {
            case protocol::RocketOutcome::Hit:
                ++m_stats.hit;
                break;
            case protocol::RocketOutcome::Obstacle:
                ++m_stats.obstacle;
                break;
            case protocol::RocketOutcome::Expired:
                ++m_stats.expired;
                break;
        }
        m_ended.insert(e.rocket);
        m_outstanding.erase(it);
    }
}

void BotConnection::onFireResult(const protocol::FireResult& result) {
    if (m_pending_acks.empty() || m_pending_acks.front() != result.seq) {
        m_stats.protocolError("fire_ack for seq " + std::to_string(result.seq) + " out of order");
        return;
    }
    m_pending_acks.pop_front();
    const double sent_ms = m_pending_sent_ms.front();
    m_pending_sent_ms.pop_front();
    if (!result.accepted) {
        ++m_stats.rejected[result.reason.value_or("unknown")];
        return;
    }
    ++m_stats.accepted;
    if (!result.rocket) {
        m_stats.protocolError("accepted fire_ack without a rocket id");
        return;
    }
    Outstanding o;
    o.deadline_ms = m_latest_t_ms + 60000.0;  // the launch event tells the real lifetime
    o.sent_ms = sent_ms;
    if (const auto early = m_launched_early.find(*result.rocket); early != m_launched_early.end()) {
        o.launched = true;
        m_stats.fire_to_launch_ms.add(early->second - sent_ms);
        m_launched_early.erase(early);
    }
    if (!m_outstanding.emplace(*result.rocket, o).second) {
        m_stats.protocolError("rocket id " + std::to_string(*result.rocket) + " given twice");
    }
}

void BotConnection::onContinuations(const std::string& payload) {
    ++m_stats.continuation_frames;
    protocol::ContinuationDecodeResult decoded = protocol::decodeContinuations(payload);
    if (const auto* err = std::get_if<protocol::ProtocolError>(&decoded)) {
        m_stats.protocolError("undecodable continuation frame: " + err->code + " at '" +
                              err->field + "': " + err->message);
        return;
    }
    const protocol::ContinuationFrame& frame = std::get<protocol::ContinuationFrame>(decoded);
    streamFrame(frame.time_ms);
    m_latest_t_ms = std::max(m_latest_t_ms, static_cast<double>(frame.time_ms));
    if (m_library == nullptr) {
        return;  // a watcher without the library evaluates no pose: its mirror is not kept
    }
    if (const std::optional<std::string> lost = m_mirror.applyContinuations(*m_library, frame)) {
        m_stats.protocolError(*lost);
    }
}

void BotConnection::onRockets(const std::string& payload) {
    ++m_stats.rocket_frames;
    protocol::RocketDecodeResult decoded = protocol::decodeRockets(payload);
    if (const auto* err = std::get_if<protocol::ProtocolError>(&decoded)) {
        m_stats.protocolError("undecodable rocket frame: " + err->code + " at '" + err->field +
                              "': " + err->message);
        return;
    }
    onEvents(protocol::asEvents(std::get<protocol::RocketFrame>(decoded)));
}

void BotConnection::onPoses(const std::string& payload) {
    ++m_stats.pose_frames;
    m_stats.pose_bytes += static_cast<long long>(payload.size());
    protocol::PoseSnapshot snap;
    if (payload.size() > 2 && payload[2] == protocol::kPoseStreamFrameVersion) {
        protocol::PoseStreamDecodeResult decoded = m_poses.decode(payload);
        if (const auto* err = std::get_if<protocol::ProtocolError>(&decoded)) {
            if (err->code == "bad_reference") {
                ++m_stats.pose_breaks;  // skipped as a slow consumer: a key frame follows
            } else {
                m_stats.protocolError("undecodable pose frame: " + err->code + ": " + err->message);
            }
            return;
        }
        snap = protocol::toSnapshot(std::get<protocol::PoseStreamFrame>(decoded));
    } else {
        protocol::PoseDecodeResult decoded = protocol::decodePoseSnapshot(payload);
        if (const auto* err = std::get_if<protocol::ProtocolError>(&decoded)) {
            m_stats.protocolError("undecodable pose frame: " + err->code + ": " + err->message);
            return;
        }
        snap = std::move(std::get<protocol::PoseSnapshot>(decoded));
    }
    m_stats.pose_avatars += static_cast<long long>(snap.avatars.size());
    if (m_library == nullptr) {
        return;
    }
    const double t = snap.time_ms / 1000.0;
    const motion::Skeleton& skeleton = m_library->skeleton();
    for (const protocol::AvatarPose& ap : snap.avatars) {
        ++m_stats.pose_checks;
        const std::optional<motion::Pose> local = m_mirror.poseAt(*m_library, ap.avatar, t);
        if (!local) {
            ++m_stats.pose_failures;
            if (m_stats.error_samples.size() < 10) {
                m_stats.error_samples.push_back("pose of avatar " + std::to_string(ap.avatar) +
                                                " at " + std::to_string(snap.time_ms) +
                                                " ms: no local segment");
            }
            continue;
        }
        motion::Pose remote;
        remote.root = ap.root_m;
        for (std::size_t p = 0; p < protocol::kPartCount; ++p) {
            remote.rotations[p] = ap.rotations[p];
        }
        const motion::PartTransforms a = motion::forwardKinematics(skeleton, *local);
        const motion::PartTransforms b = motion::forwardKinematics(skeleton, remote);
        double worst = 0.0;
        for (std::size_t p = 0; p < protocol::kPartCount; ++p) {
            worst =
                std::max(worst, static_cast<double>(glm::distance(a[p].position, b[p].position)));
        }
        m_stats.pose_max_error_m = std::max(m_stats.pose_max_error_m, worst);
        if (worst > m_settings.pose_tolerance_m) {
            ++m_stats.pose_failures;
            if (m_stats.error_samples.size() < 10) {
                m_stats.error_samples.push_back("pose of avatar " + std::to_string(ap.avatar) +
                                                " at " + std::to_string(snap.time_ms) +
                                                " ms off by " + std::to_string(worst) + " m");
            }
        }
    }
}

void BotConnection::beginDrain(double now_ms, double deadline_ms) {
    m_now_ms = now_ms;
    m_draining = true;
    m_drain_deadline_ms = deadline_ms;
    if (m_state == State::Idle) {
        m_state = State::Done;
    }
}

void BotConnection::finish(double now_ms) {
    m_now_ms = now_ms;
    m_stats.lost += static_cast<long long>(m_outstanding.size());
    m_outstanding.clear();
}

void BotConnection::tick(double now_ms) {
    m_now_ms = now_ms;
    if (m_state == State::Idle) {
        if (!m_draining && now_ms >= m_reconnect_at_ms) {
            start(now_ms);
        }
        return;
    }
    if (m_state != State::Joined && m_state != State::Open) {
        return;
    }
    if (m_settings.unsafe_flood && m_welcome) {
        sendFlood();
        return;
    }
    if (m_state == State::Open) {
        return;
    }
    if (now_ms >= m_next_ping_ms && m_settings.ping_hz > 0.0) {
        protocol::Ping ping;
        ping.id = m_next_ping++;
        ping.client_time_ms = static_cast<std::int64_t>(now_ms);
        m_pings[ping.id] = now_ms;
        send(ping);
        m_next_ping_ms = now_ms + 1000.0 / m_settings.ping_hz;
        // Unanswered pings are forgotten after a while (they would skew nothing, only leak).
        while (m_pings.size() > 32) {
            m_pings.erase(m_pings.begin());
        }
    }
    if (now_ms >= m_next_forget_ms) {
        // Once a second: a crowd's segments, looked through at every tick of every connection,
        // would cost a load run's bots more than their messages.
        m_mirror.forgetBefore(serverNowS() - 5.0);
        m_next_forget_ms = now_ms + 1000.0;
    }
    if (m_draining) {
        const bool settled =
            m_pending_acks.empty() &&
            std::all_of(m_outstanding.begin(), m_outstanding.end(),
                        [&](const auto& kv) { return m_latest_t_ms > kv.second.deadline_ms; });
        if (settled || now_ms >= m_drain_deadline_ms) {
            closeNow(websocketpp::close::status::normal, "bot done");
        }
        return;
    }
    switch (m_mode) {
        case BotMode::Fire:
            fireTick();
            break;
        case BotMode::Aim:
            aimTick();
            break;
        case BotMode::Pilot:
            pilotTick();
            break;
        case BotMode::Watch:
            break;
    }
}

void BotConnection::sendFlood() {
    // Test only: far beyond the server's burst, to be rate-limited and closed.
    for (int i = 0; i < 40; ++i) {
        protocol::Ping ping;
        ping.id = m_next_ping++;
        ping.client_time_ms = static_cast<std::int64_t>(m_now_ms);
        send(ping);
    }
}

bool BotConnection::mayFire() const {
    // Paced on the server's own clock: the last own launch happened before the events time
    // that announced it, and the next fire is applied at a tick after the latest time heard of,
    // so waiting until that time is an interval past the announcement keeps the room's interval
    // whatever the network and tick jitter. One fire at a time: its answer comes first.
    const int max_alive = std::clamp(m_settings.max_alive, 1, 5);
    const double interval_ms = std::max(m_settings.interval_s, 0.1) * 1000.0;
    const bool unlaunched = std::any_of(m_outstanding.begin(), m_outstanding.end(),
                                        [](const auto& kv) { return !kv.second.launched; });
    return m_pending_acks.empty() && !unlaunched &&
           static_cast<int>(m_outstanding.size()) < max_alive &&
           m_latest_t_ms >= m_last_launch_t_ms + interval_ms;
}

double BotConnection::rocketSpeed() {
    if (m_settings.speed_mps > 0.0) {
        return m_settings.speed_mps;
    }
    return m_stats.speed_observed_mps > 0.0 ? m_stats.speed_observed_mps : kDefaultRoomSpeedMps;
}

std::optional<protocol::AvatarId> BotConnection::nextTarget() {
    if (m_settings.target >= 0) {
        const auto id = static_cast<protocol::AvatarId>(m_settings.target);
        return m_mirror.has(id) ? std::optional<protocol::AvatarId>(id) : std::nullopt;
    }
    const std::vector<protocol::AvatarId> all = m_mirror.avatars();
    if (all.empty()) {
        return std::nullopt;
    }
    return all[m_round_robin++ % all.size()];
}

void BotConnection::sendFire(const glm::vec3& origin, float yaw, float pitch, bool with_camera) {
    if (with_camera) {
        protocol::CameraPose cam;
        cam.seq = ++m_seq;
        cam.position_m = origin;
        cam.yaw_rad = yaw;
        cam.pitch_rad = pitch;
        send(cam);
    }
    protocol::FireRequest fire;
    fire.seq = ++m_seq;
    fire.origin_m = origin;
    fire.yaw_rad = yaw;
    fire.pitch_rad = pitch;
    send(fire);
    m_pending_acks.push_back(fire.seq);
    m_pending_sent_ms.push_back(clockMs());
    ++m_stats.requested;
}

void BotConnection::fireTick() {
    if (m_library == nullptr || !m_clock.offsetMs() || !m_welcome) {
        return;
    }
    if (!mayFire()) {
        return;
    }
    const std::optional<protocol::AvatarId> target = nextTarget();
    if (!target) {
        return;
    }
    const double speed = rocketSpeed();
    m_stats.speed_used_mps = speed;
    // When the rocket will leave: the fire reaches the server after half a round trip and
    // is applied at its next tick.
    const double launch_s =
        serverNowS() + m_clock.bestRttMs() / 2000.0 + 1.0 / std::max(1, m_welcome->tick_hz);
    // Aimed at the avatar where it is at launch (Figure 6.23), or, leading, where its committed
    // motion has it when the rocket arrives.
    const double aim_s = m_settings.lead ? launch_s + m_settings.dist_m / speed : launch_s;
    const std::optional<glm::vec3> aim =
        m_mirror.partCentreAt(*m_library, *target, m_settings.aim_part, aim_s);
    if (!aim) {
        return;
    }
    const RocketShot shot = m_model.draw(*aim);
    sendFire(shot.origin_m, shot.yaw_rad, shot.pitch_rad, true);
}

void BotConnection::aimTick() {
    if (m_library == nullptr || !m_clock.offsetMs() || !m_welcome) {
        return;
    }
    if (!m_aim_target || !m_mirror.has(*m_aim_target)) {
        m_aim_target = nextTarget();
        m_aim_spot.reset();
        if (!m_aim_target) {
            return;
        }
    }
    const double now_s = serverNowS();
    const std::optional<glm::vec3> chest =
        m_mirror.partCentreAt(*m_library, *m_aim_target, m_settings.aim_part, now_s);
    if (!chest) {
        return;
    }
    if (!m_aim_spot) {
        // A standing spot `dist` away from the target, in one of the 18 directions of 6.23,
        // kept inside the field.
        const double a = static_cast<double>(m_rng() % 18u) * 20.0 * kPi / 180.0;
        glm::vec3 spot{chest->x + static_cast<float>(m_settings.dist_m * std::sin(a)),
                       static_cast<float>(kEyeHeightM),
                       chest->z + static_cast<float>(m_settings.dist_m * std::cos(a))};
        spot.x =
            std::clamp(spot.x, m_welcome->bounds_min_m.x + 0.5f, m_welcome->bounds_max_m.x - 0.5f);
        spot.z =
            std::clamp(spot.z, m_welcome->bounds_min_m.z + 0.5f, m_welcome->bounds_max_m.z - 0.5f);
        m_aim_spot = spot;
        yawPitchOf(*chest - spot, m_view_yaw, m_view_pitch);
    }
    if (m_now_ms < m_next_cam_ms) {
        return;
    }
    // Turn the view towards the target as a player would, at a bounded rate.
    float want_yaw = 0.0f;
    float want_pitch = 0.0f;
    yawPitchOf(*chest - *m_aim_spot, want_yaw, want_pitch);
    const float step = static_cast<float>(kTurnRateRadPerS * kCameraPeriodMs / 1000.0);
    const float dy = wrapPi(want_yaw - m_view_yaw);
    m_view_yaw = wrapPi(m_view_yaw + std::clamp(dy, -step, step));
    m_view_pitch += std::clamp(want_pitch - m_view_pitch, -step, step);
    m_next_cam_ms = m_now_ms + kCameraPeriodMs;
    protocol::CameraPose cam;
    cam.seq = ++m_seq;
    cam.position_m = *m_aim_spot;
    cam.yaw_rad = m_view_yaw;
    cam.pitch_rad = m_view_pitch;
    send(cam);
    m_stats.speed_used_mps =
        m_stats.speed_observed_mps > 0.0 ? m_stats.speed_observed_mps : kDefaultRoomSpeedMps;
    const float off =
        glm::length(glm::vec2(wrapPi(want_yaw - m_view_yaw), want_pitch - m_view_pitch));
    if (off < kAimToleranceRad && mayFire()) {
        // Fired along the view from the camera just sent (6.3.2: at the current position).
        sendFire(*m_aim_spot, m_view_yaw, m_view_pitch, false);
    }
}

void BotConnection::pilotTick() {
    if (!m_welcome) {
        return;
    }
    if (m_now_ms >= m_leg_end_ms) {
        if (m_route.legs.empty()) {
            m_command = static_cast<protocol::Command>(m_rng() % 5u);
            std::uniform_real_distribution<double> hold(1000.0, 2000.0);
            m_leg_end_ms = m_now_ms + hold(m_rng);
        } else {
            const RouteLeg& leg = m_route.legs[m_leg++ % m_route.legs.size()];
            m_command = leg.command;
            m_leg_end_ms = m_now_ms + leg.seconds * 1000.0;
        }
        m_next_cmd_ms = m_now_ms;
    }
    if (m_now_ms >= m_next_cmd_ms) {
        protocol::PilotInput cmd;
        cmd.seq = ++m_seq;
        cmd.command = m_command;
        cmd.view_yaw_rad = static_cast<float>(m_settings.view_yaw_deg * kPi / 180.0);
        send(cmd);
        ++m_stats.commands_sent;
        m_next_cmd_ms = m_now_ms + 1000.0;  // repeated once a second, changes sent at once
    }
    // Own collision check: the avatar's locally evaluated part boxes against the scene's
    // static boxes, a little in the past so that the segments are known.
    if (m_library == nullptr || m_scene == nullptr || !m_welcome->avatar || !m_clock.offsetMs()) {
        return;
    }
    const std::optional<motion::Pose> pose =
        m_mirror.poseAt(*m_library, *m_welcome->avatar, serverNowS() - 0.05);
    if (!pose) {
        return;
    }
    const motion::Skeleton& skeleton = m_library->skeleton();
    const motion::PartBoxes boxes =
        motion::partBoxes(skeleton, motion::forwardKinematics(skeleton, *pose));
    ++m_stats.collision_samples;
    const bool colliding = m_scene->firstOverlap(boxes) >= 0;
    if (colliding && !m_in_collision) {
        ++m_stats.collisions;
    }
    m_in_collision = colliding;
}

}  // namespace feint::bot
