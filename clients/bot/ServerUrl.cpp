#include "bot/ServerUrl.h"

#include <cctype>

namespace feint::bot {

std::optional<ServerUrl> ServerUrl::parse(const std::string& url) {
    const std::string scheme = "ws://";
    if (url.rfind(scheme, 0) != 0) {
        return std::nullopt;
    }
    const std::string rest = url.substr(scheme.size());
    const std::size_t slash = rest.find('/');
    const std::string authority = rest.substr(0, slash);
    ServerUrl out;
    out.path = slash == std::string::npos ? "/" : rest.substr(slash);
    const std::size_t colon = authority.rfind(':');
    out.host = authority.substr(0, colon);
    if (colon != std::string::npos) {
        out.port = authority.substr(colon + 1);
        if (out.port.empty() || out.port.size() > 5) {
            return std::nullopt;
        }
        for (char c : out.port) {
            if (!std::isdigit(static_cast<unsigned char>(c))) {
                return std::nullopt;
            }
        }
    }
    if (out.host.empty()) {
        return std::nullopt;
    }
    return out;
}

}  // namespace feint::bot
