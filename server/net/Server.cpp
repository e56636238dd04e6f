#include "net/Server.h"

#include "net/AgonesSdk.h"
#include "net/RecordFile.h"
#include "net/SlowConsumer.h"

#include "motion/MotionLibraryFile.h"
#include "protocol/JsonCodec.h"
#include "protocol/ProtocolVersion.h"
#include "world/ClipVolumes.h"
#include "world/MotionLogRecorder.h"
#include "world/Scene.h"
#include "world/SceneVariant.h"

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <chrono>
#include <csignal>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace feint::net {
namespace {

using WsServer = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;
using Clock = std::chrono::steady_clock;

std::string resolveScenario(const std::string& dir, const std::string& name) {
    if (name.find('/') != std::string::npos || name.find(".json") != std::string::npos) {
        return name;
    }
    return dir + "/rooms/" + name + ".json";
}

/// One WebSocket connection, owned by the network thread.
struct Session {
    explicit Session(SlowConsumer b) : backlog(b) {}

    std::uint64_t id = 0;
    Hdl hdl;
    std::string room;         // set by a successful hello
    bool hello_sent = false;  // a hello is in flight or accepted
    bool joined = false;      // receives the room's broadcasts
    int version = 0;          // the protocol version it speaks, once joined
    bool own_stream = false;  // gets frames addressed to it, not the room's broadcasts
    protocol::Role role = protocol::Role::Spectator;
    double tokens = 0.0;  // input token bucket
    Clock::time_point refill = Clock::now();
    int refused_this_second = 0;
    Clock::time_point refused_window = Clock::now();
    SlowConsumer backlog;        // what its send queue lets it be sent
    bool server_closed = false;  // the server closed or cut it: its end is no client fault
    // The seq of the last cmd and cam taken from this connection: older ones are stale.
    std::optional<std::uint32_t> last_cmd_seq;
    std::optional<std::uint32_t> last_cam_seq;
};

/// Whether an input of seq `seq` is newer than the last one taken of its type (which it then
/// becomes); the first one always is.
bool takeIfNewer(std::optional<std::uint32_t>& last, std::uint32_t seq) {
    if (last && seq <= *last) {
        return false;
    }
    last = seq;
    return true;
}

}  // namespace

struct Server::Impl {
    ServerConfig config;
    std::unique_ptr<motion::MotionLibrary> library;
    std::unique_ptr<motion::MotionGraph> graph;   // of the library: what avatars play
    std::string graph_document;                   // served at /motions/graph.json
    std::unique_ptr<world::ClipVolumes> volumes;  // of the graph's library
    std::map<std::string, std::unique_ptr<world::Scene>> scenes;
    std::map<std::string, std::string> generated_scenes;  // file name -> JSON: scene variants
    std::unique_ptr<RecordFile> record;  // --record; outlives the rooms, whose ticks write to it
    std::map<std::string, std::unique_ptr<Room>> rooms;
    std::vector<std::string> room_order;
    Metrics metrics;
    StaticFiles web;
    StaticFiles scene_files;
    StaticFiles protocol_files;  // the JS codec, for the browser client
    StaticFiles lab_results;     // the lab's JSON results, for the lab page
    std::string library_path;
    std::string library_document;  // the library file's bytes, served at /motions/default.json

    asio::io_service io;
    WsServer ws;
    std::unique_ptr<asio::signal_set> signals;
    std::unique_ptr<asio::steady_timer> duration_timer;
    std::unique_ptr<asio::steady_timer> housekeeping;
    std::unique_ptr<asio::steady_timer> shutdown_timer;
    std::map<Hdl, Session, std::owner_less<Hdl>> sessions;
    std::map<std::uint64_t, Hdl> by_id;
    std::uint64_t next_session = 1;
    std::size_t max_clients_seen = 0;
    bool stopping = false;
    std::uint16_t port = 0;
    Clock::time_point started = Clock::now();
    std::unique_ptr<AgonesSdk> agones;  // set when AGONES_SDK_HTTP_PORT is

    explicit Impl(ServerConfig c)
        : config(std::move(c)),
          web(config.web_dir),
          scene_files(config.scenarios_dir + "/scenes"),
          protocol_files(config.protocol_js_dir),
          lab_results(config.scenarios_dir + "/experiments/results") {}

    const world::Scene& scene(const std::string& name,
                              std::optional<std::uint32_t> variant = std::nullopt) {
        const std::string path = config.scenarios_dir + "/scenes/" + name + ".json";
        if (variant) {
            // A variant of the scene drawn from its seed (a lab run's, feint-lab run --record),
            // served at /scenes/NAME_variant_SEED.json for the clients to draw.
            nlohmann::json doc = world::sceneVariant(world::Scene::readDocument(path), *variant);
            const std::string key = doc.at("name").get<std::string>();
            auto it = scenes.find(key);
            if (it == scenes.end()) {
                it =
                    scenes
                        .emplace(key, std::make_unique<world::Scene>(world::Scene::parse(doc, key)))
                        .first;
                generated_scenes.emplace(key + ".json", doc.dump());
            }
            return *it->second;
        }
        auto it = scenes.find(name);
        if (it == scenes.end()) {
            auto s = std::make_unique<world::Scene>(world::Scene::load(path));
            it = scenes.emplace(name, std::move(s)).first;
        }
        return *it->second;
    }

    void addRoom(const std::string& name, sim::RoomScenario scenario) {
        if (config.tick_hz > 0.0) {
            scenario.simulation.tick_hz = config.tick_hz;
        }
        if (config.deterministic) {
            scenario.simulation.budget.adaptive = false;
            scenario.simulation.budget.wall_clock_s = 0.0;
        }
        if (config.budget_nodes) {
            scenario.simulation.budget.nodes_per_tick = *config.budget_nodes;
            scenario.simulation.budget.total_nodes_per_tick = 0;
            scenario.simulation.budget.nodes_per_second = 0.0;
            scenario.simulation.budget.wall_clock_s = 0.0;
            scenario.simulation.budget.adaptive = false;
        }
        scenario.simulation.planner_threads =
            config.planner_threads > 0 ? config.planner_threads : sim::WorkerPool::defaultThreads();
        const world::Scene& s = scene(scenario.scene, scenario.scene_variant);
        auto room = std::make_unique<Room>(
            name, std::move(scenario), s, *graph, *volumes, config.seed, &metrics,
            [this, name](std::vector<RoomOutput> outs) {
                asio::post(io, [this, name, outs = std::move(outs)]() { deliver(name, outs); });
            });
        if (record) {
            // Called on the room's tick thread: the line goes to the file's one writer.
            room->setInputObserver([this, name](std::int64_t tick, const RoomInput& in) {
                nlohmann::json line = {{"tick", tick},
                                       {"room", name},
                                       {"session", in.session},
                                       {"kind", static_cast<int>(in.kind)},
                                       {"message", protocol::toMeaning(in.message)}};
                record->append(line.dump());
            });
        }
        rooms.emplace(name, std::move(room));
        room_order.push_back(name);
    }

    void load() {
        library_path = config.motions_file.empty() ? config.scenarios_dir + "/motions/default.json"
                                                   : config.motions_file;
        library = std::make_unique<motion::MotionLibrary>(motion::loadMotionLibrary(library_path));
        {
            // Served as read (clients validate it themselves): what the rooms play.
            std::ifstream in(library_path, std::ios::binary);
            std::ostringstream bytes;
            bytes << in.rdbuf();
            library_document = bytes.str();
        }
        motion::MotionGraphSettings graph_settings;
        graph_settings.kind = motion::parseMotionGraphKind(config.motion_graph);
        graph = std::make_unique<motion::MotionGraph>(*library, graph_settings);
        graph_document = graph->document();
        volumes = std::make_unique<world::ClipVolumes>(graph->pieces());
        if (!config.record_file.empty()) {
            record = std::make_unique<RecordFile>(config.record_file);
        }
        for (const std::string& s : config.scenarios) {
            sim::RoomScenario scenario =
                sim::RoomScenario::load(resolveScenario(config.scenarios_dir, s));
            if (rooms.count(scenario.name) != 0) {
                throw std::runtime_error("--scenario " + s + ": a room named '" + scenario.name +
                                         "' exists already");
            }
            if (record) {
                record->append(
                    nlohmann::json({{"format", "feint-recording"},
                                    {"version", 1},
                                    {"seed", config.seed},
                                    {"scenario", resolveScenario(config.scenarios_dir, s)},
                                    {"tick_hz", config.tick_hz},
                                    {"motion_graph", config.motion_graph},
                                    {"motions", library_path},
                                    {"budget_nodes", config.budget_nodes.value_or(0)}})
                        .dump());
            }
            addRoom(scenario.name, scenario);
        }
    }

    // ---- sending -------------------------------------------------------------------------

    /// A frame as it goes on the wire, uncompressed and unmasked (a server's frames): the same
    /// for every client, so one serves every session of a broadcast, queued as it is.
    static WsServer::message_ptr preparedFrame(const std::string& payload, bool binary) {
        const auto op =
            binary ? websocketpp::frame::opcode::binary : websocketpp::frame::opcode::text;
        auto msg = websocketpp::lib::make_shared<websocketpp::config::asio::message_type>(
            websocketpp::config::asio::message_type::con_msg_man_ptr(), op, payload.size());
        msg->set_payload(payload);
        msg->set_header(websocketpp::frame::prepare_header(
            websocketpp::frame::basic_header(op, payload.size(), true, false, false),
            websocketpp::frame::extended_header(payload.size())));
        msg->set_prepared(true);
        return msg;
    }

    /// Sends a frame to a session: `prepared` if given (a broadcast's frame, made once for
    /// every session), else the payload copied into a frame of its own.
    void send(Session& s, const std::shared_ptr<const std::string>& payload, bool binary,
              bool droppable, const WsServer::message_ptr& prepared = nullptr) {
        std::error_code ec;
        WsServer::connection_ptr con = ws.get_con_from_hdl(s.hdl, ec);
        if (ec || !con || con->get_state() != websocketpp::session::state::open) {
            return;
        }
        if (droppable && !s.backlog.sendUpdate(con->get_buffered_amount(), Clock::now())) {
            metrics.addSlowClient("skipped");
            return;
        }
        if (prepared) {
            ec = con->send(prepared);
        } else {
            // The raw-buffer overload: sent as is (no per-message deflate), one copy into the
            // queue.
            ws.send(s.hdl, payload->data(), payload->size(),
                    binary ? websocketpp::frame::opcode::binary : websocketpp::frame::opcode::text,
                    ec);
        }
        if (!ec) {
            metrics.addBytesOut(static_cast<double>(payload->size()));
            metrics.addMessageOut(1.0);
        }
    }

    void sendNow(Session& s, const protocol::ServerMessage& m) {
        send(s, std::make_shared<const std::string>(protocol::encode(m)), false, false);
    }

    void refuse(Session& s, const std::string& code, const std::string& message,
                const std::string& field) {
        protocol::ErrorMessage e;
        e.code = code;
        e.message = message;
        e.field = field;
        metrics.addError(code);
        sendNow(s, e);
    }

    void close(Session& s, websocketpp::close::status::value code, const std::string& reason) {
        s.server_closed = true;
        std::error_code ec;
        ws.close(s.hdl, code, reason, ec);
    }

    void deliver(const std::string& room, const std::vector<RoomOutput>& outs) {
        for (const RoomOutput& out : outs) {
            if (out.session != 0) {
                auto it = by_id.find(out.session);
                if (it == by_id.end()) {
                    continue;
                }
                Session& s = sessions.at(it->second);
                if (out.keyframe) {
                    s.backlog.keyframeSent();
                }
                send(s, out.payload, out.binary, out.droppable);
                if (out.joined) {
                    s.joined = true;
                    s.version = out.version;
                    s.own_stream = out.own_stream;
                }
                if (out.close_after) {
                    close(s, websocketpp::close::status::policy_violation, "refused");
                }
                continue;
            }
            WsServer::message_ptr prepared;  // made for the first session it goes to
            for (auto& [hdl, s] : sessions) {
                if (s.joined && !s.own_stream && s.room == room &&
                    (out.version == 0 || out.version == s.version)) {
                    if (!prepared) {
                        prepared = preparedFrame(*out.payload, out.binary);
                    }
                    send(s, out.payload, out.binary, out.droppable, prepared);
                }
            }
        }
    }

    // ---- receiving -----------------------------------------------------------------------

    bool allowInput(Session& s) {
        const Clock::time_point now = Clock::now();
        const double dt = std::chrono::duration<double>(now - s.refill).count();
        s.refill = now;
        s.tokens = std::min(config.input_burst, s.tokens + dt * config.max_inputs_per_s);
        if (s.tokens >= 1.0) {
            s.tokens -= 1.0;
            return true;
        }
        if (now - s.refused_window > std::chrono::seconds(1)) {
            s.refused_window = now;
            s.refused_this_second = 0;
        }
        ++s.refused_this_second;
        return false;
    }

    bool validOperator(const std::string& token) const {
        return !config.operator_token.empty() && token == config.operator_token;
    }

    void onMessage(Hdl hdl, WsServer::message_ptr msg) {
        auto it = sessions.find(hdl);
        if (it == sessions.end()) {
            return;
        }
        Session& s = it->second;
        const std::string& payload = msg->get_payload();
        metrics.addBytesIn(static_cast<double>(payload.size()));
        metrics.addMessageIn();
        if (!allowInput(s)) {
            metrics.addError("rate_limited");
            if (s.refused_this_second == 1) {
                refuse(s, "rate_limited",
                       "more than " + std::to_string(static_cast<int>(config.max_inputs_per_s)) +
                           " messages per second",
                       "");
            }
            if (s.refused_this_second > static_cast<int>(config.input_burst)) {
                metrics.addError("flood_closed");
                metrics.addFault("flood_closed");
                close(s, websocketpp::close::status::policy_violation, "flood");
            }
            return;
        }
        if (msg->get_opcode() != websocketpp::frame::opcode::text) {
            metrics.addFault("malformed");
            refuse(s, "binary_not_expected", "client messages are JSON text frames", "");
            return;
        }
        protocol::DecodeLimits limits = protocol::kClientLimits;
        limits.max_frame_bytes = config.max_message_bytes;
        protocol::ClientDecodeResult decoded = protocol::decodeClientMessage(payload, limits);
        if (const auto* err = std::get_if<protocol::ProtocolError>(&decoded)) {
            metrics.addFault("malformed");
            refuse(s, err->code, err->message, err->field);
            return;
        }
        protocol::ClientMessage& m = std::get<protocol::ClientMessage>(decoded);
        if (const auto* ping = std::get_if<protocol::Ping>(&m)) {
            protocol::Pong pong;
            pong.id = ping->id;
            pong.client_time_ms = ping->client_time_ms;
            auto room = rooms.find(s.room);
            pong.server_time_ms =
                room != rooms.end()
                    ? room->second->clockMs()
                    : std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - started)
                          .count();
            sendNow(s, pong);
            return;
        }
        if (const auto* hello = std::get_if<protocol::Hello>(&m)) {
            if (s.hello_sent) {
                refuse(s, "already_joined", "this connection has joined a room already", "/type");
                return;
            }
            auto room = rooms.find(hello->room);
            if (room == rooms.end()) {
                refuse(s, "unknown_room", "no room named '" + hello->room + "'", "/room");
                return;
            }
            if (hello->role == protocol::Role::Operator &&
                !validOperator(hello->token.value_or(""))) {
                refuse(s, "forbidden", "operator access needs the server's operator token",
                       "/token");
                return;
            }
            s.hello_sent = true;
            s.room = hello->room;
            s.role = hello->role;
            room->second->post({RoomInput::Kind::Join, s.id, m});
            return;
        }
        if (const auto* create = std::get_if<protocol::CreateRoom>(&m)) {
            if (!validOperator(create->token)) {
                refuse(s, "forbidden", "operator requests need the operator token", "/token");
                return;
            }
            if (rooms.count(create->room) != 0) {
                refuse(s, "room_exists", "a room of that name exists", "/room");
                return;
            }
            try {
                sim::RoomScenario scenario = rooms.at(room_order.front())->scenario();
                scenario.name = create->room;
                scenario.scene = create->scene;
                scenario.avatar_count = 0;
                addRoom(create->room, scenario);
                rooms.at(create->room)->start();
            } catch (const std::exception& e) {
                refuse(s, "bad_scene", e.what(), "/scene");
                return;
            }
            protocol::OperatorResult r;
            r.op = "op_create";
            r.room = create->room;
            sendNow(s, r);
            return;
        }
        auto tokenOf = [](const protocol::ClientMessage& cm) -> const std::string* {
            if (const auto* x = std::get_if<protocol::ResetRoom>(&cm))
                return &x->token;
            if (const auto* x = std::get_if<protocol::FillRoom>(&cm))
                return &x->token;
            if (const auto* x = std::get_if<protocol::SpawnAvatar>(&cm))
                return &x->token;
            return nullptr;
        };
        if (const std::string* token = tokenOf(m)) {
            if (!validOperator(*token)) {
                refuse(s, "forbidden", "operator requests need the operator token", "/token");
                return;
            }
        }
        if (!s.hello_sent) {
            refuse(s, "not_joined", "send hello first", "/type");
            return;
        }
        // A cmd or cam states the latest intent: one overtaken by a newer one is dropped.
        if (const auto* cmd = std::get_if<protocol::PilotInput>(&m)) {
            if (!takeIfNewer(s.last_cmd_seq, cmd->seq)) {
                metrics.addStaleInput("cmd");
                return;
            }
        }
        if (const auto* cam = std::get_if<protocol::CameraPose>(&m)) {
            if (!takeIfNewer(s.last_cam_seq, cam->seq)) {
                metrics.addStaleInput("cam");
                return;
            }
        }
        rooms.at(s.room)->post({RoomInput::Kind::Message, s.id, m});
    }

    // ---- HTTP ----------------------------------------------------------------------------

    std::string statusPage() const {
        std::ostringstream html;
        html << "<!doctype html><meta charset=utf-8><title>Feint</title><h1>Feint</h1><ul>";
        for (const std::string& name : room_order) {
            const RoomSummary s = rooms.at(name)->summary();
            html << "<li>room <b>" << name << "</b>: " << s.avatars << " avatars, tick p99 "
                 << s.tick_p99_ms << " ms</li>";
        }
        html << "</ul><p>WebSocket at <code>/ws</code>; <a href=/metrics>metrics</a>.</p>";
        return html.str();
    }

    void onHttp(Hdl hdl) {
        WsServer::connection_ptr con = ws.get_con_from_hdl(hdl);
        const std::string resource = con->get_resource();
        const std::string path = resource.substr(0, resource.find('?'));
        auto reply = [&](websocketpp::http::status_code::value code, const std::string& body,
                         const std::string& type) {
            con->set_status(code);
            con->set_body(body);
            con->replace_header("Content-Type", type);
            con->replace_header("Cache-Control", "no-cache");
        };
        if (path == "/healthz") {
            reply(websocketpp::http::status_code::ok, "ok\n", "text/plain");
            return;
        }
        if (path == "/readyz") {
            bool ready = !stopping;
            for (const auto& [name, room] : rooms) {
                ready = ready && room->running() && room->tickCount() > 0;
            }
            reply(ready ? websocketpp::http::status_code::ok
                        : websocketpp::http::status_code::service_unavailable,
                  ready ? "ready\n" : "not ready\n", "text/plain");
            return;
        }
        if (path == "/metrics") {
            metrics.setClients(static_cast<double>(sessions.size()));
            reply(websocketpp::http::status_code::ok, metrics.serialize(),
                  "text/plain; version=0.0.4");
            return;
        }
        if (path == "/rooms") {
            nlohmann::json list = nlohmann::json::array();
            for (const std::string& name : room_order) {
                const RoomSummary s = rooms.at(name)->summary();
                list.push_back({{"name", name},
                                {"scene", rooms.at(name)->scene().name()},
                                {"avatars", s.avatars},
                                {"tick_hz", rooms.at(name)->scenario().simulation.tick_hz}});
            }
            reply(websocketpp::http::status_code::ok, list.dump(), "application/json");
            return;
        }
        if (path == "/motions/graph.json") {
            reply(websocketpp::http::status_code::ok, graph_document, "application/json");
            return;
        }
        if (path == "/motions/default.json") {
            reply(websocketpp::http::status_code::ok, library_document, "application/json");
            return;
        }
        if (path.rfind("/protocol/", 0) == 0) {
            if (auto f = protocol_files.serve(path.substr(10))) {
                reply(websocketpp::http::status_code::ok, f->body, f->content_type);
                return;
            }
        }
        if (path.rfind("/lab/results/", 0) == 0) {
            if (auto f = lab_results.serve(path.substr(13))) {
                reply(websocketpp::http::status_code::ok, f->body, f->content_type);
                return;
            }
        }
        if (path.rfind("/scenes/", 0) == 0) {
            if (const auto g = generated_scenes.find(path.substr(8)); g != generated_scenes.end()) {
                reply(websocketpp::http::status_code::ok, g->second, "application/json");
                return;
            }
            if (auto f = scene_files.serve(path.substr(8))) {
                reply(websocketpp::http::status_code::ok, f->body, f->content_type);
                return;
            }
        }
        if (auto f = web.serve(path.empty() ? "" : path.substr(1))) {
            reply(websocketpp::http::status_code::ok, f->body, f->content_type);
            return;
        }
        if (path == "/") {
            reply(websocketpp::http::status_code::ok, statusPage(), "text/html; charset=utf-8");
            return;
        }
        reply(websocketpp::http::status_code::not_found, "not found\n", "text/plain");
    }

    bool originAllowed(const std::string& origin) const {
        if (origin.empty()) {
            return true;  // not a browser: nothing to check
        }
        if (config.allowed_origins.empty()) {
            const std::string p = std::to_string(port);
            return origin == "http://127.0.0.1:" + p || origin == "http://localhost:" + p ||
                   origin == "http://" + config.host + ":" + p;
        }
        for (const std::string& o : config.allowed_origins) {
            if (o == "*" || o == origin) {
                return true;
            }
        }
        return false;
    }

    bool onValidate(Hdl hdl) {
        WsServer::connection_ptr con = ws.get_con_from_hdl(hdl);
        if (stopping) {
            con->set_status(websocketpp::http::status_code::service_unavailable);
            return false;
        }
        if (con->get_resource() != "/ws") {
            con->set_status(websocketpp::http::status_code::not_found);
            return false;
        }
        if (sessions.size() >= config.max_clients) {
            metrics.addError("connection_cap");
            con->set_status(websocketpp::http::status_code::service_unavailable);
            return false;
        }
        if (!originAllowed(con->get_origin())) {
            metrics.addError("origin_refused");
            con->set_status(websocketpp::http::status_code::forbidden);
            return false;
        }
        return true;
    }

    void onOpen(Hdl hdl) {
        Session s(SlowConsumer(config.send_backlog_bytes, config.slow_close_s));
        s.id = next_session++;
        s.hdl = hdl;
        s.tokens = config.input_burst;
        by_id[s.id] = hdl;
        sessions.insert_or_assign(hdl, s);
        max_clients_seen = std::max(max_clients_seen, sessions.size());
        metrics.addConnectionOpened();
        metrics.setClients(static_cast<double>(sessions.size()));
        if (agones) {
            agones->playerConnected(s.id);
        }
    }

    void onClose(Hdl hdl) {
        auto it = sessions.find(hdl);
        if (it == sessions.end()) {
            return;
        }
        WsServer::connection_ptr con = ws.get_con_from_hdl(hdl);
        if (con && con->get_local_close_code() == websocketpp::close::status::message_too_big) {
            metrics.addError("frame_too_large");
            metrics.addFault("malformed");
        }
        // Gone without a close handshake on either side (killed, cable cut), and not cut by us.
        if (con && !stopping && !it->second.server_closed &&
            con->get_remote_close_code() == websocketpp::close::status::abnormal_close &&
            con->get_local_close_code() == websocketpp::close::status::abnormal_close) {
            metrics.addFault("abrupt_disconnect");
        }
        if (!it->second.room.empty() && rooms.count(it->second.room) != 0) {
            rooms.at(it->second.room)->post({RoomInput::Kind::Leave, it->second.id, {}});
        }
        if (agones) {
            agones->playerDisconnected(it->second.id);
        }
        by_id.erase(it->second.id);
        sessions.erase(it);
        metrics.setClients(static_cast<double>(sessions.size()));
        if (stopping && sessions.empty()) {
            finish();
        }
    }

    /// Hands memory freed since the last call back to the system, at most every 10 s. A storm
    /// of joins frees megabytes of keyframes and connection buffers at once; the allocator would
    /// keep them, and RSS (what a memory limit sees) would stay at each burst's high-water mark.
    void releaseFreedMemory(Clock::time_point now) {
        if (now - last_trim < std::chrono::seconds(10)) {
            return;
        }
        last_trim = now;
#if defined(__GLIBC__)
        malloc_trim(0);
#endif
    }
    Clock::time_point last_trim = Clock::now();

    void scheduleHousekeeping() {
        housekeeping->expires_after(std::chrono::milliseconds(100));
        housekeeping->async_wait([this](const std::error_code& ec) {
            if (ec || stopping) {
                return;
            }
            const Clock::time_point now = Clock::now();
            releaseFreedMemory(now);
            std::vector<Hdl> too_slow;
            for (auto& [hdl, s] : sessions) {
                if (!s.backlog.behind()) {
                    continue;
                }
                std::error_code e2;
                WsServer::connection_ptr con = ws.get_con_from_hdl(hdl, e2);
                if (e2 || !con) {
                    continue;
                }
                switch (s.backlog.check(con->get_buffered_amount(), now)) {
                    case SlowConsumer::Verdict::Resync:
                        rooms.at(s.room)->post({RoomInput::Kind::Resync, s.id, {}});
                        break;
                    case SlowConsumer::Verdict::Close:
                        too_slow.push_back(hdl);
                        break;
                    case SlowConsumer::Verdict::Nothing:
                        break;
                }
            }
            for (const Hdl& hdl : too_slow) {
                metrics.addSlowClient("closed");
                metrics.addFault("slow_client_closed");
                sessions.at(hdl).server_closed = true;
                std::error_code e3;
                // A client that does not read cannot take a close handshake either.
                ws.get_con_from_hdl(hdl, e3)->terminate(e3);
            }
            scheduleHousekeeping();
        });
    }

    void beginShutdown() {
        if (stopping) {
            return;
        }
        stopping = true;
        if (agones) {
            agones->shutdown();
        }
        std::error_code ec;
        ws.stop_listening(ec);
        for (const std::string& name : room_order) {
            rooms.at(name)->stop();
        }
        if (housekeeping) {
            housekeeping->cancel();
        }
        if (duration_timer) {
            duration_timer->cancel();
        }
        // The rooms are stopped and their last frames are queued on this thread: the closes go
        // after them, so every client hears the last tick before its 1001.
        asio::post(io, [this]() {
            for (auto& [hdl, s] : sessions) {
                std::error_code e2;
                ws.close(hdl, websocketpp::close::status::going_away, "server shutting down", e2);
            }
        });
        // Clients that do not answer the close handshake are cut off after a second.
        shutdown_timer = std::make_unique<asio::steady_timer>(io);
        shutdown_timer->expires_after(std::chrono::milliseconds(1000));
        shutdown_timer->async_wait([this](const std::error_code&) { finish(); });
        if (sessions.empty()) {
            finish();
        }
    }

    bool finished = false;
    void finish() {
        if (finished) {
            return;
        }
        finished = true;
        if (signals) {
            std::error_code ec;
            signals->cancel(ec);
        }
        if (shutdown_timer) {
            shutdown_timer->cancel();
        }
        // Terminating a connection runs its close handler at once, which takes it out of
        // `sessions`: the handles are copied first.
        std::vector<Hdl> open;
        open.reserve(sessions.size());
        for (const auto& entry : sessions) {
            open.push_back(entry.first);
        }
        for (const Hdl& hdl : open) {
            std::error_code ec;
            WsServer::connection_ptr con = ws.get_con_from_hdl(hdl, ec);
            if (!ec && con) {
                con->terminate(ec);
            }
        }
        io.stop();
    }

    nlohmann::json summaryJson() const {
        nlohmann::json rooms_json = nlohmann::json::array();
        for (const std::string& name : room_order) {
            const RoomSummary s = rooms.at(name)->summary();
            rooms_json.push_back({{"name", s.name},
                                  {"ticks", s.ticks},
                                  {"time_s", s.time_s},
                                  {"avatars", s.avatars},
                                  {"tick_p50_ms", s.tick_p50_ms},
                                  {"tick_p99_ms", s.tick_p99_ms},
                                  {"tick_max_ms", s.tick_max_ms},
                                  {"tick_late_max_ms", s.tick_late_max_ms},
                                  {"plan_p99_ms", s.plan_p99_ms},
                                  {"world_p99_ms", s.world_p99_ms},
                                  {"publish_p99_ms", s.publish_p99_ms},
                                  {"inputs_p99_ms", s.inputs_p99_ms},
                                  {"min_budget_scale", s.min_budget_scale},
                                  {"expansions", s.expansions},
                                  {"overlap_ticks", s.overlap_ticks},
                                  {"knockouts", s.knockouts},
                                  {"respawns", s.respawns},
                                  {"crowded_knockouts", s.crowded_knockouts},
                                  {"staggered_knockouts", s.staggered_knockouts},
                                  {"give_ways", s.give_ways},
                                  {"fire_requested", s.fire_requested},
                                  {"fire_accepted", s.fire_accepted},
                                  {"fire_rejected", s.fire_rejected},
                                  {"rockets_launched", s.rockets_launched},
                                  {"rockets_ended", s.rockets_ended},
                                  {"player_rockets_ended", s.player_rockets_ended},
                                  {"rockets_in_flight", s.rockets_in_flight},
                                  {"player_rockets_in_flight", s.player_rockets_in_flight},
                                  {"world_hash", s.world_hash},
                                  {"world_hash_tick", s.world_hash_tick}});
        }
        return {{"format", "feint-server-summary"},
                {"protocol_version", protocol::kProtocolVersion},
                {"seed", config.seed},
                {"port", port},
                {"wall_s", std::chrono::duration<double>(Clock::now() - started).count()},
                {"max_clients", max_clients_seen},
                {"rooms", rooms_json}};
    }
};

Server::Server(ServerConfig config) : m_impl(std::make_unique<Impl>(std::move(config))) {
    m_impl->load();
    m_impl->agones = AgonesSdk::fromEnvironment();
}

Server::~Server() = default;

int Server::run() {
    Impl& s = *m_impl;
    s.ws.clear_access_channels(websocketpp::log::alevel::all);
    s.ws.clear_error_channels(websocketpp::log::elevel::all);
    s.ws.init_asio(&s.io);
    s.ws.set_reuse_addr(true);
    s.ws.set_listen_backlog(1024);
    s.ws.set_max_message_size(s.config.max_message_bytes);
    // Set on each accepted socket before the handshake. No Nagle: a tick's frames are small
    // and go out at once (with it, one waited for the ACK of the one before: 40 ms at a time
    // behind the peer's delayed ACKs). A fixed send buffer also turns the kernel's send-buffer
    // autotuning off for the socket.
    s.ws.set_tcp_pre_init_handler([&s](Hdl h) {
        std::error_code ec;
        WsServer::connection_ptr con = s.ws.get_con_from_hdl(h, ec);
        if (ec || !con) {
            return;
        }
        con->get_socket().set_option(asio::ip::tcp::no_delay(true), ec);
        if (s.config.socket_send_buffer_bytes > 0) {
            const int bytes = static_cast<int>(s.config.socket_send_buffer_bytes);
            con->get_socket().set_option(asio::socket_base::send_buffer_size(bytes), ec);
        }
    });
    s.ws.set_http_handler([&s](Hdl h) { s.onHttp(h); });
    s.ws.set_validate_handler([&s](Hdl h) { return s.onValidate(h); });
    s.ws.set_open_handler([&s](Hdl h) { s.onOpen(h); });
    s.ws.set_close_handler([&s](Hdl h) { s.onClose(h); });
    s.ws.set_fail_handler([&s](Hdl h) { s.onClose(h); });
    s.ws.set_message_handler([&s](Hdl h, WsServer::message_ptr m) { s.onMessage(h, m); });
    std::error_code ec;
    s.ws.listen(asio::ip::tcp::endpoint(asio::ip::make_address(s.config.host), s.config.port), ec);
    if (ec) {
        std::cerr << "feint-server: cannot listen on " << s.config.host << ":" << s.config.port
                  << ": " << ec.message() << "\n";
        return 1;
    }
    s.port = s.ws.get_local_endpoint(ec).port();
    s.ws.start_accept();
    for (const std::string& name : s.room_order) {
        s.rooms.at(name)->start();
    }
    s.signals = std::make_unique<asio::signal_set>(s.io, SIGINT, SIGTERM);
    s.signals->async_wait([&s](const std::error_code& e, int) {
        if (!e) {
            s.beginShutdown();
        }
    });
    if (s.config.duration_s > 0.0) {
        s.duration_timer = std::make_unique<asio::steady_timer>(s.io);
        s.duration_timer->expires_after(std::chrono::duration_cast<std::chrono::milliseconds>(
            std::chrono::duration<double>(s.config.duration_s)));
        s.duration_timer->async_wait([&s](const std::error_code& e) {
            if (!e) {
                s.beginShutdown();
            }
        });
    }
    s.housekeeping = std::make_unique<asio::steady_timer>(s.io);
    s.scheduleHousekeeping();
    if (s.agones) {
        s.agones->start();
    }
    std::cout << "feint-server: serving room" << (s.room_order.size() > 1 ? "s" : "");
    for (const std::string& name : s.room_order) {
        std::cout << " " << name;
    }
    std::cout << " at http://" << s.config.host << ":" << s.port << "/  (WebSocket ws://"
              << s.config.host << ":" << s.port << "/ws)" << std::endl;
    if (!s.config.watch_file.empty()) {
        for (const std::string& name : s.room_order) {
            std::cout << "feint-server: watch " << name << " at http://" << s.config.host << ":"
                      << s.port << "/?room=" << name << "&role=spectator&follow=0" << std::endl;
        }
    }
    s.io.run();
    for (const std::string& name : s.room_order) {
        s.rooms.at(name)->stop();
    }
    const nlohmann::json summary = s.summaryJson();
    if (!s.config.summary_file.empty()) {
        std::ofstream out(s.config.summary_file);
        out << summary.dump(2) << "\n";
    }
    if (s.record) {
        for (const std::string& name : s.room_order) {
            const RoomSummary r = s.rooms.at(name)->summary();
            s.record->append(nlohmann::json({{"end", true},
                                             {"room", name},
                                             {"ticks", r.ticks},
                                             {"world_hash", r.world_hash}})
                                 .dump());
        }
        s.record->close();
    }
    return 0;
}

int Server::replay() {
    Impl& s = *m_impl;
    std::ifstream in(s.config.replay_file);
    if (!in) {
        std::cerr << "feint-server: " << s.config.replay_file << ": cannot be read\n";
        return 1;
    }
    // Every room's inputs, in the order its tick applied them (the rooms' lines interleave).
    std::map<std::string, std::vector<nlohmann::json>> inputs;
    std::vector<nlohmann::json> ends;
    bool header = false;
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_discarded() || !j.is_object()) {
            std::cerr << "feint-server: " << s.config.replay_file << ":" << line_no
                      << ": not a JSON object\n";
            return 1;
        }
        if (j.contains("format")) {
            header = true;
        } else if (j.contains("end")) {
            ends.push_back(std::move(j));
        } else {
            inputs[j.value("room", "")].push_back(std::move(j));
        }
    }
    if (!header || ends.empty()) {
        std::cerr << "feint-server: " << s.config.replay_file
                  << ": needs a header line and an end line\n";
        return 1;
    }
    nlohmann::json rooms = nlohmann::json::array();
    bool all_match = true;
    motion::MotionLog log;
    log.graph = s.graph->settings();
    log.pieces = static_cast<int>(s.graph->pieces().clips().size());
    for (const nlohmann::json& end : ends) {
        const std::string room_name = end.value("room", "");
        if (s.rooms.count(room_name) == 0) {
            std::cerr << "feint-server: the recording's room '" << room_name
                      << "' is not one of the replayed scenarios'\n";
            return 1;
        }
        Room& room = *s.rooms.at(room_name);
        const std::vector<nlohmann::json>& own = inputs[room_name];
        const std::int64_t ticks = end.value("ticks", std::int64_t{0});
        std::size_t next = 0;
        world::MotionLogRecorder recorder(room_name);
        recorder.observe(room.world());
        for (std::int64_t t = 0; t < ticks; ++t) {
            while (next < own.size() && own[next].value("tick", std::int64_t{-1}) == t) {
                const nlohmann::json& j = own[next++];
                RoomInput ri;
                ri.kind = static_cast<RoomInput::Kind>(j.value("kind", 0));
                ri.session = j.value("session", std::uint64_t{0});
                const protocol::ClientDecodeResult m =
                    protocol::clientMessageFromMeaning(j["message"]);
                if (const auto* msg = std::get_if<protocol::ClientMessage>(&m)) {
                    ri.message = *msg;
                }
                room.post(std::move(ri));
            }
            room.tickOnce();
            recorder.observe(room.world());
        }
        recorder.moveInto(log);
        room.hashWorld();
        const std::uint64_t hash = room.summary().world_hash;
        const std::uint64_t expected = end.value("world_hash", std::uint64_t{0});
        all_match = all_match && hash == expected;
        rooms.push_back({{"room", room_name},
                         {"ticks", ticks},
                         {"inputs", own.size()},
                         {"world_hash", hash},
                         {"expected_hash", expected},
                         {"match", hash == expected}});
    }
    if (!s.config.motion_log_file.empty()) {
        std::ofstream out(s.config.motion_log_file);
        motion::writeMotionLog(out, log);
        if (!out.flush()) {
            std::cerr << "feint-server: " << s.config.motion_log_file << ": cannot be written\n";
            return 1;
        }
    }
    const nlohmann::json result = {
        {"format", "feint-replay"}, {"rooms", rooms}, {"match", all_match}};
    std::cout << result.dump() << std::endl;
    if (!s.config.summary_file.empty()) {
        std::ofstream out(s.config.summary_file);
        out << result.dump(2) << "\n";
    }
    return all_match ? 0 : 1;
}

}  // namespace feint::net
