#pragma once

// A WebSocket client that stops reading: it completes the handshake on a raw socket with a tiny
// receive buffer, sends a few text frames, and never reads again, so the server's send backlog
// for it grows.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <string>

namespace feint::test {

class SlowReader {
  public:
    explicit SlowReader(int port) {
        m_fd = socket(AF_INET, SOCK_STREAM, 0);
        int tiny = 2048;
        setsockopt(m_fd, SOL_SOCKET, SO_RCVBUF, &tiny, sizeof tiny);
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_port = htons(static_cast<uint16_t>(port));
        addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        if (connect(m_fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
            return;
        }
        const std::string request =
            "GET /ws HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
            "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";
        ::send(m_fd, request.data(), request.size(), 0);
        // Read the 101 response (up to its blank line) and nothing after it.
        std::string response;
        char c = 0;
        while (response.find("\r\n\r\n") == std::string::npos && recv(m_fd, &c, 1, 0) == 1) {
            response += c;
        }
        m_open = response.rfind("HTTP/1.1 101", 0) == 0;
    }
    ~SlowReader() {
        if (m_fd >= 0) {
            close(m_fd);
        }
    }

    bool open() const { return m_open; }

    /// Sends bytes as they are (e.g. the start of a frame that never ends).
    void sendRaw(const std::string& bytes) {
        ::send(m_fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    }

    /// Sends one masked text frame (client frames must be masked; the key is fixed).
    void sendText(const std::string& text) {
        std::string frame;
        frame += static_cast<char>(0x81);
        const unsigned char key[4] = {0x12, 0x34, 0x56, 0x78};
        if (text.size() < 126) {
            frame += static_cast<char>(0x80 | text.size());
        } else {
            frame += static_cast<char>(0x80 | 126);
            frame += static_cast<char>((text.size() >> 8) & 0xff);
            frame += static_cast<char>(text.size() & 0xff);
        }
        frame.append(reinterpret_cast<const char*>(key), 4);
        for (std::size_t i = 0; i < text.size(); ++i) {
            frame += static_cast<char>(text[i] ^ key[i % 4]);
        }
        ::send(m_fd, frame.data(), frame.size(), MSG_NOSIGNAL);
    }

  private:
    int m_fd = -1;
    bool m_open = false;
};

}  // namespace feint::test
