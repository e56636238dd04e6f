#pragma once

// A blocking HTTP/1.0 GET over loopback, for tests of the server's HTTP routes.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <string>

namespace feint::test {

struct HttpResponse {
    int status = 0;
    std::string body;
};

inline HttpResponse httpGet(int port, const std::string& path) {
    HttpResponse r;
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    timeval tv{10, 0};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
        close(fd);
        return r;
    }
    const std::string request = "GET " + path + " HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n";
    if (send(fd, request.data(), request.size(), 0) < 0) {
        close(fd);
        return r;
    }
    std::string raw;
    char buf[65536];
    for (;;) {
        const ssize_t n = recv(fd, buf, sizeof buf, 0);
        if (n <= 0) {
            break;
        }
        raw.append(buf, static_cast<std::size_t>(n));
    }
    close(fd);
    const std::size_t sp = raw.find(' ');
    if (sp != std::string::npos) {
        r.status = std::atoi(raw.c_str() + sp + 1);
    }
    const std::size_t body = raw.find("\r\n\r\n");
    if (body != std::string::npos) {
        r.body = raw.substr(body + 4);
    }
    return r;
}

}  // namespace feint::test
