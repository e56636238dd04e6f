#pragma once

#include <optional>
#include <string>

namespace feint::net {

/// A file to send over HTTP.
struct HttpFile {
    std::string body;
    std::string content_type;
};

/// Serves files from one folder, read-only: a request path is accepted only if it is made of
/// plain name characters (letters, digits, '-', '_', '.', '/'), has no '..' step and stays
/// inside the folder; a path ending in '/' serves its index.html.
class StaticFiles {
  public:
    /// `root`: the folder (may not exist: then nothing is served).
    explicit StaticFiles(std::string root);

    /// The file for a request path below the mount point (e.g. "js/net.js"), if any.
    std::optional<HttpFile> serve(const std::string& path) const;

    /// The content type for a file name, by extension.
    static std::string contentType(const std::string& name);

    const std::string& root() const { return m_root; }

  private:
    std::string m_root;
};

}  // namespace feint::net
