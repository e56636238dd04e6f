// The real feint-server over real sockets: HTTP routes, the hello exchange, and every boundary
// of issue 6 (malformed input, limits, authority, shutdown), each with its error and metric.

#include "TestPaths.h"

#include "../motion/MocapFixture.h"
#include "HttpGet.h"
#include "ServerProcess.h"
#include "SlowReader.h"
#include "TestClient.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <thread>

using feint::test::hello;
using feint::test::httpGet;
using feint::test::ServerProcess;
using feint::test::TestClient;
using nlohmann::json;

namespace {

/// Where a test's files go: the system's temporary folder, never the folder it runs in.
std::string scratch(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("feint-" + name)).string();
}

/// A program of the build run to its end: its exit status and what it printed (both streams).
struct Ran {
    int status = 0;
    std::string said;
};

Ran runProgram(const std::string& program_and_args, const std::string& log_name) {
    const std::string log = scratch(log_name);
    const std::string cmd =
        std::string(FEINT_BIN_DIR) + "/" + program_and_args + " > " + log + " 2>&1";
    Ran ran;
    ran.status = std::system(cmd.c_str());
    std::ifstream in(log);
    ran.said.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return ran;
}

json readJson(const std::string& path) {
    std::ifstream in(path);
    return json::parse(in);
}

void writeJson(const std::string& path, const json& doc) {
    std::ofstream out(path);
    out << doc.dump();
}

std::vector<std::string> quiet(std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"--scenario", "quiet_field", "--planner-threads", "1"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

json joined(TestClient& c, const std::string& role) {
    c.send(hello(role, "quiet_field"));
    const auto welcome = c.waitType("welcome");
    REQUIRE(welcome);
    REQUIRE(c.waitType("keyframe"));
    return *welcome;
}

std::optional<json> errorWith(TestClient& c, const std::string& code) {
    return c.waitJson([&](const json& j) {
        return j.value("type", "") == "error" && j.value("code", "") == code;
    });
}

double metric(int port, const std::string& line_prefix) {
    const std::string body = httpGet(port, "/metrics").body;
    std::size_t at = body.find(line_prefix);
    if (at == std::string::npos) {
        return 0.0;
    }
    at += line_prefix.size();
    return std::atof(body.c_str() + body.find(' ', at));
}

/// Polls /metrics (every 50 ms, for at most 10 s) until the value passes `done`; the last value.
double metricWhen(int port, const std::string& line_prefix,
                  const std::function<bool(double)>& done) {
    double v = metric(port, line_prefix);
    for (int i = 0; i < 200 && !done(v); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the poll's interval
        v = metric(port, line_prefix);
    }
    return v;
}

const std::string kMalformed = "feint_faults_total{kind=\"malformed\"}";
const std::string kAbrupt = "feint_faults_total{kind=\"abrupt_disconnect\"}";
const std::string kClients = "\nfeint_clients";  // unlabelled: the sample line, not # HELP

}  // namespace

TEST_CASE("Server: HTTP routes on the WebSocket's port") {
    ServerProcess server(quiet({"--motion-graph", "exits"}));
    CHECK(httpGet(server.port(), "/healthz").status == 200);
    const auto ready = httpGet(server.port(), "/readyz");
    CHECK((ready.status == 200 || ready.status == 503));
    const auto library = httpGet(server.port(), "/motions/default.json");
    CHECK(library.status == 200);
    CHECK(json::parse(library.body)["clips"].size() == 24);  // Figure 6.1's 22, 2 knockout
    // What avatars play: the pieces of the exits graph, a library clients parse as any other.
    const auto graph = httpGet(server.port(), "/motions/graph.json");
    CHECK(graph.status == 200);
    const json pieces = json::parse(graph.body);
    CHECK(pieces["clips"].size() > 24);
    CHECK(pieces["clips"][0]["name"] == "Stop to Walk [0-6]");
    CHECK(json::parse(httpGet(server.port(), "/scenes/open_field.json").body)["name"] ==
          "open_field");
    CHECK(httpGet(server.port(), "/protocol/codec.js").status == 200);
    CHECK(httpGet(server.port(), "/rooms").body.find("quiet_field") != std::string::npos);
    const std::string metrics = httpGet(server.port(), "/metrics").body;
    CHECK(metrics.find("feint_tick_phase_seconds_bucket") != std::string::npos);
    CHECK(metrics.find("phase=\"plan\"") != std::string::npos);
    CHECK(metrics.find("feint_planner_expansions_total") != std::string::npos);
    CHECK(httpGet(server.port(), "/scenes/../motions/default.json").status == 404);
    CHECK(httpGet(server.port(), "/nothing-here").status == 404);
}

TEST_CASE("Server: --motions runs and serves another library, and a broken one is refused") {
    // The shipped library with its first clip renamed: another file, the same motion.
    json library = readJson(std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json");
    library["clips"][0]["name"] = "Stop to Walk, another library";
    const std::string path = scratch("server-test-motions.json");
    writeJson(path, library);
    {
        ServerProcess server(quiet({"--motions", path}));
        const json served = json::parse(httpGet(server.port(), "/motions/default.json").body);
        CHECK(served["clips"][0]["name"] == "Stop to Walk, another library");
        const json graph = json::parse(httpGet(server.port(), "/motions/graph.json").body);
        CHECK(graph["clips"][0]["name"] == "Stop to Walk, another library");
        TestClient c(server.wsUrl());
        joined(c, "spectator");
        CHECK(server.stop() == 0);
    }
    // A clip without its fields: the server names the file and the field, and does not start.
    library["clips"][1].erase("frames");
    writeJson(path, library);
    const Ran refused =
        runProgram("feint-server --port 0 --motions " + path, "server-test-motions.err");
    INFO(refused.said);
    CHECK(refused.status != 0);
    CHECK(refused.said.find(path) != std::string::npos);
    CHECK(refused.said.find("/clips/1") != std::string::npos);
}

TEST_CASE(
    "Server: a walking library cut from motion capture runs with --motions, and one with "
    "no Stand is refused") {
    const std::string takes = std::string(FEINT_MOCAP_DIR) + "/131_01.bvh " +
                              std::string(FEINT_MOCAP_DIR) + "/131_02.bvh";
    if (!feint::motion::test::mocapPresent() || !feint::motion::test::mocapPresent("131_02.bvh")) {
        return;
    }
    const std::string path = scratch("server-test-mocap-walk.json");
    const Ran built =
        runProgram("feint-motion mocap-walk " + takes + " --out " + path, "server-test-mocap.out");
    INFO(built.said);
    REQUIRE(built.status == 0);
    {
        ServerProcess server(quiet({"--motions", path}));
        const json graph = json::parse(httpGet(server.port(), "/motions/graph.json").body);
        std::map<int, std::string> names;
        for (const json& clip : graph["clips"]) {
            names[clip["id"].get<int>()] = clip["name"].get<std::string>();
        }
        CHECK(names.at(1) == "Stand");
        TestClient pilot(server.wsUrl());
        const json w = joined(pilot, "pilot");
        REQUIRE(w.contains("a"));
        const int avatar = w["a"].get<int>();
        pilot.send({{"type", "cmd"}, {"seq", 1}, {"c", "forward"}, {"vy", 0}});
        // Its avatar sets off: a segment of a clip that is not one of the standing ones.
        const auto walking = pilot.waitJson([&](const json& j) {
            if (j.value("type", "") != "events" || !j.contains("seg")) {
                return false;
            }
            for (const json& seg : j["seg"]) {
                const auto it = names.find(seg[1].get<int>());
                if (seg[0].get<int>() == avatar && it != names.end() && it->second != "Stand" &&
                    it->second.rfind("Stand (", 0) != 0) {
                    return true;
                }
            }
            return false;
        });
        CHECK(walking);
        CHECK(server.stop() == 0);
    }
    // A run recorded with it replays with it: the recording names its library.
    const std::string recording = scratch("server-test-mocap-walk.recording");
    std::remove(recording.c_str());
    const Ran recorded = runProgram(
        "feint-server --port 0 --scenario quiet_field --duration 2 "
        "--budget-nodes 40 --motions " +
            path + " --record " + recording,
        "server-test-mocap-record.out");
    INFO(recorded.said);
    REQUIRE(recorded.status == 0);
    const Ran replayed =
        runProgram("feint-server --replay " + recording, "server-test-mocap-replay.out");
    INFO(replayed.said);
    CHECK(replayed.status == 0);
    CHECK(replayed.said.find("\"match\":true") != std::string::npos);
    // Without a clip named Stand, no room can spawn its avatars: refused, saying so.
    json library = readJson(path);
    library["clips"][0]["name"] = "Standing";
    writeJson(path, library);
    const Ran refused =
        runProgram("feint-server --port 0 --motions " + path, "server-test-mocap-walk.err");
    INFO(refused.said);
    CHECK(refused.status != 0);
    CHECK(refused.said.find("no clip named 'Stand'") != std::string::npos);
}

TEST_CASE("Server: hello gets welcome then keyframe, an unknown version is refused and closed") {
    ServerProcess server(quiet());
    TestClient c(server.wsUrl());
    const json w = joined(c, "spectator");
    CHECK(w["v"] == 1);
    CHECK(w["room"] == "quiet_field");
    CHECK(w["lib"] == "/motions/graph.json");
    const auto key = c.waitType("keyframe");
    CHECK((*key)["avatars"].size() == 4);
    CHECK((*key)["seg"].size() >= 4);

    TestClient old(server.wsUrl());
    old.send({{"type", "hello"}, {"v", 99}, {"role", "spectator"}, {"room", "quiet_field"}});
    const auto e = errorWith(old, "unsupported_version");
    REQUIRE(e);
    CHECK((*e)["versions"] == json::array({7, 6, 5, 4, 3, 2, 1}));
    CHECK(old.waitClosed());
}

TEST_CASE("Server: malformed client messages get a clear error and the connection carries on") {
    ServerProcess server(quiet());
    TestClient c(server.wsUrl());
    TestClient other(server.wsUrl());
    joined(c, "shooter");
    joined(other, "spectator");

    c.sendText("{not json");
    CHECK(errorWith(c, "malformed_json"));
    c.send({{"type", "warp"}});
    const auto unknown = errorWith(c, "unknown_type");
    REQUIRE(unknown);
    CHECK((*unknown)["field"] == "/type");
    c.send({{"type", "cam"}, {"seq", 1}, {"yaw", 0}, {"pitch", 0}});
    const auto missing = errorWith(c, "missing_field");
    REQUIRE(missing);
    CHECK((*missing)["field"] == "/p");
    c.send({{"type", "cam"}, {"seq", 2}, {"p", {0, "high", 0}}, {"yaw", 0}, {"pitch", 0}});
    CHECK(errorWith(c, "wrong_type"));
    c.send({{"type", "cam"}, {"seq", 3}, {"p", {0, 1e300, 0}}, {"yaw", 0}, {"pitch", 0}});
    CHECK(errorWith(c, "out_of_range"));
    c.sendBinary(std::string("\x01\x02\x03", 3));
    CHECK(errorWith(c, "binary_not_expected"));

    // Still connected and answered; the other client saw no error at all.
    c.send({{"type", "ping"}, {"id", 5}, {"ct", 1}});
    CHECK(c.waitJson([](const json& j) { return j.value("type", "") == "pong" && j["id"] == 5; }));
    CHECK(c.open());
    CHECK_FALSE(other.waitType("error", 0.5));
    CHECK(metric(server.port(), "feint_errors_total{kind=\"malformed_json\"}") >= 1.0);
    CHECK(metric(server.port(), "feint_errors_total{kind=\"binary_not_expected\"}") >= 1.0);
    // Each of the six frames that did not decode is one malformed-frame fault; hellos and
    // pings are none.
    CHECK(metric(server.port(), kMalformed) == 6.0);
}

TEST_CASE("Server: a frame over the size limit closes that connection only, with 1009") {
    ServerProcess server(quiet({"--max-message-bytes", "1024"}));
    TestClient big(server.wsUrl());
    TestClient other(server.wsUrl());
    joined(big, "spectator");
    joined(other, "spectator");
    big.sendText("{\"type\":\"ping\",\"pad\":\"" + std::string(4000, 'x') + "\"}");
    const auto code = big.waitClosed();
    REQUIRE(code);
    CHECK(*code == 1009);
    other.send({{"type", "ping"}, {"id", 1}, {"ct", 1}});
    CHECK(other.waitType("pong"));
    CHECK(metricWhen(server.port(), kMalformed, [](double v) { return v >= 1.0; }) == 1.0);
}

TEST_CASE("Server: the server owns fire: interval, origin, camera, role") {
    ServerProcess server(quiet());
    TestClient shooter(server.wsUrl());
    joined(shooter, "shooter");
    auto ack = [&](int seq) {
        return shooter.waitJson([&](const json& j) {
            return j.value("type", "") == "fire_ack" && j.value("seq", -1) == seq;
        });
    };
    shooter.send(
        {{"type", "fire"}, {"seq", 1}, {"p", {0, 1700, -10000}}, {"yaw", 0}, {"pitch", 0}});
    REQUIRE(ack(1));
    CHECK(ack(1)->value("why", "") == "no_camera");
    shooter.send({{"type", "cam"}, {"seq", 2}, {"p", {0, 1700, -10000}}, {"yaw", 0}, {"pitch", 0}});
    shooter.send(
        {{"type", "fire"}, {"seq", 3}, {"p", {0, 1700, -10000}}, {"yaw", 0}, {"pitch", 0}});
    shooter.send(
        {{"type", "fire"}, {"seq", 4}, {"p", {0, 1700, -10000}}, {"yaw", 0}, {"pitch", 0}});
    shooter.send(
        {{"type", "fire"}, {"seq", 5}, {"p", {5000, 1700, -10000}}, {"yaw", 0}, {"pitch", 0}});
    REQUIRE(ack(3));
    CHECK(ack(3)->value("ok", 0) == 1);
    CHECK(ack(3)->contains("r"));
    REQUIRE(ack(4));
    CHECK(ack(4)->value("why", "") == "fire_too_soon");
    REQUIRE(ack(5));
    CHECK(ack(5)->value("why", "") == "bad_origin");
    // The accepted rocket is launched for everyone, as this shooter's.
    CHECK(shooter.waitJson(
        [](const json& j) { return j.value("type", "") == "events" && j.contains("launch"); }));

    TestClient spectator(server.wsUrl());
    joined(spectator, "spectator");
    spectator.send({{"type", "fire"}, {"seq", 1}, {"p", {0, 1700, 0}}, {"yaw", 0}, {"pitch", 0}});
    CHECK(errorWith(spectator, "forbidden"));
}

TEST_CASE("Server: a pilot steers only its own avatar, others may not steer") {
    ServerProcess server(quiet());
    TestClient pilot(server.wsUrl());
    const json w = joined(pilot, "pilot");
    REQUIRE(w.contains("a"));
    pilot.send({{"type", "cmd"}, {"seq", 1}, {"c", "forward"}, {"vy", 0}});
    CHECK_FALSE(pilot.waitType("error", 0.5));
    // A second pilot gets a different avatar; asking for a taken one is refused.
    TestClient second(server.wsUrl());
    second.send(
        {{"type", "hello"}, {"v", 1}, {"role", "pilot"}, {"room", "quiet_field"}, {"a", w["a"]}});
    CHECK(errorWith(second, "avatar_unavailable"));
    const auto w2 = second.waitType("welcome");
    REQUIRE(w2);
    CHECK((*w2)["a"] != w["a"]);
    TestClient spectator(server.wsUrl());
    joined(spectator, "spectator");
    spectator.send({{"type", "cmd"}, {"seq", 1}, {"c", "left"}, {"vy", 0}});
    CHECK(errorWith(spectator, "forbidden"));
}

TEST_CASE("Server: a cmd or cam older than the last one taken from the connection is ignored") {
    const std::string recording = scratch("server-test-recording-stale.jsonl");
    std::remove(recording.c_str());
    {
        ServerProcess server(quiet({"--record", recording}));
        TestClient pilot(server.wsUrl());
        TestClient shooter(server.wsUrl());
        joined(pilot, "pilot");
        joined(shooter, "shooter");
        // Reordered on the way: 5 then 3. Only 5 and 6 reach the room.
        pilot.send({{"type", "cmd"}, {"seq", 5}, {"c", "left"}, {"vy", 0}});
        pilot.send({{"type", "cmd"}, {"seq", 3}, {"c", "forward"}, {"vy", 0}});
        pilot.send({{"type", "cmd"}, {"seq", 5}, {"c", "back"}, {"vy", 0}});
        pilot.send({{"type", "cmd"}, {"seq", 6}, {"c", "right"}, {"vy", 0}});
        // The camera stays where the newer cam put it: a shot from there is accepted.
        shooter.send(
            {{"type", "cam"}, {"seq", 10}, {"p", {0, 1700, -10000}}, {"yaw", 0}, {"pitch", 0}});
        shooter.send(
            {{"type", "cam"}, {"seq", 9}, {"p", {8000, 1700, -10000}}, {"yaw", 0}, {"pitch", 0}});
        shooter.send(
            {{"type", "fire"}, {"seq", 11}, {"p", {0, 1700, -10000}}, {"yaw", 0}, {"pitch", 0}});
        const auto ack = shooter.waitJson([](const json& j) {
            return j.value("type", "") == "fire_ack" && j.value("seq", -1) == 11;
        });
        REQUIRE(ack);
        CHECK(ack->value("ok", 0) == 1);
        CHECK(ack->value("why", "") == "");
        CHECK(metric(server.port(), "feint_stale_inputs_total{type=\"cmd\"}") == 2.0);
        CHECK(metric(server.port(), "feint_stale_inputs_total{type=\"cam\"}") == 1.0);
        CHECK_FALSE(pilot.waitType("error", 0.2));
        CHECK(server.stop() == 0);
    }
    std::ifstream in(recording);
    REQUIRE(in);
    std::vector<std::string> commands;
    std::string line;
    while (std::getline(in, line)) {
        const json j = json::parse(line);
        if (j.contains("message") && j["message"].value("type", "") == "cmd") {
            commands.push_back(j["message"]["command"].get<std::string>());
        }
    }
    CHECK(commands == std::vector<std::string>{"left", "right"});
}

TEST_CASE("Server: operator requests need the token") {
    ServerProcess server(quiet({"--operator-token", "s3cret"}));
    TestClient intruder(server.wsUrl());
    intruder.send({{"type", "hello"},
                   {"v", 1},
                   {"role", "operator"},
                   {"room", "quiet_field"},
                   {"token", "guess"}});
    CHECK(errorWith(intruder, "forbidden"));
    TestClient spectator(server.wsUrl());
    joined(spectator, "spectator");
    spectator.send({{"type", "op_fill"}, {"token", "guess"}, {"room", "quiet_field"}, {"n", 8}});
    CHECK(errorWith(spectator, "forbidden"));

    TestClient op(server.wsUrl());
    op.send({{"type", "hello"},
             {"v", 1},
             {"role", "operator"},
             {"room", "quiet_field"},
             {"token", "s3cret"}});
    REQUIRE(op.waitType("welcome"));
    op.send({{"type", "op_fill"}, {"token", "s3cret"}, {"room", "quiet_field"}, {"n", 8}});
    const auto ok = op.waitType("op_ok");
    REQUIRE(ok);
    CHECK((*ok)["a"].size() == 4);
}

TEST_CASE("Server: a flood closes the flooder only") {
    ServerProcess server(quiet({"--max-inputs-per-s", "20", "--input-burst", "20"}));
    TestClient flooder(server.wsUrl());
    TestClient polite(server.wsUrl());
    joined(flooder, "shooter");
    joined(polite, "spectator");
    for (int i = 0; i < 400; ++i) {
        flooder.send({{"type", "ping"}, {"id", i}, {"ct", 1}});
    }
    CHECK(errorWith(flooder, "rate_limited"));
    const auto code = flooder.waitClosed();
    REQUIRE(code);
    CHECK(*code == 1008);
    polite.send({{"type", "ping"}, {"id", 1}, {"ct", 1}});
    CHECK(polite.waitType("pong"));
    CHECK_FALSE(polite.waitType("error", 0.3));
    CHECK(metric(server.port(), "feint_errors_total{kind=\"flood_closed\"}") >= 1.0);
    CHECK(metric(server.port(), "feint_faults_total{kind=\"flood_closed\"}") == 1.0);
    // Closed by the server, so not an abrupt disconnect; pings are well formed.
    CHECK(metricWhen(server.port(), kClients, [](double v) { return v <= 1.0; }) == 1.0);
    CHECK(metric(server.port(), kAbrupt) == 0.0);
    CHECK(metric(server.port(), kMalformed) == 0.0);
}

TEST_CASE("Server: browsers from a foreign Origin and clients over the cap are refused") {
    ServerProcess server(quiet({"--max-clients", "2"}));
    TestClient foreign(server.wsUrl(), "http://evil.example.com");
    CHECK(foreign.failed());
    CHECK(foreign.httpStatus() == 403);
    TestClient own(server.wsUrl(), "http://127.0.0.1:" + std::to_string(server.port()));
    CHECK(own.open());
    TestClient second(server.wsUrl());
    CHECK(second.open());
    TestClient third(server.wsUrl());
    CHECK(third.failed());
    CHECK(third.httpStatus() == 503);
}

TEST_CASE("Server: SIGTERM closes clients with 1001, writes the summary, exits 0 within 2 s") {
    const std::string summary = scratch("server-test-summary.json");
    std::remove(summary.c_str());
    ServerProcess server(quiet({"--summary", summary}));
    TestClient a(server.wsUrl());
    TestClient b(server.wsUrl());
    joined(a, "spectator");
    joined(b, "shooter");
    // A rocket in the air, away from the crowd: it is still flying when the server stops.
    b.send({{"type", "cam"}, {"seq", 1}, {"p", {0, 1700, -90000}}, {"yaw", 31416}, {"pitch", 0}});
    b.send({{"type", "fire"}, {"seq", 2}, {"p", {0, 1700, -90000}}, {"yaw", 31416}, {"pitch", 0}});
    REQUIRE(b.waitJson(
        [](const json& j) { return j.value("type", "") == "fire_ack" && j.value("ok", 0) == 1; }));
    double took = 0.0;
    CHECK(server.stop(&took) == 0);
    CHECK(took < 2.0);
    CHECK(a.waitClosed() == 1001);
    CHECK(b.waitClosed() == 1001);
    std::ifstream in(summary);
    REQUIRE(in);
    const json s = json::parse(in);
    CHECK(s["rooms"][0]["name"] == "quiet_field");
    CHECK(s["rooms"][0]["ticks"].get<int>() > 0);
    // The ledger: every accepted rocket ended once or is still in flight at exit.
    const json& room = s["rooms"][0];
    CHECK(room["fire_accepted"] == 1);
    CHECK(room["player_rockets_in_flight"] == 1);
    CHECK(room["player_rockets_ended"].empty());
    CHECK(room["rockets_launched"] == 1);
    CHECK(room["rockets_in_flight"] == 1);
}

TEST_CASE(
    "Server: SIGTERM with clients that never answer the close cuts them after a second "
    "and exits 0") {
    const std::string summary = scratch("server-test-summary-silent.json");
    std::remove(summary.c_str());
    ServerProcess server(quiet({"--summary", summary}));
    // Joined spectators that read nothing more, so they can neither hear the 1001 nor answer
    // it: the server gives up on them together after a second and cuts them all at once.
    std::vector<std::unique_ptr<feint::test::SlowReader>> silent;
    for (int i = 0; i < 12; ++i) {
        silent.push_back(std::make_unique<feint::test::SlowReader>(server.port()));
        REQUIRE(silent.back()->open());
        silent.back()->sendText(hello("spectator", "quiet_field").dump());
    }
    TestClient polite(server.wsUrl());
    joined(polite, "spectator");
    REQUIRE(metricWhen(server.port(), kClients, [](double v) { return v >= 13.0; }) >= 13.0);
    double took = 0.0;
    CHECK(server.stop(&took) == 0);
    CHECK(took < 2.5);
    CHECK(polite.waitClosed() == 1001);
    std::ifstream in(summary);
    CHECK(in);
}

TEST_CASE("Server: --record then --replay re-simulates to the same world hash") {
    const std::string recording = scratch("server-test-recording.jsonl");
    std::remove(recording.c_str());
    {
        ServerProcess server(quiet({"--record", recording, "--seed", "7"}));
        TestClient shooter(server.wsUrl());
        TestClient pilot(server.wsUrl());
        joined(shooter, "shooter");
        joined(pilot, "pilot");
        pilot.send({{"type", "cmd"}, {"seq", 1}, {"c", "left"}, {"vy", 5000}});  // 0.5 rad
        CHECK_FALSE(pilot.waitType("error", 0.5));
        shooter.send(
            {{"type", "cam"}, {"seq", 1}, {"p", {0, 1200, -12000}}, {"yaw", 0}, {"pitch", 0}});
        shooter.send(
            {{"type", "fire"}, {"seq", 2}, {"p", {0, 1200, -12000}}, {"yaw", 0}, {"pitch", 0}});
        REQUIRE(shooter.waitJson(
            [](const json& j) { return j.value("type", "") == "events" && j.contains("end"); }));
        CHECK(server.stop() == 0);
    }
    const std::string replay = scratch("server-test-replay.json");
    std::remove(replay.c_str());  // a summary left by an earlier run must not pass for this one
    const std::string motion_log = scratch("server-test-replay.motion.jsonl");
    std::remove(motion_log.c_str());
    const std::string cmd = std::string(FEINT_BIN_DIR) + "/feint-server --replay " + recording +
                            " --summary " + replay + " --motion-log " + motion_log + " > /dev/null";
    CHECK(std::system(cmd.c_str()) == 0);
    std::ifstream in(replay);
    REQUIRE(in);
    const json r = json::parse(in);
    CHECK(r["match"] == true);
    REQUIRE(r["rooms"].size() == 1);
    CHECK(r["rooms"][0]["ticks"].get<int>() > 0);

    // What the replay's avatars played, measured by feint-motion quality.
    const std::string quality = scratch("server-test-replay.quality.json");
    std::remove(quality.c_str());
    const std::string measure = std::string(FEINT_BIN_DIR) + "/feint-motion quality --graph " +
                                "thesis --json --log " + motion_log + " > " + quality;
    REQUIRE(std::system(measure.c_str()) == 0);
    std::ifstream q_in(quality);
    const json q = json::parse(q_in);
    REQUIRE(q["logs"].size() == 1);
    const json& played = q["logs"][0];
    CHECK(played["run"] == r["rooms"][0]["room"]);
    CHECK(played["avatars"].get<int>() >= 2);
    // Every avatar played every frame of the run (30 a second, the room ticks at 60).
    CHECK(played["frames"].get<int>() >=
          played["avatars"].get<int>() * (r["rooms"][0]["ticks"].get<int>() / 2 - 30));
    CHECK(played["max_knee_hyperextension_deg"].get<double>() <= 5.0);
}

TEST_CASE("Server: --record with two rooms busy at once writes whole lines that --replay repeats") {
    const std::string recording = scratch("server-test-recording-two-rooms.jsonl");
    std::remove(recording.c_str());
    const std::vector<std::string> rooms{"quiet_field", "open_field_dodge"};
    {
        ServerProcess server({"--scenario", rooms[0], "--scenario", rooms[1], "--planner-threads",
                              "1", "--record", recording, "--seed", "11", "--max-inputs-per-s",
                              "1000", "--input-burst", "1000"});
        std::vector<std::unique_ptr<TestClient>> pilots;
        for (const std::string& room : rooms) {
            pilots.push_back(std::make_unique<TestClient>(server.wsUrl()));
            pilots.back()->send(hello("pilot", room));
            REQUIRE(pilots.back()->waitType("keyframe"));
        }
        // Both rooms' tick threads record inputs in the same moments: interleaved sends.
        const char* commands[] = {"forward", "left", "back", "right", "none"};
        for (int seq = 1; seq <= 300; ++seq) {
            for (auto& pilot : pilots) {
                pilot->send({{"type", "cmd"}, {"seq", seq}, {"c", commands[seq % 5]}, {"vy", 0}});
            }
        }
        // A pose subscription after the last command: its first frame comes from a tick that
        // has applied every command before it.
        for (auto& pilot : pilots) {
            pilot->send({{"type", "sub_pose"}, {"hz", 30}});
            REQUIRE(pilot->waitBinary());
        }
        CHECK(server.stop() == 0);
    }
    std::ifstream in(recording);
    REQUIRE(in);
    std::map<std::string, int> inputs;
    std::map<std::string, std::int64_t> last_tick;
    int headers = 0;
    int ends = 0;
    std::string line;
    while (std::getline(in, line)) {
        const json j = json::parse(line, nullptr, false);
        INFO(line);
        REQUIRE(j.is_object());
        if (j.contains("format")) {
            ++headers;
        } else if (j.contains("end")) {
            ++ends;
        } else {
            const std::string room = j["room"].get<std::string>();
            ++inputs[room];
            // Each room's lines in the order its tick applied them.
            CHECK(j["tick"].get<std::int64_t>() >= last_tick[room]);
            last_tick[room] = j["tick"].get<std::int64_t>();
        }
    }
    CHECK(headers == 2);
    CHECK(ends == 2);
    for (const std::string& room : rooms) {
        INFO(room);
        // The join, the 300 commands and the subscription.
        CHECK(inputs[room] == 302);
    }
    const std::string replay = scratch("server-test-replay-two-rooms.json");
    std::remove(replay.c_str());  // a summary left by an earlier run must not pass for this one
    const std::string cmd = std::string(FEINT_BIN_DIR) + "/feint-server --replay " + recording +
                            " --summary " + replay + " > /dev/null";
    CHECK(std::system(cmd.c_str()) == 0);
    std::ifstream replayed(replay);
    REQUIRE(replayed);
    const json r = json::parse(replayed);
    CHECK(r["match"] == true);
    REQUIRE(r["rooms"].size() == 2);
    for (const json& room : r["rooms"]) {
        INFO(room.dump());
        CHECK(room["match"] == true);
        CHECK(room["inputs"].get<int>() == inputs[room["room"].get<std::string>()]);
    }
}

TEST_CASE("Server: a client that stops reading is skipped, then closed, and others carry on") {
    // The kernel's send buffer is bounded too (16 KiB, doubled by the kernel): else the
    // loopback's autotuned buffer takes megabytes before the backlog grows at all.
    ServerProcess server(quiet({"--operator-token", "t", "--send-backlog-bytes", "32768",
                                "--slow-close-s", "1", "--socket-send-buffer-bytes", "16384"}));
    TestClient op(server.wsUrl());
    op.send({{"type", "hello"},
             {"v", 1},
             {"role", "operator"},
             {"room", "quiet_field"},
             {"token", "t"}});
    REQUIRE(op.waitType("welcome"));
    op.send({{"type", "op_fill"}, {"token", "t"}, {"room", "quiet_field"}, {"n", 200}});
    REQUIRE(op.waitType("op_ok"));
    TestClient polite(server.wsUrl());
    joined(polite, "spectator");
    polite.send({{"type", "sub_pose"}, {"hz", 5}});

    feint::test::SlowReader slow(server.port());
    REQUIRE(slow.open());
    slow.sendText(hello("spectator", "quiet_field").dump());
    slow.sendText(json({{"type", "sub_pose"}, {"hz", 30}}).dump());
    // Wait (bounded: 60 s) for the server to give up on it: poses for 204 avatars at 30 Hz
    // are about 15 KB a snapshot, so the backlog passes 32 KiB within a few snapshots even
    // when the ticks are slow (a busy machine, a sanitizer build).
    bool closed = false;
    for (int i = 0; i < 600 && !closed; ++i) {
        closed = metric(server.port(), "feint_slow_client_total{action=\"closed\"}") >= 1.0;
        if (!closed) {
            polite.waitFor([] { return false; }, 0.1);  // a bounded wait between two polls
        }
    }
    CHECK(closed);
    CHECK(metric(server.port(), "feint_slow_client_total{action=\"skipped\"}") >= 1.0);
    CHECK(metric(server.port(), "feint_faults_total{kind=\"slow_client_closed\"}") == 1.0);
    // Its session is gone, cut by the server: no abrupt disconnect of the client's.
    CHECK(metricWhen(server.port(), kClients, [](double v) { return v <= 2.0; }) == 2.0);
    CHECK(metric(server.port(), kAbrupt) == 0.0);
    polite.send({{"type", "ping"}, {"id", 9}, {"ct", 1}});
    CHECK(polite.waitJson(
        [](const json& j) { return j.value("type", "") == "pong" && j["id"] == 9; }));
    CHECK(polite.waitBinary());
    CHECK(polite.open());
    CHECK_FALSE(polite.waitType("error", 0.2));
}

TEST_CASE("Server: a client gone mid-frame is an abrupt disconnect, a closing one is not") {
    ServerProcess server(quiet());
    {
        TestClient clean(server.wsUrl());
        joined(clean, "spectator");
    }  // closes with 1000
    {
        feint::test::SlowReader gone(server.port());
        REQUIRE(gone.open());
        gone.sendText(hello("spectator", "quiet_field").dump());
        // A masked text frame announcing 256 bytes, of which 4 come.
        gone.sendRaw(std::string("\x81\xfe\x01\x00\x12\x34\x56\x78\x69\x16\x22\x08", 12));
    }  // the socket closes, no close frame
    CHECK(metricWhen(server.port(), kClients, [](double v) { return v == 0.0; }) == 0.0);
    CHECK(metricWhen(server.port(), kAbrupt, [](double v) { return v >= 1.0; }) == 1.0);
    CHECK(metric(server.port(), "\nfeint_connections_opened_total") == 2.0);
    CHECK(metric(server.port(), kMalformed) == 0.0);
}

TEST_CASE(
    "Server: no avatar of the default room is inside another for a minute, and a spectator is "
    "streamed all along") {
    // The shipped default room (its avatars see each other) at a fixed node budget: the same
    // run on any machine, however fast it ticks.
    json room;
    {
        std::ifstream in(std::string(FEINT_SCENARIOS_DIR) + "/rooms/arena_crowd.json");
        REQUIRE(in);
        room = json::parse(in);
    }
    REQUIRE(room["planner"]["avoid_avatars"] == true);
    const std::string path = scratch("server-test-avoiding-room.json");
    {
        std::ofstream out(path);
        out << room.dump();
    }
    const std::string name = room["name"].get<std::string>();
    ServerProcess server({"--scenario", path, "--budget-nodes", "40", "--planner-threads", "1"});
    TestClient spectator(server.wsUrl());
    spectator.send(hello("spectator", name));
    REQUIRE(spectator.waitType("welcome"));
    REQUIRE(spectator.waitType("keyframe"));
    const std::string ticks = "feint_ticks_total{room=\"" + name + "\"}";
    const std::string overlaps = "feint_avatar_overlap_ticks_total{room=\"" + name + "\"}";
    // A minute at 60 Hz; a sanitizer build may tick slower, so wait on the count, not a time.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(600);
    double ticked = metric(server.port(), ticks);
    std::size_t segments = 0;
    std::size_t read = 0;  // the spectator's frames looked at so far
    while (ticked < 3600.0 && std::chrono::steady_clock::now() < deadline) {
        // The spectator reads its stream meanwhile: events with new segments.
        if (spectator.waitJson(
                [&](const json& j) {
                    return j.value("type", "") == "events" && j.contains("seg") &&
                           !j["seg"].empty();
                },
                10.0, &read)) {
            ++segments;
        }
        ticked = metric(server.port(), ticks);
    }
    REQUIRE(ticked >= 3600.0);
    CHECK(metric(server.port(), overlaps) == 0.0);
    CHECK(segments > 10);
    CHECK(server.stop() == 0);
    std::remove(path.c_str());
}

namespace {

// A pilot walks its avatar straight at another avatar of the room, standing 3 m away, for 20 s
// of ticks: the avatar-ticks with a part inside another, read off /metrics.
double pilotWalksIntoNeighbour(bool avoid) {
    json room;
    {
        std::ifstream in(std::string(FEINT_SCENARIOS_DIR) + "/rooms/quiet_field.json");
        REQUIRE(in);
        room = json::parse(in);
    }
    room["name"] = "two_in_a_field";
    room["avatars"]["count"] = 3;
    room["avatars"]["spacing_m"] = 3.0;  // at (0, 0), (-3, -3) and (-3, 0)
    room["planner"]["avoid_avatars"] = avoid;
    const std::string path = scratch(std::string("server-test-pilot-") + (avoid ? "on" : "off"));
    {
        std::ofstream out(path);
        out << room.dump();
    }
    ServerProcess server({"--scenario", path, "--budget-nodes", "40", "--planner-threads", "1"});
    TestClient pilot(server.wsUrl());
    pilot.send(
        {{"type", "hello"}, {"v", 1}, {"role", "pilot"}, {"room", "two_in_a_field"}, {"a", 0}});
    const auto welcome = pilot.waitType("welcome");
    REQUIRE(welcome);
    REQUIRE((*welcome)["a"] == 0);
    REQUIRE(pilot.waitType("keyframe"));
    // Right of the scene's forward (+z): along -x, at the third avatar 3 m away.
    pilot.send({{"type", "cmd"}, {"seq", 1}, {"c", "right"}, {"vy", 0}});
    CHECK_FALSE(pilot.waitType("error", 0.5));
    const std::string ticks = "feint_ticks_total{room=\"two_in_a_field\"}";
    const std::string overlaps = "feint_avatar_overlap_ticks_total{room=\"two_in_a_field\"}";
    // 20 s at 60 Hz; a sanitizer build may tick slower, so wait on the count, not a time.
    const double start = metric(server.port(), ticks);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
    double ticked = start;
    while (ticked < start + 1200.0 && std::chrono::steady_clock::now() < deadline) {
        ticked = metricWhen(server.port(), ticks, [&](double v) { return v >= start + 1200.0; });
    }
    REQUIRE(ticked >= start + 1200.0);
    const double inside = metric(server.port(), overlaps);
    CHECK(server.stop() == 0);
    std::remove(path.c_str());
    return inside;
}

}  // namespace

TEST_CASE("Server: a pilot who walks into another avatar is turned aside, not let through") {
    const double blind = pilotWalksIntoNeighbour(false);
    const double seeing = pilotWalksIntoNeighbour(true);
    INFO("avatar-ticks inside the other: " << blind << " blind, " << seeing << " seeing");
    CHECK(blind > 0.0);  // without avoidance the pilot walks through
    CHECK(seeing == 0.0);
}
