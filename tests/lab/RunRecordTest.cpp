// Runs the lab writes for the server (feint-lab run --record): the room re-runs the lab's run
// exactly (feint-server --replay checks the world hash at the recorded end), for a scene, random
// rockets, the scripted shooter, the maze, the pilot probe, scene variants and the crossing; a
// wall-clock budget is named and not written.

#include "LabRunFixture.h"

#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

// Runs a shell command; returns its exit status and what it printed (stdout and stderr).
std::pair<int, std::string> run(const std::string& command) {
    std::string out;
    FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) {
        out += buffer.data();
    }
    const int status = ::pclose(pipe);
    return {WEXITSTATUS(status), out};
}

std::string bin(const std::string& name) {
    return std::string("\"") + FEINT_BIN_DIR + "/" + name + "\"";
}

fs::path scratch(const std::string& tag) {
    const fs::path dir =
        fs::temp_directory_path() / ("feint-lab-record-" + std::to_string(::getpid()) + "-" + tag);
    fs::remove_all(dir);
    return dir;
}

}  // namespace

TEST_CASE("Lab: a recorded run replays on the server to the same world hash") {
    const fs::path dir = scratch("replay");
    const auto [status, out] =
        run(bin("feint-lab") + " run \"" + feint::test::experimentFile("scenes") + "\" \"" +
            feint::test::experimentFile("fig6_25d") + "\" --quick --quiet --jobs 2 --out \"" +
            (dir / "out").string() + "\" --record \"" + dir.string() + "\"");
    INFO(out);
    REQUIRE(status == 0);
    // Scene D's crawl (a command held from the spawn) and rockets from 10 m (a seeded launcher).
    for (const std::string room : {"scenes_p3", "fig6_25d_p1"}) {
        INFO(room);
        const fs::path recording = dir / (room + ".recording");
        REQUIRE(fs::exists(dir / (room + ".json")));
        REQUIRE(fs::exists(recording));
        const auto [replayed, report] =
            run(bin("feint-server") + " --port 0 --replay \"" + recording.string() + "\"");
        INFO(report);
        CHECK(replayed == 0);
        CHECK(report.find("\"match\":true") != std::string::npos);
        CHECK(report.find("\"room\":\"" + room + "\"") != std::string::npos);
    }
    // A recording that names another hash is told apart.
    {
        std::ifstream in(dir / "fig6_25d_p1.recording");
        std::string header;
        std::string end;
        std::getline(in, header);
        std::getline(in, end);
        nlohmann::json e = nlohmann::json::parse(end);
        e["world_hash"] = e["world_hash"].get<std::uint64_t>() + 1;
        std::ofstream(dir / "tampered.recording") << header << "\n" << e.dump() << "\n";
    }
    const auto [tampered, report] = run(bin("feint-server") + " --port 0 --replay \"" +
                                        (dir / "tampered.recording").string() + "\"");
    CHECK(tampered != 0);
    CHECK(report.find("\"match\":false") != std::string::npos);
    fs::remove_all(dir);
}

TEST_CASE("Lab: the shooter, the maze's route, the pilot probe and scene variants replay too") {
    // fig6_21's shooter from 10 m at 0.05 ms a frame, fig6_15's maze at 15 ms goal only, the
    // response experiment's pilot probe and a variant of scene C.
    const fs::path dir = scratch("scripts");
    const auto [status, out] =
        run(bin("feint-lab") + " run \"" + feint::test::experimentFile("fig6_21") + "\" \"" +
            feint::test::experimentFile("fig6_15") + "\" \"" +
            feint::test::experimentFile("response") + "\" \"" +
            feint::test::experimentFile("scene_variants") + "\" --quick --quiet --jobs 2 --out \"" +
            (dir / "out").string() + "\" --record \"" + dir.string() + "\"");
    INFO(out);
    REQUIRE(status == 0);
    for (const std::string room :
         {"fig6_21_p9", "fig6_15_p4", "response_p0", "scene_variants_p2"}) {
        INFO(room);
        const auto [replayed, report] = run(bin("feint-server") + " --port 0 --replay \"" +
                                            (dir / (room + ".recording")).string() + "\"");
        INFO(report);
        CHECK(replayed == 0);
        CHECK(report.find("\"match\":true") != std::string::npos);
    }
    fs::remove_all(dir);
}

TEST_CASE("Lab: --record refuses a wall-clock budget, and --watch refuses inputs") {
    const fs::path dir = scratch("refuse");
    fs::create_directories(dir);
    // The same rockets with a wall-clock budget: its runs do not come out the same twice.
    {
        std::ifstream in(feint::test::experimentFile("fig6_25a"));
        nlohmann::json doc = nlohmann::json::parse(in);
        doc["budget"]["mode"] = "wall_clock";
        std::ofstream(dir / "fig6_25a.json") << doc.dump(2);
    }
    const auto [status, out] =
        run(bin("feint-lab") + " run \"" + (dir / "fig6_25a.json").string() + "\" --scenarios \"" +
            FEINT_SCENARIOS_DIR + "\" --quick --jobs 2 --out \"" + (dir / "out").string() +
            "\" --record \"" + dir.string() + "\"");
    INFO(out);
    REQUIRE(status == 0);
    CHECK(out.find("fig6_25a: not recorded: a wall-clock budget") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "fig6_25a_p0.recording"));
    // A server recording with an input cannot be played live (a live room's inputs are its
    // clients'): the line is named.
    fs::create_directories(dir);
    std::ofstream(dir / "inputs.recording")
        << R"({"format":"feint-recording","version":1,"seed":1,"scenario":"quiet_field"})"
        << "\n"
        << R"({"tick":3,"room":"quiet_field","session":1,"kind":0,"message":{}})"
        << "\n"
        << R"({"end":true,"room":"quiet_field","ticks":10,"world_hash":1})"
        << "\n";
    const auto [watched, report] = run(bin("feint-server") + " --port 0 --watch \"" +
                                       (dir / "inputs.recording").string() + "\"");
    CHECK(watched == 1);
    CHECK(report.find("inputs.recording:2: an input") != std::string::npos);
    fs::remove_all(dir);
}

TEST_CASE("Lab: a crossing point, with and without rockets, replays to the same world hash") {
    // The crossing's two groups of 20 (a launcher each under fire), for 30 s: long enough that
    // the blind walkers reach their ends and turn back (CrossingGroups::afterTick), one point
    // without avoidance and one with reservations, and one under fire.
    const fs::path dir = scratch("crossing");
    fs::create_directories(dir);
    const auto shorten = [&](const std::string& name, const nlohmann::json& avoidance) {
        std::ifstream in(feint::test::experimentFile(name));
        nlohmann::json doc = nlohmann::json::parse(in);
        doc["sweep"] = nlohmann::json::array({{{"param", "avoidance"}, {"values", avoidance}}});
        doc["samples"]["quick"]["duration_s"] = 30;
        const fs::path path = dir / (name + ".json");
        std::ofstream(path) << doc.dump(2);
        return path.string();
    };
    const std::string crossing =
        shorten("crossing", nlohmann::json::array({"off", "reservations"}));
    const std::string fire = shorten("crossing_fire", nlohmann::json::array({"off"}));
    const auto [status, out] =
        run(bin("feint-lab") + " run \"" + crossing + "\" \"" + fire + "\" --scenarios \"" +
            FEINT_SCENARIOS_DIR + "\" --quick --quiet --jobs 2 --out \"" + (dir / "out").string() +
            "\" --record \"" + dir.string() + "\"");
    INFO(out);
    REQUIRE(status == 0);
    CHECK(out.find("not recorded") == std::string::npos);
    const auto row = [&](const std::string& name) {
        std::ifstream in(dir / "out" / (name + ".json"));
        return nlohmann::json::parse(in)["rows"][0];
    };
    CHECK(row("crossing")["crossings"].get<std::int64_t>() > 0);
    CHECK(row("crossing_fire")["rockets_launched"].get<std::int64_t>() > 0);
    // The room holds the groups and their launchers, and knocks nobody out.
    {
        std::ifstream in(dir / "crossing_fire_p0.json");
        const nlohmann::json room = nlohmann::json::parse(in);
        CHECK(room["avatars"]["count"] == 0);
        CHECK(room["script"]["crossing"]["size"] == 20);
        CHECK(room["script"]["crossing"]["rockets"]["max_alive"] == 1);
        CHECK(room["game"]["knockouts"] == false);
    }
    for (const std::string room : {"crossing_p0", "crossing_p1", "crossing_fire_p0"}) {
        INFO(room);
        const auto [replayed, report] = run(bin("feint-server") + " --port 0 --replay \"" +
                                            (dir / (room + ".recording")).string() + "\"");
        INFO(report);
        CHECK(replayed == 0);
        CHECK(report.find("\"match\":true") != std::string::npos);
    }
    fs::remove_all(dir);
}
