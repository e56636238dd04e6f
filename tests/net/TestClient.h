#pragma once

// A WebSocket test client: connects on its own io thread, records every frame and the close,
// and lets a test wait for a frame matching a predicate (a condition with a timeout).

#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace feint::test {

class TestClient {
  public:
    using Client = websocketpp::client<websocketpp::config::asio_client>;

    struct Frame {
        std::string payload;
        bool binary = false;
    };

    /// Connects to url (with an Origin header if given); waits for the handshake's outcome.
    explicit TestClient(const std::string& url, const std::string& origin = "") {
        m_client.clear_access_channels(websocketpp::log::alevel::all);
        m_client.clear_error_channels(websocketpp::log::elevel::all);
        m_client.init_asio();
        m_client.set_open_handler(
            [this](websocketpp::connection_hdl) { notify([&] { m_open = true; }); });
        m_client.set_fail_handler([this](websocketpp::connection_hdl h) {
            auto con = m_client.get_con_from_hdl(h);
            const int status = con->get_response_code();
            notify([&] {
                m_failed = true;
                m_http_status = status;
            });
        });
        m_client.set_close_handler([this](websocketpp::connection_hdl h) {
            auto con = m_client.get_con_from_hdl(h);
            const int code = con->get_remote_close_code();
            notify([&] {
                m_closed = true;
                m_close_code = code;
            });
        });
        m_client.set_message_handler([this](websocketpp::connection_hdl, Client::message_ptr msg) {
            Frame f{msg->get_payload(), msg->get_opcode() == websocketpp::frame::opcode::binary};
            notify([&] { m_frames.push_back(std::move(f)); });
        });
        std::error_code ec;
        Client::connection_ptr con = m_client.get_connection(url, ec);
        if (!origin.empty()) {
            con->replace_header("Origin", origin);
        }
        m_hdl = con->get_handle();
        m_client.connect(con);
        m_thread = std::thread([this] { m_client.run(); });
        waitFor([this] { return m_open || m_failed; }, 10.0);
    }

    ~TestClient() {
        if (open()) {
            // The close runs on the io thread, as sends do: closing from the test's thread
            // raced the io thread reading the server's frames (TSan).
            m_client.get_io_service().post([this] {
                std::error_code ec;
                m_client.close(m_hdl, websocketpp::close::status::normal, "bye", ec);
            });
            waitFor([this] { return m_closed; }, 3.0);
        }
        m_client.stop();
        m_thread.join();
    }

    bool open() {
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_open && !m_closed;
    }
    bool failed() {
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_failed;
    }
    int httpStatus() {
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_http_status;
    }

    // Sends run on the client's io thread, as every other use of the connection does: a send
    // from the test's thread raced the io thread answering the server's close (TSan).
    void sendText(const std::string& text) { post(text, websocketpp::frame::opcode::text); }
    void sendBinary(const std::string& bytes) { post(bytes, websocketpp::frame::opcode::binary); }
    void send(const nlohmann::json& j) { sendText(j.dump()); }

    /// The first JSON frame (from index `from` on) for which pred holds, within timeout_s.
    std::optional<nlohmann::json> waitJson(const std::function<bool(const nlohmann::json&)>& pred,
                                           double timeout_s = 10.0, std::size_t* from = nullptr) {
        std::optional<nlohmann::json> found;
        std::size_t start = from != nullptr ? *from : 0;
        waitFor(
            [&] {
                for (std::size_t i = start; i < m_frames.size(); ++i) {
                    if (m_frames[i].binary) {
                        continue;
                    }
                    nlohmann::json j = nlohmann::json::parse(m_frames[i].payload, nullptr, false);
                    if (!j.is_discarded() && pred(j)) {
                        found = std::move(j);
                        if (from != nullptr) {
                            *from = i + 1;
                        }
                        return true;
                    }
                }
                return false;
            },
            timeout_s);
        return found;
    }

    /// The first frame of a type.
    std::optional<nlohmann::json> waitType(const std::string& type, double timeout_s = 10.0) {
        return waitJson([&](const nlohmann::json& j) { return j.value("type", "") == type; },
                        timeout_s);
    }

    /// The first binary frame, within timeout_s.
    std::optional<std::string> waitBinary(double timeout_s = 10.0) {
        std::optional<std::string> found;
        waitFor(
            [&] {
                for (const Frame& f : m_frames) {
                    if (f.binary) {
                        found = f.payload;
                        return true;
                    }
                }
                return false;
            },
            timeout_s);
        return found;
    }

    /// Waits for the server to close; the close code, or nullopt on timeout.
    std::optional<int> waitClosed(double timeout_s = 10.0) {
        if (!waitFor([this] { return m_closed; }, timeout_s)) {
            return std::nullopt;
        }
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_close_code;
    }

    std::size_t frameCount() {
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_frames.size();
    }
    /// The frame count, for a waitFor predicate (which holds the lock).
    std::size_t frameCountLocked() const { return m_frames.size(); }
    /// A copy of the frames from index `from` on.
    std::vector<Frame> framesFrom(std::size_t from) {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (from >= m_frames.size()) {
            return {};
        }
        return {m_frames.begin() + static_cast<std::ptrdiff_t>(from), m_frames.end()};
    }

    /// Waits until pred() holds (evaluated under the lock) or the timeout passes.
    bool waitFor(const std::function<bool()>& pred, double timeout_s) {
        std::unique_lock<std::mutex> lock(m_mutex);
        return m_cv.wait_for(lock, std::chrono::duration<double>(timeout_s), pred);
    }

  private:
    void notify(const std::function<void()>& change) {
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            change();
        }
        m_cv.notify_all();
    }

    Client m_client;
    websocketpp::connection_hdl m_hdl;
    std::thread m_thread;

    void post(const std::string& payload, websocketpp::frame::opcode::value op) {
        m_client.get_io_service().post([this, payload, op] {
            std::error_code ec;
            m_client.send(m_hdl, payload, op, ec);
        });
    }
    std::mutex m_mutex;
    std::condition_variable m_cv;
    std::vector<Frame> m_frames;
    bool m_open = false;
    bool m_failed = false;
    bool m_closed = false;
    int m_close_code = 0;
    int m_http_status = 0;
};

/// A hello as JSON.
inline nlohmann::json hello(const std::string& role, const std::string& room = "arena_crowd") {
    return {{"type", "hello"}, {"v", 1}, {"role", role}, {"room", room}};
}

}  // namespace feint::test
