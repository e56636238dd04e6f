#include "bot/HttpGet.h"

#include <asio.hpp>

#include <cstdlib>

namespace feint::bot {

std::string httpGet(const ServerUrl& server, const std::string& path, std::size_t max_bytes) {
    const std::string where = "http://" + server.host + ":" + server.port + path;
    try {
        asio::io_context io;
        asio::ip::tcp::resolver resolver(io);
        asio::ip::tcp::socket socket(io);
        asio::connect(socket, resolver.resolve(server.host, server.port));
        const std::string request = "GET " + path + " HTTP/1.1\r\nHost: " + server.host + ":" +
                                    server.port + "\r\nConnection: close\r\n\r\n";
        asio::write(socket, asio::buffer(request));
        std::string response;
        std::array<char, 16384> chunk{};
        std::error_code ec;
        while (true) {
            const std::size_t n = socket.read_some(asio::buffer(chunk), ec);
            response.append(chunk.data(), n);
            if (ec || response.size() > max_bytes) {
                break;
            }
            // Stop once the whole body announced by Content-Length is in.
            const std::size_t head_end = response.find("\r\n\r\n");
            if (head_end != std::string::npos) {
                const std::string head = response.substr(0, head_end);
                std::size_t cl = head.find("Content-Length:");
                if (cl == std::string::npos) {
                    cl = head.find("content-length:");
                }
                if (cl != std::string::npos) {
                    const long long length = std::atoll(head.c_str() + cl + 15);
                    if (response.size() >= head_end + 4 + static_cast<std::size_t>(length)) {
                        response.resize(head_end + 4 + static_cast<std::size_t>(length));
                        break;
                    }
                }
            }
        }
        if (response.size() > max_bytes) {
            throw HttpError(where + ": answer larger than " + std::to_string(max_bytes) + " bytes");
        }
        const std::size_t head_end = response.find("\r\n\r\n");
        if (head_end == std::string::npos || response.rfind("HTTP/1.", 0) != 0) {
            throw HttpError(where + ": not an HTTP answer");
        }
        const std::size_t space = response.find(' ');
        const int status = std::atoi(response.c_str() + space + 1);
        if (status != 200) {
            throw HttpError(where + ": HTTP status " + std::to_string(status));
        }
        return response.substr(head_end + 4);
    } catch (const std::system_error& e) {
        throw HttpError(where + ": " + e.what());
    }
}

}  // namespace feint::bot
