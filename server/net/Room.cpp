#include "net/Room.h"

#include "net/Metrics.h"
#include "net/Stream.h"
#include "protocol/JsonCodec.h"
#include "protocol/ProtocolVersion.h"
#include "sim/CommandDirection.h"
#include "world/AvatarCollision.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <set>

namespace feint::net {
namespace {

constexpr int kLauncherShooter = -2;  // the rooms' random launchers
/// How long a respawn waits when a neighbour's reservation holds the spawn point (seconds).
constexpr double kRespawnRetryS = 0.25;
/// Where a respawn tries when its spawn point is taken: this many places this far around it.
constexpr int kRespawnAround = 8;
constexpr float kRespawnAroundM = 1.2f;

/// The clip avatars spawn in: the motion library's clip named "Stand".
int standClipOf(const motion::MotionLibrary& library, const std::string& room) {
    for (const motion::Clip& clip : library.clips()) {
        if (clip.name == "Stand") {
            return clip.id;
        }
    }
    throw std::runtime_error("room " + room +
                             ": the motion library has no clip named 'Stand' to spawn avatars in");
}

/// The clip a knocked-out avatar collapses in: the library's knockout clip named "Collapse"; 0
/// when it has none (the room then knocks nobody out).
int collapseClipOf(const motion::MotionLibrary& library) {
    for (const motion::Clip& clip : library.clips()) {
        if (clip.knockout && clip.name == "Collapse") {
            return clip.id;
        }
    }
    return 0;
}

glm::vec3 directionOf(float yaw, float pitch) {
    return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
}

/// The world direction of a wire command relative to a view heading; none for "none".
std::optional<glm::vec2> commandDirection(protocol::Command command, float view_yaw) {
    // The wire's names are the scene commands' names, with "none" added.
    const std::optional<world::Command> c =
        world::commandFromName(protocol::kCommandNames[static_cast<std::size_t>(command)]);
    if (!c) {
        return std::nullopt;
    }
    return sim::commandDirection(*c, {std::sin(view_yaw), std::cos(view_yaw)});
}

}  // namespace

Room::Room(std::string name, sim::RoomScenario scenario, const world::Scene& scene,
           const motion::MotionGraph& graph, const world::ClipVolumes& volumes, std::uint32_t seed,
           Metrics* metrics, Deliver deliver)
    : m_name(std::move(name)),
      m_scenario(std::move(scenario)),
      m_scene(scene),
      m_graph(graph),
      m_library(graph.pieces()),
      m_volumes(volumes),
      m_seed(seed),
      m_metrics(metrics),
      m_deliver(std::move(deliver)),
      m_wander_rng(seed * 7919u + 17u),
      m_stream(m_library, m_scene.bounds(), m_scenario.stream) {
    m_summary.name = m_name;
    // A room runs for as long as the server does: nothing of it reads the clips' sequence.
    m_scenario.simulation.record_clip_sequence = false;
    m_stand_clip = standClipOf(graph.source(), m_name);
    m_collapse_clip = collapseClipOf(graph.source());
    build();
}

Room::~Room() {
    stop();
}

void Room::build() {
    m_sim = std::make_unique<sim::Simulation>(m_scene, m_graph, m_volumes, m_scenario.simulation);
    // Knockouts need a knockout clip to play: a library without one has none.
    sim::GameRules rules = m_scenario.game;
    rules.knockouts = rules.knockouts && m_collapse_clip != 0;
    m_game = RoomGame(rules);
    m_spawn_at.clear();
    m_avatar_by_id.clear();
    m_id_of_slot.clear();
    m_wander_next_s.clear();
    m_fill_next = 0;
    m_shooter.reset();
    if (m_scenario.script_shooter) {
        m_shooter.emplace(*m_scenario.script_shooter);
    }
    m_follower.reset();
    m_route_command.reset();
    if (m_scenario.script_route) {
        const world::Route* route = m_scene.route(*m_scenario.script_route);
        if (route == nullptr) {
            throw std::runtime_error("room " + m_name + ": script.route '" +
                                     *m_scenario.script_route + "' is not a route of scene '" +
                                     m_scene.name() + "'");
        }
        m_follower.emplace(*route, m_scene.forward());
    }
    m_probe.reset();
    if (m_scenario.script_probe_seed) {
        sim::PilotProbe::Settings settings;
        settings.seed = *m_scenario.script_probe_seed;
        const glm::vec2 centre = 0.5f * (m_scene.bounds().min + m_scene.bounds().max);
        m_probe.emplace(settings, m_graph, m_scene.forward(), centre);
    }
    for (auto& [session, player] : m_players) {
        player.avatar.reset();
    }
    m_pilot_by_slot.clear();
    m_crossing.reset();
    if (m_scenario.script_crossing) {
        buildCrossing();
    }
    // The crowd: rings of a square grid around the scene's spawn points, skipping cells where
    // a standing avatar would touch an obstacle or leave the field.
    const std::vector<world::SpawnPoint>& spawns = m_scene.spawnPoints();
    int placed = 0;
    for (int ring = 0; placed < m_scenario.avatar_count && ring < 64; ++ring) {
        for (const world::SpawnPoint& spawn : spawns) {
            for (int dx = -ring; dx <= ring && placed < m_scenario.avatar_count; ++dx) {
                for (int dz = -ring; dz <= ring && placed < m_scenario.avatar_count; ++dz) {
                    if (std::max(std::abs(dx), std::abs(dz)) != ring) {
                        continue;
                    }
                    motion::Placement p = spawn.placement;
                    p.position +=
                        glm::vec2(dx, dz) * static_cast<float>(m_scenario.avatar_spacing_m);
                    if (world::firstCollidingFrame(
                            m_scene, m_volumes, m_graph.firstPiece(m_stand_clip), p, 0.0, 0, 1)) {
                        continue;
                    }
                    const bool near_other = std::any_of(
                        m_avatar_by_id.begin(), m_avatar_by_id.end(), [&](world::AvatarHandle h) {
                            const auto q = m_sim->placementOf(h);
                            return q && glm::distance(q->position, p.position) <
                                            0.9f * static_cast<float>(m_scenario.avatar_spacing_m);
                        });
                    if (near_other) {
                        continue;
                    }
                    if (spawnAvatar(p)) {
                        ++placed;
                    }
                }
            }
        }
    }
}

void Room::buildCrossing() {
    // Where the lab's crossing experiment places them (lab::runPoint), in the same order, so
    // that the room's world is the lab run's.
    try {
        m_crossing.emplace(*m_sim, *m_scenario.script_crossing, m_scene);
    } catch (const std::runtime_error& e) {
        throw std::runtime_error("room " + m_name + ": script.crossing: " + e.what());
    }
    if (m_scenario.script_crossing_rockets) {
        m_crossing->addLaunchers(*m_sim, *m_scenario.script_crossing_rockets);
    }
    for (const world::AvatarHandle h : m_crossing->avatars()) {
        if (m_avatar_by_id.size() >= 65535) {
            throw std::runtime_error("room " + m_name +
                                     ": script.crossing: more avatars than the stream's ids");
        }
        enlist(h, *m_sim->placementOf(h));
    }
}

protocol::AvatarId Room::enlist(world::AvatarHandle h, const motion::Placement& placement) {
    const auto id = static_cast<protocol::AvatarId>(m_avatar_by_id.size());
    m_avatar_by_id.push_back(h);
    m_spawn_at.push_back(placement);
    if (h.index >= m_id_of_slot.size()) {
        m_id_of_slot.resize(h.index + 1, -1);
    }
    m_id_of_slot[h.index] = static_cast<int>(id);
    const world::Avatar* avatar = m_sim->world().avatar(h);
    m_pending.spawned.push_back({id, static_cast<float>(avatar->health), std::nullopt});
    m_pending_segments.push_back(id);
    return id;
}

std::optional<protocol::AvatarId> Room::spawnAvatar(const motion::Placement& placement) {
    if (m_avatar_by_id.size() >= 65535) {
        return std::nullopt;
    }
    const std::optional<world::AvatarHandle> h = m_sim->addAvatar(placement, m_stand_clip);
    if (!h) {
        return std::nullopt;
    }
    const protocol::AvatarId id = enlist(*h, placement);
    if (m_scenario.launcher_enabled) {
        world::RocketLauncherSettings l = m_scenario.launcher;
        l.seed = m_scenario.launcher_seed ? *m_scenario.launcher_seed + id : m_seed * 1000003u + id;
        l.shooter = kLauncherShooter;
        m_sim->addLauncher(l, *h);
    }
    if (m_scenario.avatar_command) {
        m_sim->setCommand(*h, m_scenario.avatar_command);
    }
    return id;
}

void Room::post(RoomInput input) {
    std::lock_guard<std::mutex> lock(m_inbox_mutex);
    m_inbox.push_back(std::move(input));
}

void Room::setInputObserver(std::function<void(std::int64_t, const RoomInput&)> observer) {
    m_observer = std::move(observer);
}

std::int64_t Room::nowMs() const {
    return static_cast<std::int64_t>(std::llround(m_sim->world().time() * 1000.0));
}

void Room::reject(std::uint64_t session, const std::string& code, const std::string& message,
                  const std::string& field) {
    protocol::ErrorMessage e;
    e.code = code;
    e.message = message;
    e.field = field;
    m_stream.toSession(session, protocol::encode(protocol::ServerMessage(e)));
    if (m_metrics != nullptr) {
        m_metrics->addError(code);
    }
}

void Room::applyInput(const RoomInput& input) {
    if (m_observer) {
        m_observer(m_tick_count.load(), input);
    }
    switch (input.kind) {
        case RoomInput::Kind::Join:
            if (const auto* hello = std::get_if<protocol::Hello>(&input.message)) {
                join(input.session, *hello);
            }
            return;
        case RoomInput::Kind::Leave:
            leave(input.session);
            return;
        case RoomInput::Kind::Resync: {
            if (m_players.count(input.session) != 0) {
                m_stream.keyframeDue(input.session, false);
            }
            return;
        }
        case RoomInput::Kind::Message: {
            auto it = m_players.find(input.session);
            if (it != m_players.end()) {
                handleMessage(input.session, it->second, input.message);
            }
            return;
        }
    }
}

void Room::join(std::uint64_t session, const protocol::Hello& hello) {
    const std::optional<int> version = protocol::negotiateVersion(hello.versions);
    if (!version) {
        protocol::ErrorMessage e;
        e.code = "unsupported_version";
        e.message = "no protocol version in common";
        e.field = "/v";
        e.supported_versions = protocol::supportedVersions();
        RoomOutput out;
        out.session = session;
        out.payload =
            std::make_shared<const std::string>(protocol::encode(protocol::ServerMessage(e)));
        out.close_after = true;
        m_stream.push(std::move(out));
        return;
    }
    Player p;
    p.id = m_next_player++;
    if (m_next_player == 0) {
        m_next_player = 1;
    }
    p.role = hello.role;
    p.name = hello.name.value_or("player " + std::to_string(p.id));
    std::optional<protocol::AvatarId> avatar_id;
    if (p.role == protocol::Role::Pilot) {
        if (hello.avatar && *hello.avatar < m_avatar_by_id.size() &&
            m_sim->world().avatar(m_avatar_by_id[*hello.avatar]) != nullptr &&
            pilotOf(m_avatar_by_id[*hello.avatar]) == nullptr) {
            avatar_id = *hello.avatar;
        } else if (hello.avatar) {
            reject(session, "avatar_unavailable", "that avatar does not exist or has a pilot",
                   "/avatar");
        }
        for (std::size_t i = 0; !avatar_id && i < m_avatar_by_id.size(); ++i) {
            if (m_sim->world().avatar(m_avatar_by_id[i]) != nullptr &&
                pilotOf(m_avatar_by_id[i]) == nullptr) {
                avatar_id = static_cast<protocol::AvatarId>(i);
            }
        }
        if (!avatar_id && !m_scene.spawnPoints().empty()) {
            avatar_id = spawnAvatar(m_scene.spawnPoints().front().placement);
        }
        if (avatar_id) {
            p.avatar = m_avatar_by_id[*avatar_id];
        }
    }
    protocol::Welcome w;
    w.version = *version;
    w.role = p.role;
    w.room = m_name;
    w.player = p.id;
    w.avatar = avatar_id;
    w.server_time_ms = nowMs();
    w.tick_hz = static_cast<int>(std::lround(m_scenario.simulation.tick_hz));
    w.library_url = "/motions/graph.json";
    w.scene_url = "/scenes/" + m_scene.name() + ".json";
    w.bounds_min_m = {m_scene.bounds().min.x, 0.0f, m_scene.bounds().min.y};
    w.bounds_max_m = {m_scene.bounds().max.x, 10.0f, m_scene.bounds().max.y};
    m_stream.toSession(session, protocol::encode(protocol::ServerMessage(w)));
    m_pending.joined.push_back({p.id, p.role, p.name});
    const bool has_interest =
        *version >= 6 && (p.role == protocol::Role::Pilot || p.role == protocol::Role::Shooter);
    m_stream.open(session, p.id, *version, has_interest);
    m_players[session] = p;
    if (p.avatar) {
        m_pilot_by_slot[p.avatar->index] = session;
    }
    m_stream.keyframeDue(session, true);
}

void Room::flushKeyframes() {
    m_stream.flushKeyframes(m_sim->world(), streamIds(), [&] { return keyframe(); });
}

const Room::Player* Room::pilotOf(world::AvatarHandle avatar) const {
    auto it = m_pilot_by_slot.find(avatar.index);
    if (it == m_pilot_by_slot.end()) {
        return nullptr;
    }
    auto p = m_players.find(it->second);
    return p != m_players.end() && p->second.avatar == avatar ? &p->second : nullptr;
}

std::optional<protocol::PlayerId> Room::pilotIdOf(world::AvatarHandle avatar) const {
    if (const Player* p = pilotOf(avatar)) {
        return p->id;
    }
    return std::nullopt;
}

void Room::leave(std::uint64_t session) {
    auto it = m_players.find(session);
    if (it == m_players.end()) {
        return;
    }
    if (it->second.avatar) {
        m_sim->setCommandDirection(*it->second.avatar, std::nullopt);
        m_pilot_by_slot.erase(it->second.avatar->index);
    }
    m_pending.left.push_back(it->second.id);
    m_game.forgetPlayer(it->second.id);
    m_players.erase(it);
    m_stream.close(session);
}

void Room::handleMessage(std::uint64_t session, Player& player, const protocol::ClientMessage& m) {
    using protocol::Role;
    const bool shooter = player.role == Role::Shooter || player.role == Role::Bot;
    if (const auto* cam = std::get_if<protocol::CameraPose>(&m)) {
        if (!shooter) {
            reject(session, "forbidden", "only shooters send a camera", "/type");
            return;
        }
        player.has_camera = true;
        player.camera_position = cam->position_m;
        player.camera_view = directionOf(cam->yaw_rad, cam->pitch_rad);
        return;
    }
    if (const auto* f = std::get_if<protocol::FireRequest>(&m)) {
        if (!shooter) {
            reject(session, "forbidden", "only shooters fire", "/type");
            return;
        }
        fire(session, player, *f);
        return;
    }
    if (const auto* cmd = std::get_if<protocol::PilotInput>(&m)) {
        if (player.role != Role::Pilot || !player.avatar) {
            reject(session, "forbidden", "only a pilot steers, and only its own avatar", "/type");
            return;
        }
        m_sim->setCommandDirection(*player.avatar,
                                   commandDirection(cmd->command, cmd->view_yaw_rad));
        return;
    }
    if (const auto* sub = std::get_if<protocol::SubscribeTree>(&m)) {
        if (sub->avatar >= m_avatar_by_id.size()) {
            reject(session, "unknown_avatar", "no such avatar", "/avatar");
            return;
        }
        m_stream.find(session)->subscriptions.subscribe(*sub, m_sim->world().time());
        return;
    }
    if (const auto* sub = std::get_if<protocol::SubscribePoses>(&m)) {
        m_stream.find(session)->subscriptions.subscribe(*sub, m_sim->world().time());
        return;
    }
    if (player.role == Role::Operator) {
        if (const auto* fill = std::get_if<protocol::FillRoom>(&m)) {
            protocol::OperatorResult r;
            r.op = "op_fill";
            r.room = m_name;
            const std::size_t target = static_cast<std::size_t>(fill->avatar_count);
            const std::vector<world::SpawnPoint>& spawns = m_scene.spawnPoints();
            // The spiral goes on from where the last fill stopped, so fills add up.
            for (std::size_t tries = 0;
                 m_sim->world().avatars().size() < target && tries < target * 4 && !spawns.empty();
                 ++tries) {
                const std::size_t i = m_fill_next++;
                motion::Placement p = spawns[i % spawns.size()].placement;
                const float a = static_cast<float>(i) * 2.39996f;  // golden-angle spiral
                const float d = 1.5f * std::sqrt(static_cast<float>(i + 1));
                p.position += glm::vec2(std::cos(a), std::sin(a)) * d;
                if (world::firstCollidingFrame(m_scene, m_volumes, m_graph.firstPiece(m_stand_clip),
                                               p, 0.0, 0, 1)) {
                    continue;
                }
                if (const auto id = spawnAvatar(p)) {
                    r.avatars.push_back(*id);
                }
            }
            m_stream.toSession(session, protocol::encode(protocol::ServerMessage(r)));
            return;
        }
        if (const auto* spawn = std::get_if<protocol::SpawnAvatar>(&m)) {
            protocol::OperatorResult r;
            r.op = "op_spawn";
            r.room = m_name;
            const motion::Placement p{spawn->placement.position_m, spawn->placement.yaw_rad};
            if (world::firstCollidingFrame(m_scene, m_volumes, m_graph.firstPiece(m_stand_clip), p,
                                           0.0, 0, 1)) {
                reject(session, "blocked", "an obstacle stands there", "/placement");
                return;
            }
            if (const auto id = spawnAvatar(p)) {
                r.avatars.push_back(*id);
            }
            m_stream.toSession(session, protocol::encode(protocol::ServerMessage(r)));
            return;
        }
        if (std::holds_alternative<protocol::ResetRoom>(m)) {
            // This runs inside the simulation's tick, which the rebuild replaces: recorded
            // here, rebuilt by tickOnce once the tick has returned.
            m_reset_by = session;
            return;
        }
    }
    reject(session, "forbidden", "this message is not for your role", "/type");
}

void Room::reset(std::uint64_t session) {
    // The removal of every avatar reaches clients as one fresh keyframe.
    build();
    m_pending = protocol::Events{};
    m_pending_segments.clear();
    m_stream.keyframeAll();
    flushKeyframes();
    protocol::OperatorResult r;
    r.op = "op_reset";
    r.room = m_name;
    m_stream.toSession(session, protocol::encode(protocol::ServerMessage(r)));
}

void Room::fire(std::uint64_t session, Player& player, const protocol::FireRequest& request) {
    const double now = m_sim->world().time();
    const sim::FireRules& rules = m_scenario.fire;
    std::lock_guard<std::mutex> lock(m_summary_mutex);
    ++m_summary.fire_requested;
    auto refuse = [&](const std::string& reason) {
        ++m_summary.fire_rejected[reason];
        protocol::FireResult r;
        r.seq = request.seq;
        r.accepted = false;
        r.reason = reason;
        m_stream.toSession(session, protocol::encode(protocol::ServerMessage(r)));
        if (m_metrics != nullptr) {
            m_metrics->addError(reason);
        }
    };
    if (!player.has_camera) {
        refuse("no_camera");
        return;
    }
    if (glm::distance(request.origin_m, player.camera_position) >
        static_cast<float>(rules.origin_tolerance_m)) {
        refuse("bad_origin");
        return;
    }
    if (now - player.last_fire_s < rules.min_interval_s - 1e-9) {
        refuse("fire_too_soon");
        return;
    }
    if (m_sim->world().rocketsAlive(player.id) >= rules.max_alive_per_shooter) {
        refuse("too_many_rockets");
        return;
    }
    const glm::vec3 velocity =
        directionOf(request.yaw_rad, request.pitch_rad) * static_cast<float>(rules.speed_mps);
    const auto rocket =
        m_sim->world().launchRocket(request.origin_m, velocity, rules.lifetime_s, player.id);
    if (!rocket) {
        refuse("rockets_full");
        return;
    }
    player.last_fire_s = now;
    m_game.fired(player.id);
    ++m_summary.fire_accepted;
    protocol::FireResult r;
    r.seq = request.seq;
    r.accepted = true;
    r.rocket = m_sim->world().rocket(*rocket)->id;
    m_stream.toSession(session, protocol::encode(protocol::ServerMessage(r)));
}

StreamIds Room::streamIds() const {
    return {m_avatar_by_id, m_id_of_slot};
}

protocol::Keyframe Room::keyframe() const {
    protocol::Keyframe k = worldKeyframe(
        m_sim->world(), streamIds(), [&](world::AvatarHandle h) { return pilotIdOf(h); }, nowMs());
    for (const auto& [s, p] : m_players) {
        k.players.push_back({p.id, p.role, p.name});
    }
    k.scores = m_game.scores();
    if (const std::optional<std::int64_t> round = m_game.round()) {
        k.round = round;
        k.round_end_ms = std::llround(m_game.roundEnd_s() * 1000.0);
    }
    return k;
}

void Room::gamePhase() {
    const double now = m_sim->world().time();
    const StreamIds ids = streamIds();
    // The hits first (knocking out appends to the tick's events).
    std::vector<std::pair<protocol::AvatarId, protocol::PlayerId>> knocked;
    for (const world::WorldEvent& e : m_sim->events()) {
        const auto id = ids.of(e.avatar);
        if (e.kind != world::WorldEventKind::RocketHit || !id) {
            continue;
        }
        const protocol::PlayerId by =
            e.shooter > 0 ? static_cast<protocol::PlayerId>(e.shooter) : 0;
        if (m_game.hit(by, *id, e.health_after, now)) {
            knocked.emplace_back(*id, by);
        }
    }
    for (const auto& [id, by] : knocked) {
        if (m_sim->knockOut(m_avatar_by_id[id], m_collapse_clip)) {
            m_pending.knockouts.push_back({id, by});
        }
    }
    m_respawned.clear();
    for (const protocol::AvatarId id : m_game.respawnsDue(now)) {
        const world::AvatarHandle h = m_avatar_by_id[id];
        // Where a neighbour's reservation holds its spawn point, it stands up beside it, or a
        // little later rather than inside the neighbour.
        const std::optional<motion::Placement> at = respawnPlace(h, m_spawn_at[id]);
        if (!at) {
            m_game.respawnLater(id, now + kRespawnRetryS);
            continue;
        }
        if (m_sim->respawn(h, *at, m_stand_clip)) {
            const Player* pilot = pilotOf(h);
            m_pending.spawned.push_back(
                {id, static_cast<float>(m_sim->world().avatar(h)->health),
                 pilot ? std::optional<protocol::PlayerId>(pilot->id) : std::nullopt});
            m_respawned.insert(id);
        }
    }
    if (m_game.roundTurns(now)) {
        m_pending.round = m_game.round();
        m_pending.round_end_ms = std::llround(m_game.roundEnd_s() * 1000.0);
    }
    m_pending.scores = m_game.takeChangedScores();
    if (m_metrics != nullptr) {
        m_metrics->addKnockouts(m_name, static_cast<double>(m_pending.knockouts.size()),
                                static_cast<double>(m_respawned.size()));
    }
    std::lock_guard<std::mutex> lock(m_summary_mutex);
    m_summary.knockouts += static_cast<std::int64_t>(m_pending.knockouts.size());
    m_summary.respawns += static_cast<std::int64_t>(m_respawned.size());
    m_summary.crowded_knockouts = m_sim->crowdedKnockouts();
    m_summary.staggered_knockouts = m_sim->staggeredKnockouts();
    m_summary.give_ways = m_sim->giveWays();
}

void Room::publish() {
    const std::vector<world::WorldEvent>& events = m_sim->events();
    protocol::Events ev = std::move(m_pending);
    m_pending = protocol::Events{};
    countRockets(events);
    m_stream.publishTick(
        m_sim->world(), std::move(ev), events, m_pending_segments, m_respawned, streamIds(),
        [&](world::AvatarHandle h) { return pilotIdOf(h); },
        [&](std::uint64_t session) -> std::optional<glm::vec2> {
            const Player& player = m_players.at(session);
            if (player.avatar) {
                if (const auto p = m_sim->placementOf(*player.avatar)) {
                    return p->position;
                }
            } else if (player.has_camera) {
                return glm::vec2(player.camera_position.x, player.camera_position.z);
            }
            return std::nullopt;
        },
        nowMs());
    m_pending_segments.clear();
}

void Room::countRockets(const std::vector<world::WorldEvent>& events) {
    std::lock_guard<std::mutex> lock(m_summary_mutex);
    for (const world::WorldEvent& e : events) {
        if (e.kind == world::WorldEventKind::RocketLaunched) {
            ++m_summary.rockets_launched;
            if (m_metrics != nullptr) {
                m_metrics->addRocketLaunched(e.shooter > 0 ? "player" : "launcher");
            }
        } else if (e.kind != world::WorldEventKind::SegmentAppended &&
                   e.kind != world::WorldEventKind::MotionRestarted) {
            const std::string outcome = rocketOutcomeName(e.kind);
            ++m_summary.rockets_ended[outcome];
            if (e.shooter > 0) {
                ++m_summary.player_rockets_ended[outcome];
            }
            if (m_metrics != nullptr) {
                m_metrics->addRocketOutcome(outcome);
            }
        }
    }
}

std::optional<motion::Placement> Room::respawnPlace(world::AvatarHandle avatar,
                                                    const motion::Placement& spawn) {
    if (m_sim->placeIsClear(avatar, spawn, m_stand_clip)) {
        return spawn;
    }
    const float bounds_margin_m = 0.5f;
    for (int k = 0; k < kRespawnAround; ++k) {
        const float angle = 6.2831853f * static_cast<float>(k) / kRespawnAround;
        motion::Placement p = spawn;
        p.position += kRespawnAroundM * glm::vec2(std::cos(angle), std::sin(angle));
        const world::FieldBounds& b = m_scene.bounds();
        const bool inside =
            p.position.x > b.min.x + bounds_margin_m && p.position.x < b.max.x - bounds_margin_m &&
            p.position.y > b.min.y + bounds_margin_m && p.position.y < b.max.y - bounds_margin_m;
        if (inside && m_sim->placeIsClear(avatar, p, m_stand_clip)) {
            return p;
        }
    }
    return std::nullopt;
}

void Room::scriptPhase() {
    if (m_avatar_by_id.empty() || (!m_shooter && !m_follower && !m_probe)) {
        return;
    }
    const world::AvatarHandle first = m_avatar_by_id.front();
    if (m_probe) {
        m_probe->beforeTick(*m_sim, first);
    }
    if (m_follower) {
        if (const std::optional<motion::Placement> at = m_sim->placementOf(first)) {
            const std::optional<world::Command> command = m_follower->update(at->position);
            if (command != m_route_command) {
                m_sim->setCommand(first, command);
                m_route_command = command;
            }
        }
    }
    if (m_shooter) {
        m_shooter->update(m_sim->world(), first);
    }
}

void Room::wanderPhase() {
    if (!m_scenario.wander) {
        return;
    }
    const double now = m_sim->world().time();
    m_wander_next_s.resize(m_avatar_by_id.size(), -1.0);
    for (std::size_t i = 0; i < m_avatar_by_id.size(); ++i) {
        if (now < m_wander_next_s[i]) {
            continue;
        }
        const world::AvatarHandle h = m_avatar_by_id[i];
        const bool piloted = pilotOf(h) != nullptr;
        // Staggered: the first change of each avatar comes at a random moment.
        const double first = m_wander_next_s[i] < 0.0
                                 ? std::uniform_real_distribution<double>(
                                       0.0, m_scenario.wander_change_s)(m_wander_rng)
                                 : m_scenario.wander_change_s;
        m_wander_next_s[i] = now + first;
        if (piloted) {
            continue;
        }
        const auto command =
            static_cast<protocol::Command>(std::uniform_int_distribution<int>(0, 4)(m_wander_rng));
        m_sim->setCommandDirection(h, commandDirection(command, 0.0f));
    }
}

void Room::tickOnce() {
    std::vector<RoomInput> inputs;
    {
        std::lock_guard<std::mutex> lock(m_inbox_mutex);
        inputs.swap(m_inbox);
    }
    m_sim->tick([&] {
        // Inputs after a reset wait for the next tick: they are meant for the new world.
        std::size_t applied = 0;
        while (applied < inputs.size() && !m_reset_by) {
            applyInput(inputs[applied++]);
        }
        if (applied < inputs.size()) {
            std::lock_guard<std::mutex> lock(m_inbox_mutex);
            m_inbox.insert(
                m_inbox.begin(),
                std::make_move_iterator(inputs.begin() + static_cast<std::ptrdiff_t>(applied)),
                std::make_move_iterator(inputs.end()));
        }
        wanderPhase();
        scriptPhase();
        flushKeyframes();
    });
    if (m_probe && !m_avatar_by_id.empty()) {
        m_probe->afterTick(*m_sim, m_avatar_by_id.front());  // reads the segments just appended
    }
    if (m_crossing) {
        // Right after the simulation's tick, as the lab's crossing turns its walkers (nothing
        // between them there moves the world): the commands it gives act from the next tick.
        m_crossing->afterTick(*m_sim);
    }
    if (m_reset_by) {
        const std::uint64_t by = *m_reset_by;
        m_reset_by.reset();
        reset(by);
    }
    const auto publish_start = std::chrono::steady_clock::now();
    gamePhase();
    publish();
    m_stream.sendTrees(*m_sim, streamIds(), nowMs());
    m_stream.sendPoses(m_sim->world(), streamIds(), nowMs());
    std::vector<RoomOutput> out = m_stream.take();
    if (!out.empty()) {
        m_deliver(std::move(out));
    }
    m_last_profile = m_sim->lastProfile();
    sim::TickProfile& profile = m_last_profile;
    profile.publish_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - publish_start).count();
    if (m_metrics != nullptr) {
        m_metrics->recordTick(m_name, profile);
        m_metrics->setAvatars(m_name, static_cast<double>(m_sim->world().avatars().size()));
        m_metrics->setRockets(m_name, static_cast<double>(m_sim->world().rockets().size()));
    }
    {
        std::lock_guard<std::mutex> lock(m_summary_mutex);
        ++m_summary.ticks;
        m_summary.expansions += profile.expansions;
        m_summary.overlap_ticks += profile.overlap_ticks;
        m_summary.min_budget_scale = std::min(m_summary.min_budget_scale, profile.budget_scale);
        m_summary.avatars = static_cast<std::int64_t>(m_sim->world().avatars().size());
        m_summary.time_s = m_sim->world().time();
        const std::vector<world::RocketHandle> rockets = m_sim->world().rockets();
        m_summary.rockets_in_flight = static_cast<std::int64_t>(rockets.size());
        m_summary.player_rockets_in_flight = std::count_if(
            rockets.begin(), rockets.end(),
            [&](world::RocketHandle h) { return m_sim->world().rocket(h)->shooter > 0; });
        m_tick_ms.add(profile.total_s() * 1000.0);
        m_plan_ms.add(profile.plan_s * 1000.0);
        m_world_ms.add(profile.world_s * 1000.0);
        m_publish_ms.add(profile.publish_s * 1000.0);
        m_inputs_ms.add(profile.inputs_s * 1000.0);
        // Once a second: the hash walks the whole world (stop() and hashWorld() take the last).
        const auto hz =
            static_cast<std::int64_t>(std::max(1.0, std::round(m_sim->settings().tick_hz)));
        if (m_summary.ticks % hz == 1 || hz == 1) {
            m_summary.world_hash = m_sim->world().hash();
            m_summary.world_hash_tick = m_summary.ticks;
        }
    }
    m_last_tick_ms.store(nowMs());
    m_last_tick_wall_us.store(std::chrono::duration_cast<std::chrono::microseconds>(
                                  std::chrono::steady_clock::now().time_since_epoch())
                                  .count());
    m_tick_count.fetch_add(1);
}

std::int64_t Room::clockMs() const {
    const std::int64_t now_us = std::chrono::duration_cast<std::chrono::microseconds>(
                                    std::chrono::steady_clock::now().time_since_epoch())
                                    .count();
    const std::int64_t since = std::max<std::int64_t>(0, now_us - m_last_tick_wall_us.load());
    return m_last_tick_ms.load() + std::min<std::int64_t>(since / 1000, 1000);
}

RoomSummary Room::summary() const {
    std::lock_guard<std::mutex> lock(m_summary_mutex);
    RoomSummary s = m_summary;
    s.tick_p50_ms = m_tick_ms.percentile(0.50);
    s.tick_p99_ms = m_tick_ms.percentile(0.99);
    s.tick_max_ms = m_tick_ms.max();
    s.plan_p99_ms = m_plan_ms.percentile(0.99);
    s.world_p99_ms = m_world_ms.percentile(0.99);
    s.publish_p99_ms = m_publish_ms.percentile(0.99);
    s.inputs_p99_ms = m_inputs_ms.percentile(0.99);
    return s;
}

void Room::run() {
    using Clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(1.0 / m_scenario.simulation.tick_hz));
    Clock::time_point next = Clock::now();
    while (!m_stop.load()) {
        const double late_ms =
            std::chrono::duration<double, std::milli>(Clock::now() - next).count();
        {
            std::lock_guard<std::mutex> lock(m_summary_mutex);
            m_summary.tick_late_max_ms = std::max(m_summary.tick_late_max_ms, late_ms);
        }
        tickOnce();
        next += period;
        const Clock::time_point now = Clock::now();
        if (next < now - 5 * period) {
            next = now;  // far behind: do not try to catch up with a burst of ticks
        }
        // Pacing the fixed tick rate, not synchronisation: nothing waits on another thread.
        std::this_thread::sleep_until(next);
    }
}

void Room::start() {
    if (m_running.exchange(true)) {
        return;
    }
    m_stop.store(false);
    m_thread = std::thread([this] { run(); });
}

void Room::stop() {
    m_stop.store(true);
    if (m_thread.joinable()) {
        m_thread.join();
    }
    m_running.store(false);
    hashWorld();
}

void Room::hashWorld() {
    if (!m_sim) {
        return;
    }
    std::lock_guard<std::mutex> lock(m_summary_mutex);
    m_summary.world_hash = m_sim->world().hash();
    m_summary.world_hash_tick = m_summary.ticks;
}

}  // namespace feint::net
