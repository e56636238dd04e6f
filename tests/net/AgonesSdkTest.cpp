// The Agones SDK client (net/AgonesSdk) against a fake SDK server that implements the REST
// contract of Agones 1.38 and records the calls: in process, and through the real feint-server
// binary started with AGONES_SDK_HTTP_PORT.
#include "TestPaths.h"

#include "FakeAgonesSdk.h"
#include "TestClient.h"
#include "net/AgonesSdk.h"

#include <catch2/catch.hpp>

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <map>

using feint::net::AgonesSdk;
using feint::net::AgonesSettings;
using feint::test::FakeAgonesSdk;
using Calls = std::vector<FakeAgonesSdk::Call>;

namespace {

/// The real feint-server with extra environment variables; collects its stdout lines.
class ServerRun {
  public:
    ServerRun(const std::map<std::string, std::string>& env, std::vector<std::string> args) {
        int out[2];
        REQUIRE(pipe(out) == 0);
        m_pid = fork();
        if (m_pid == 0) {
            dup2(out[1], STDOUT_FILENO);
            close(out[0]);
            close(out[1]);
            for (const auto& [k, v] : env) {
                setenv(k.c_str(), v.c_str(), 1);
            }
            std::vector<std::string> full{std::string(FEINT_BIN_DIR) + "/feint-server",
                                          "--port",
                                          "0",
                                          "--scenario",
                                          "quiet_field",
                                          "--planner-threads",
                                          "1"};
            full.insert(full.end(), args.begin(), args.end());
            std::vector<char*> argv;
            for (std::string& a : full) {
                argv.push_back(a.data());
            }
            argv.push_back(nullptr);
            execv(argv[0], argv.data());
            _exit(127);
        }
        close(out[1]);
        m_fd = out[0];
        m_reader = std::thread([this] { read(); });
    }

    ~ServerRun() {
        stop();
        m_reader.join();
        close(m_fd);
    }
    ServerRun(const ServerRun&) = delete;
    ServerRun& operator=(const ServerRun&) = delete;

    /// Waits for a stdout line containing text; returns whether one came within timeout_s.
    bool waitLine(const std::string& text, double timeout_s) {
        std::unique_lock<std::mutex> lock(m_mutex);
        return m_cv.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
            return std::any_of(m_lines.begin(), m_lines.end(), [&](const std::string& l) {
                return l.find(text) != std::string::npos;
            });
        });
    }

    /// Waits for the URL line; the server's port, or 0 when none came within timeout_s.
    int port(double timeout_s) {
        const std::string marker = "at http://127.0.0.1:";
        if (!waitLine(marker, timeout_s)) {
            return 0;
        }
        std::lock_guard<std::mutex> lock(m_mutex);
        for (const std::string& l : m_lines) {
            const std::size_t at = l.find(marker);
            if (at != std::string::npos) {
                return std::atoi(l.c_str() + at + marker.size());
            }
        }
        return 0;
    }

    /// Waits for the process to end on its own (up to timeout_s); its exit code, -1 if killed.
    int waitExit(double timeout_s) {
        {
            std::unique_lock<std::mutex> lock(m_mutex);
            if (!m_cv.wait_for(lock, std::chrono::duration<double>(timeout_s),
                               [&] { return m_eof; })) {
                kill(m_pid, SIGKILL);
            }
        }
        return reap();
    }

    /// SIGTERM, then the exit code (-1 if it had to be killed after 15 s).
    int stop() {
        if (m_pid > 0) {
            kill(m_pid, SIGTERM);
        }
        return waitExit(15.0);
    }

  private:
    void read() {
        std::string partial;
        char buf[1024];
        for (;;) {
            const ssize_t n = ::read(m_fd, buf, sizeof buf);
            if (n <= 0) {
                break;
            }
            partial.append(buf, static_cast<std::size_t>(n));
            std::size_t nl;
            while ((nl = partial.find('\n')) != std::string::npos) {
                std::lock_guard<std::mutex> lock(m_mutex);
                m_lines.push_back(partial.substr(0, nl));
                partial.erase(0, nl + 1);
                m_cv.notify_all();
            }
        }
        std::lock_guard<std::mutex> lock(m_mutex);
        m_eof = true;
        m_cv.notify_all();
    }

    int reap() {
        if (m_pid <= 0) {
            return m_status;
        }
        int status = 0;
        waitpid(m_pid, &status, 0);
        m_pid = -1;
        m_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        return m_status;
    }

    pid_t m_pid = -1;
    int m_fd = -1;
    int m_status = -1;
    std::thread m_reader;
    std::mutex m_mutex;
    std::condition_variable m_cv;
    std::vector<std::string> m_lines;
    bool m_eof = false;
};

/// Index of the first call of this path (calls.size() if none).
std::size_t firstOf(const Calls& calls, const std::string& path) {
    for (std::size_t i = 0; i < calls.size(); ++i) {
        if (calls[i].path == path) {
            return i;
        }
    }
    return calls.size();
}

/// Seconds between consecutive calls of a path.
std::vector<double> gaps(const Calls& calls, const std::string& path) {
    std::vector<double> out;
    const FakeAgonesSdk::Call* last = nullptr;
    for (const auto& c : calls) {
        if (c.path != path) {
            continue;
        }
        if (last != nullptr) {
            out.push_back(std::chrono::duration<double>(c.at - last->at).count());
        }
        last = &c;
    }
    return out;
}

/// A port nothing listens on right now (bound, read, released).
int freePort() {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
    socklen_t len = sizeof addr;
    getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
    close(fd);
    return ntohs(addr.sin_port);
}

void requireEveryCallAccepted(const Calls& calls) {
    for (const auto& c : calls) {
        INFO(c.method << " " << c.path << " " << c.body);
        CHECK(c.status == 200);
    }
}

}  // namespace

TEST_CASE("AgonesSdk::fromEnvironment: none without the variable, bad values name it") {
    unsetenv("AGONES_SDK_HTTP_PORT");
    CHECK(AgonesSdk::fromEnvironment() == nullptr);

    setenv("AGONES_SDK_HTTP_PORT", "nine", 1);
    CHECK_THROWS_WITH(AgonesSdk::fromEnvironment(), Catch::Contains("AGONES_SDK_HTTP_PORT='nine'"));
    setenv("AGONES_SDK_HTTP_PORT", "70000", 1);
    CHECK_THROWS_WITH(AgonesSdk::fromEnvironment(), Catch::Contains("1-65535"));

    setenv("AGONES_SDK_HTTP_PORT", "9358", 1);
    setenv("FEINT_AGONES_HEALTH_PERIOD_S", "0", 1);
    CHECK_THROWS_WITH(AgonesSdk::fromEnvironment(),
                      Catch::Contains("FEINT_AGONES_HEALTH_PERIOD_S='0'"));
    setenv("FEINT_AGONES_HEALTH_PERIOD_S", "0.5", 1);
    setenv("FEINT_AGONES_SHUTDOWN_AT_END", "maybe", 1);
    CHECK_THROWS_WITH(AgonesSdk::fromEnvironment(),
                      Catch::Contains("FEINT_AGONES_SHUTDOWN_AT_END='maybe'"));
    setenv("FEINT_AGONES_SHUTDOWN_AT_END", "0", 1);
    {
        const std::unique_ptr<AgonesSdk> sdk = AgonesSdk::fromEnvironment();
        REQUIRE(sdk != nullptr);
        CHECK(sdk->settings().sdk_http_port == 9358);
        CHECK(sdk->settings().health_period_s == Approx(0.5));
        CHECK_FALSE(sdk->settings().shutdown_at_end);
        // Never started: destroyed without a call to the (absent) sidecar.
    }
    unsetenv("AGONES_SDK_HTTP_PORT");
    unsetenv("FEINT_AGONES_HEALTH_PERIOD_S");
    unsetenv("FEINT_AGONES_SHUTDOWN_AT_END");
}

TEST_CASE("AgonesSdk: ready is retried with a doubling backoff and players wait behind it") {
    FakeAgonesSdk fake(0, 3);  // the first three /ready are answered 503
    AgonesSettings s;
    s.sdk_http_port = static_cast<std::uint16_t>(fake.port());
    s.health_period_s = 10.0;  // one ping at start, then none during the test
    s.retry_initial_s = 0.1;
    s.retry_max_s = 0.4;
    {
        AgonesSdk sdk(s);
        sdk.start();
        sdk.playerConnected(7);  // queued before ready is accepted
        sdk.playerDisconnected(7);
        sdk.shutdown();
        sdk.playerConnected(8);  // after shutdown: never sent
    }                            // the destructor drains the queue
    const Calls calls = fake.calls();
    REQUIRE(FakeAgonesSdk::count(calls, "/ready") == 4);
    const std::vector<double> g = gaps(calls, "/ready");
    REQUIRE(g.size() == 3);
    // 0.1 s, 0.2 s, then capped at 0.4 s (lower bounds: a timer never fires early).
    CHECK(g[0] >= 0.09);
    CHECK(g[1] >= 0.19);
    CHECK(g[2] >= 0.39);
    CHECK(g[1] > g[0]);
    std::vector<std::string> after_ready;
    for (std::size_t i = 0; i < calls.size(); ++i) {
        if (calls[i].path != "/health" && calls[i].path != "/ready") {
            after_ready.push_back(calls[i].method + " " + calls[i].path + " " + calls[i].body);
            CHECK(i > firstOf(calls, "/ready") + 3);
        }
    }
    // Connect, disconnect (the player count is back at the label's 0: no label call), shutdown.
    CHECK(after_ready ==
          std::vector<std::string>{"POST /alpha/player/connect {\"playerID\":\"7\"}",
                                   "POST /alpha/player/disconnect {\"playerID\":\"7\"}",
                                   "POST /shutdown {}"});
    CHECK(calls.back().path == "/shutdown");
}

TEST_CASE("feint-server with AGONES_SDK_HTTP_PORT: ready, players, health on period, shutdown") {
    FakeAgonesSdk fake;
    const double period_s = 0.2;
    ServerRun server({{"AGONES_SDK_HTTP_PORT", std::to_string(fake.port())},
                      {"FEINT_AGONES_HEALTH_PERIOD_S", "0.2"}},
                     {});
    const int port = server.port(60.0);
    REQUIRE(port > 0);
    REQUIRE(
        fake.waitFor([](const Calls& c) { return FakeAgonesSdk::count(c, "/ready") == 1; }, 10.0));
    {
        feint::test::TestClient client("ws://127.0.0.1:" + std::to_string(port) + "/ws");
        REQUIRE(client.open());
        client.send(feint::test::hello("spectator", "quiet_field"));
        REQUIRE(client.waitType("welcome"));
        REQUIRE(fake.waitFor(
            [](const Calls& c) { return FakeAgonesSdk::count(c, "/alpha/player/connect") == 1; },
            10.0));
    }  // the client leaves
    REQUIRE(fake.waitFor(
        [](const Calls& c) {
            return FakeAgonesSdk::count(c, "/alpha/player/disconnect") == 1 &&
                   FakeAgonesSdk::count(c, "/health") >= 6;
        },
        20.0));
    CHECK(server.stop() == 0);  // SIGTERM: the match ends

    const Calls calls = fake.calls();
    requireEveryCallAccepted(calls);
    const std::size_t ready = firstOf(calls, "/ready");
    const std::size_t connect = firstOf(calls, "/alpha/player/connect");
    const std::size_t disconnect = firstOf(calls, "/alpha/player/disconnect");
    CHECK(FakeAgonesSdk::count(calls, "/ready") == 1);
    CHECK(ready < connect);
    CHECK(connect < disconnect);
    CHECK(calls[connect].body == calls[disconnect].body);
    REQUIRE(FakeAgonesSdk::count(calls, "/shutdown") == 1);
    CHECK(calls.back().path == "/shutdown");
    // Health on its period: never bunched, never late by more than a loaded machine's jitter.
    const std::vector<double> g = gaps(calls, "/health");
    REQUIRE(g.size() >= 5);
    for (const double gap : g) {
        CHECK(gap >= 0.9 * period_s);
        CHECK(gap <= period_s + 0.8);
    }
}

TEST_CASE("feint-server: an SDK server that starts late gets ready once it is up") {
    const int sdk_port = freePort();
    ServerRun server({{"AGONES_SDK_HTTP_PORT", std::to_string(sdk_port)},
                      {"FEINT_AGONES_HEALTH_PERIOD_S", "0.2"}},
                     {});
    REQUIRE(server.port(60.0) > 0);
    // The server says it found no SDK server and keeps trying; only then does the fake start,
    // and answers the first /ready 503 as well.
    REQUIRE(server.waitLine("found no SDK server", 20.0));
    FakeAgonesSdk fake(sdk_port, 1);
    REQUIRE(fake.waitFor(
        [](const Calls& c) {
            return std::count_if(c.begin(), c.end(), [](const FakeAgonesSdk::Call& x) {
                       return x.path == "/ready" && x.status == 200;
                   }) == 1;
        },
        20.0));
    CHECK(server.stop() == 0);
    const Calls calls = fake.calls();
    CHECK(FakeAgonesSdk::count(calls, "/ready") == 2);
    REQUIRE_FALSE(calls.empty());
    CHECK(calls.back().path == "/shutdown");
}

TEST_CASE(
    "feint-server: --duration ends the match with shutdown, FEINT_AGONES_SHUTDOWN_AT_END=0 "
    "leaves it to Agones") {
    for (const bool at_end : {true, false}) {
        INFO("shutdown at end: " << at_end);
        FakeAgonesSdk fake;
        ServerRun server({{"AGONES_SDK_HTTP_PORT", std::to_string(fake.port())},
                          {"FEINT_AGONES_SHUTDOWN_AT_END", at_end ? "1" : "0"}},
                         {"--duration", "1"});
        REQUIRE(server.port(60.0) > 0);
        CHECK(server.waitExit(30.0) == 0);
        const Calls calls = fake.calls();
        requireEveryCallAccepted(calls);
        CHECK(FakeAgonesSdk::count(calls, "/ready") == 1);
        CHECK(FakeAgonesSdk::count(calls, "/shutdown") == (at_end ? 1U : 0U));
        if (at_end) {
            CHECK(calls.back().path == "/shutdown");
        }
    }
}
