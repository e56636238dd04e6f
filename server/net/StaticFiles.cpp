#include "net/StaticFiles.h"

#include <sys/stat.h>
#include <fstream>
#include <sstream>

namespace feint::net {

StaticFiles::StaticFiles(std::string root) : m_root(std::move(root)) {}

std::string StaticFiles::contentType(const std::string& name) {
    auto ends = [&](const char* ext) {
        const std::string e(ext);
        return name.size() >= e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0;
    };
    if (ends(".html"))
        return "text/html; charset=utf-8";
    if (ends(".js") || ends(".mjs"))
        return "text/javascript; charset=utf-8";
    if (ends(".json"))
        return "application/json";
    if (ends(".css"))
        return "text/css; charset=utf-8";
    if (ends(".png"))
        return "image/png";
    if (ends(".svg"))
        return "image/svg+xml";
    if (ends(".csv"))
        return "text/csv; charset=utf-8";
    if (ends(".md"))
        return "text/markdown; charset=utf-8";
    return "application/octet-stream";
}

std::optional<HttpFile> StaticFiles::serve(const std::string& path) const {
    if (path.size() > 256) {
        return std::nullopt;
    }
    for (char c : path) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.' || c == '/';
        if (!ok) {
            return std::nullopt;
        }
    }
    if (path.find("..") != std::string::npos || (!path.empty() && path.front() == '/')) {
        return std::nullopt;
    }
    std::string file = m_root + "/" + path;
    if (path.empty() || path.back() == '/') {
        file += "index.html";
    }
    struct stat st {};
    if (stat(file.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) {
        return std::nullopt;
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        return std::nullopt;
    }
    std::stringstream body;
    body << in.rdbuf();
    return HttpFile{body.str(), contentType(file)};
}

}  // namespace feint::net
