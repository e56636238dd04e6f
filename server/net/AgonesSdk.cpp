#include "net/AgonesSdk.h"

#include <spdlog/spdlog.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <stdexcept>

namespace feint::net {
namespace {

constexpr const char* kPlayerLabel = "feint-players";
constexpr int kPlayerCallAttempts = 3;
constexpr int kLabelFailuresBeforeGivingUp = 3;

std::string envOr(const char* name, const std::string& fallback) {
    const char* v = std::getenv(name);
    return v != nullptr ? std::string(v) : fallback;
}

bool envFlag(const char* name, bool fallback) {
    const std::string v = envOr(name, "");
    if (v.empty()) {
        return fallback;
    }
    if (v == "1" || v == "true" || v == "yes") {
        return true;
    }
    if (v == "0" || v == "false" || v == "no") {
        return false;
    }
    throw std::runtime_error(std::string("environment variable ") + name + "='" + v +
                             "': expected 1/0, true/false or yes/no");
}

std::string jsonString(const std::string& s) {
    // Player ids and label values are digits and dashes; escape the JSON specials anyway.
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
        }
        out += c;
    }
    return out + "\"";
}

timeval toTimeval(double s) {
    timeval tv{};
    tv.tv_sec = static_cast<time_t>(s);
    tv.tv_usec = static_cast<suseconds_t>((s - static_cast<double>(tv.tv_sec)) * 1e6);
    return tv;
}

}  // namespace

std::unique_ptr<AgonesSdk> AgonesSdk::fromEnvironment() {
    const std::string port = envOr("AGONES_SDK_HTTP_PORT", "");
    if (port.empty()) {
        return nullptr;
    }
    AgonesSettings s;
    char* end = nullptr;
    const long p = std::strtol(port.c_str(), &end, 10);
    if (end == port.c_str() || *end != '\0' || p <= 0 || p > 65535) {
        throw std::runtime_error("environment variable AGONES_SDK_HTTP_PORT='" + port +
                                 "': expected a port number (1-65535)");
    }
    s.sdk_http_port = static_cast<std::uint16_t>(p);
    const std::string period = envOr("FEINT_AGONES_HEALTH_PERIOD_S", "");
    if (!period.empty()) {
        const double v = std::strtod(period.c_str(), &end);
        if (end == period.c_str() || *end != '\0' || !(v >= 0.05) || v > 3600.0) {
            throw std::runtime_error("environment variable FEINT_AGONES_HEALTH_PERIOD_S='" +
                                     period + "': expected seconds between 0.05 and 3600");
        }
        s.health_period_s = v;
    }
    s.shutdown_at_end = envFlag("FEINT_AGONES_SHUTDOWN_AT_END", s.shutdown_at_end);
    s.player_tracking = envFlag("FEINT_AGONES_PLAYER_TRACKING", s.player_tracking);
    s.player_label = envFlag("FEINT_AGONES_PLAYER_LABEL", s.player_label);
    return std::make_unique<AgonesSdk>(s);
}

AgonesSdk::AgonesSdk(AgonesSettings settings) : m_settings(std::move(settings)) {
    m_thread = std::thread([this] { run(); });
}

AgonesSdk::~AgonesSdk() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stopping = true;
    }
    m_wake.notify_all();
    m_thread.join();
}

void AgonesSdk::start() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_started = true;
    }
    m_wake.notify_all();
}

void AgonesSdk::enqueue(Call call) {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (m_shutdown_queued) {
            return;  // nothing reaches the sidecar after shutdown
        }
        m_queue.push_back(std::move(call));
    }
    m_wake.notify_all();
}

void AgonesSdk::playerConnected(std::uint64_t id) {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (m_shutdown_queued) {
            return;
        }
        ++m_players;
    }
    if (m_settings.player_tracking) {
        enqueue({"POST", "/alpha/player/connect",
                 "{\"playerID\":" + jsonString(std::to_string(id)) + "}", kPlayerCallAttempts});
    } else {
        m_wake.notify_all();
    }
}

void AgonesSdk::playerDisconnected(std::uint64_t id) {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (m_shutdown_queued) {
            return;
        }
        m_players = std::max<std::int64_t>(0, m_players - 1);
    }
    if (m_settings.player_tracking) {
        enqueue({"POST", "/alpha/player/disconnect",
                 "{\"playerID\":" + jsonString(std::to_string(id)) + "}", kPlayerCallAttempts});
    } else {
        m_wake.notify_all();
    }
}

void AgonesSdk::shutdown() {
    if (!m_settings.shutdown_at_end) {
        return;
    }
    enqueue({"POST", "/shutdown", "{}", -1});
    std::lock_guard<std::mutex> lock(m_mutex);
    m_shutdown_queued = true;
}

int AgonesSdk::post(const Call& call) const {
    const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) {
        return 0;
    }
    const timeval tv = toTimeval(m_settings.request_timeout_s);
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(m_settings.sdk_http_port);
    if (inet_pton(AF_INET, m_settings.sdk_host.c_str(), &addr.sin_addr) != 1 ||
        connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
        ::close(fd);
        return 0;
    }
    const std::string request =
        call.method + " " + call.path + " HTTP/1.1\r\nHost: " + m_settings.sdk_host + ":" +
        std::to_string(m_settings.sdk_http_port) +
        "\r\nContent-Type: application/json\r\nContent-Length: " +
        std::to_string(call.body.size()) + "\r\nConnection: close\r\n\r\n" + call.body;
    std::size_t sent = 0;
    while (sent < request.size()) {
        const ssize_t n = ::send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
        if (n <= 0) {
            ::close(fd);
            return 0;
        }
        sent += static_cast<std::size_t>(n);
    }
    // The status line is all we need; read until it is complete or the peer closes.
    std::string head;
    char buf[512];
    while (head.find("\r\n") == std::string::npos && head.size() < 4096) {
        const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
        if (n <= 0) {
            break;
        }
        head.append(buf, static_cast<std::size_t>(n));
    }
    ::close(fd);
    if (head.rfind("HTTP/1.", 0) != 0 || head.size() < 12) {
        return 0;
    }
    return std::atoi(head.c_str() + 9);
}

void AgonesSdk::run() {
    std::unique_lock<std::mutex> lock(m_mutex);
    m_wake.wait(lock, [this] { return m_started || m_stopping; });
    if (!m_started) {
        return;  // destroyed before the server served: nothing to tell the sidecar
    }
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(m_settings.health_period_s));
    const auto backoffMax = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(m_settings.retry_max_s));
    const auto backoffFirst = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(m_settings.retry_initial_s));
    Clock::duration backoff = backoffFirst;
    Clock::time_point next_health = Clock::now();
    Clock::time_point next_try = Clock::now();
    Clock::time_point drain_deadline = Clock::time_point::max();
    bool ready = false;
    bool shutdown_sent = false;
    int ready_attempts = 0;
    std::int64_t labelled = 0;
    int label_failures = 0;
    bool warned = false;

    // One call outside the lock; returns whether it was accepted (2xx). Health pings keep
    // their own period and leave the backoff of the other calls alone.
    auto attempt = [&](const Call& call) {
        lock.unlock();
        const int status = post(call);
        lock.lock();
        const bool ok = status >= 200 && status < 300;
        const bool health = call.path == "/health";
        if (ok && !health) {
            backoff = backoffFirst;
            next_try = Clock::now();
            return true;
        }
        if (!ok && !warned) {
            warned = true;
            spdlog::warn(
                "agones: {} {} on {}:{} {}; retrying with backoff", call.method, call.path,
                m_settings.sdk_host, m_settings.sdk_http_port,
                status == 0 ? "found no SDK server" : "was answered " + std::to_string(status));
        }
        if (ok || health) {
            return ok;
        }
        next_try = Clock::now() + backoff;
        backoff = std::min(backoffMax, backoff * 2);
        return false;
    };

    for (;;) {
        const Clock::time_point now = Clock::now();
        if (m_stopping && drain_deadline == Clock::time_point::max()) {
            drain_deadline = now + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(m_settings.drain_timeout_s));
        }
        const bool label_due = ready && !shutdown_sent && m_settings.player_label &&
                               label_failures < kLabelFailuresBeforeGivingUp &&
                               m_players != labelled &&
                               (m_queue.empty() || m_queue.front().path == "/shutdown");
        if (m_stopping && (now >= drain_deadline || (m_queue.empty() && !label_due))) {
            if (!m_queue.empty()) {
                spdlog::warn("agones: {} call(s) not accepted by the SDK server before exit",
                             m_queue.size());
            }
            return;
        }
        if (!shutdown_sent && now >= next_health) {
            next_health = now + period;
            attempt({"POST", "/health", "{}", 1});
            continue;
        }
        if (now >= next_try) {
            if (!ready) {
                ++ready_attempts;
                if (attempt({"POST", "/ready", "{}", -1})) {
                    ready = true;
                    spdlog::info("agones: ready accepted after {} attempt(s)", ready_attempts);
                }
                continue;
            }
            if (label_due) {
                const std::int64_t count = m_players;
                if (attempt({"PUT", "/metadata/label",
                             "{\"key\":" + jsonString(kPlayerLabel) +
                                 ",\"value\":" + jsonString(std::to_string(count)) + "}",
                             1})) {
                    labelled = count;
                    label_failures = 0;
                } else {
                    ++label_failures;
                }
                continue;
            }
            if (!m_queue.empty()) {
                Call call = m_queue.front();
                const bool ok = attempt(call);
                if (ok || (call.attempts_left > 0 && --m_queue.front().attempts_left == 0)) {
                    if (!ok) {
                        spdlog::warn("agones: {} {} {} dropped after {} attempts", call.method,
                                     call.path, call.body, kPlayerCallAttempts);
                    }
                    m_queue.pop_front();
                    if (ok && call.path == "/shutdown") {
                        shutdown_sent = true;
                    }
                }
                continue;
            }
        }
        Clock::time_point wake = shutdown_sent ? Clock::time_point::max() : next_health;
        if (!m_queue.empty() || !ready || label_due) {
            wake = std::min(wake, next_try);
        }
        wake = std::min(wake, drain_deadline);
        if (wake == Clock::time_point::max()) {
            m_wake.wait(lock);
        } else {
            m_wake.wait_until(lock, wake);
        }
    }
}

}  // namespace feint::net
