#pragma once

// A stand-in for the Agones SDK sidecar's REST gateway (the contract of Agones 1.38), for tests:
// it serves the calls the server makes (POST /ready, /health, /shutdown with a JSON object body;
// POST /alpha/player/connect and /alpha/player/disconnect with {"playerID": string}; PUT
// /metadata/label with {"key": string, "value": string}), answers anything else 404 and a bad
// body 400, and records every call with the time it arrived. It can answer the first few
// /ready calls 503, like a sidecar that is up but not yet serving.

#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace feint::test {

class FakeAgonesSdk {
  public:
    using Clock = std::chrono::steady_clock;

    /// One request as the fake saw it, and what it answered.
    struct Call {
        Clock::time_point at;
        std::string method;
        std::string path;
        std::string body;
        int status = 0;
    };

    /// Listens on 127.0.0.1:port (0: any free port); answers the first refuse_ready /ready
    /// calls with 503.
    explicit FakeAgonesSdk(int port = 0, int refuse_ready = 0) : m_refuse_ready(refuse_ready) {
        m_fd = socket(AF_INET, SOCK_STREAM, 0);
        const int one = 1;
        setsockopt(m_fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_port = htons(static_cast<std::uint16_t>(port));
        addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        if (bind(m_fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
            listen(m_fd, 64) != 0) {
            close(m_fd);
            throw std::runtime_error("fake Agones SDK: cannot listen on port " +
                                     std::to_string(port));
        }
        socklen_t len = sizeof addr;
        getsockname(m_fd, reinterpret_cast<sockaddr*>(&addr), &len);
        m_port = ntohs(addr.sin_port);
        if (pipe(m_stop) != 0) {
            close(m_fd);
            throw std::runtime_error("fake Agones SDK: pipe failed");
        }
        m_thread = std::thread([this] { serve(); });
    }

    ~FakeAgonesSdk() {
        const char c = 'x';
        (void)!write(m_stop[1], &c, 1);
        m_thread.join();
        close(m_fd);
        close(m_stop[0]);
        close(m_stop[1]);
    }
    FakeAgonesSdk(const FakeAgonesSdk&) = delete;
    FakeAgonesSdk& operator=(const FakeAgonesSdk&) = delete;

    int port() const { return m_port; }

    /// A copy of every call so far, in arrival order.
    std::vector<Call> calls() {
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_calls;
    }

    /// Waits until pred(calls) holds or timeout_s passes; returns whether it held.
    bool waitFor(const std::function<bool(const std::vector<Call>&)>& pred, double timeout_s) {
        std::unique_lock<std::mutex> lock(m_mutex);
        return m_cv.wait_for(lock, std::chrono::duration<double>(timeout_s),
                             [&] { return pred(m_calls); });
    }

    /// How many calls of this path have arrived so far.
    static std::size_t count(const std::vector<Call>& calls, const std::string& path) {
        std::size_t n = 0;
        for (const Call& c : calls) {
            n += c.path == path ? 1 : 0;
        }
        return n;
    }

  private:
    void serve() {
        for (;;) {
            pollfd fds[2] = {{m_fd, POLLIN, 0}, {m_stop[0], POLLIN, 0}};
            if (poll(fds, 2, -1) < 0 || (fds[1].revents & POLLIN) != 0) {
                return;
            }
            const int c = accept(m_fd, nullptr, nullptr);
            if (c >= 0) {
                handle(c);
                close(c);
            }
        }
    }

    void handle(int fd) {
        timeval tv{5, 0};
        setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
        std::string raw;
        char buf[4096];
        std::size_t head_end = std::string::npos;
        std::size_t want = 0;
        for (;;) {
            if (head_end == std::string::npos) {
                head_end = raw.find("\r\n\r\n");
                if (head_end != std::string::npos) {
                    want = head_end + 4 + contentLength(raw.substr(0, head_end));
                }
            }
            if (head_end != std::string::npos && raw.size() >= want) {
                break;
            }
            const ssize_t n = recv(fd, buf, sizeof buf, 0);
            if (n <= 0) {
                return;  // a half request is not a call
            }
            raw.append(buf, static_cast<std::size_t>(n));
        }
        Call call;
        call.at = Clock::now();
        const std::size_t sp1 = raw.find(' ');
        const std::size_t sp2 = raw.find(' ', sp1 + 1);
        call.method = raw.substr(0, sp1);
        call.path = raw.substr(sp1 + 1, sp2 - sp1 - 1);
        call.body = raw.substr(head_end + 4, want - head_end - 4);
        std::string reply = "{}";
        call.status = answer(call, reply);
        const std::string response = "HTTP/1.1 " + std::to_string(call.status) +
                                     " X\r\nContent-Type: application/json\r\nContent-Length: " +
                                     std::to_string(reply.size()) +
                                     "\r\nConnection: close\r\n\r\n" + reply;
        // Recorded before it is answered: a client that has its answer may be gone, and its
        // test reading calls(), before this thread would get to it otherwise.
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_calls.push_back(call);
        }
        m_cv.notify_all();
        (void)!send(fd, response.data(), response.size(), MSG_NOSIGNAL);
    }

    static std::size_t contentLength(const std::string& head) {
        std::string lower;
        for (const char ch : head) {
            lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        }
        const std::size_t at = lower.find("\r\ncontent-length:");
        return at == std::string::npos ? 0 : std::strtoul(lower.c_str() + at + 17, nullptr, 10);
    }

    // The documented REST routes and their bodies; the status to answer.
    int answer(const Call& call, std::string& reply) {
        const nlohmann::json body = nlohmann::json::parse(call.body, nullptr, false);
        if (body.is_discarded() || !body.is_object()) {
            return 400;
        }
        const bool lifecycle =
            call.path == "/ready" || call.path == "/health" || call.path == "/shutdown";
        if (call.method == "POST" && lifecycle) {
            if (call.path == "/ready" && m_refuse_ready > 0) {
                --m_refuse_ready;
                return 503;
            }
            return 200;
        }
        if (call.method == "POST" &&
            (call.path == "/alpha/player/connect" || call.path == "/alpha/player/disconnect")) {
            if (!body.contains("playerID") || !body["playerID"].is_string()) {
                return 400;
            }
            reply = "{\"bool\":true}";
            return 200;
        }
        if (call.method == "PUT" && call.path == "/metadata/label") {
            if (!body.contains("key") || !body["key"].is_string() || !body.contains("value") ||
                !body["value"].is_string()) {
                return 400;
            }
            return 200;
        }
        return 404;
    }

    int m_fd = -1;
    int m_stop[2] = {-1, -1};
    int m_port = 0;
    int m_refuse_ready = 0;
    std::mutex m_mutex;
    std::condition_variable m_cv;
    std::vector<Call> m_calls;
    std::thread m_thread;
};

}  // namespace feint::test
