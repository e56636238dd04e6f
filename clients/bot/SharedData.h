#pragma once

#include "bot/SceneObstacles.h"
#include "bot/ServerUrl.h"
#include "motion/MotionLibrary.h"

#include <map>
#include <memory>
#include <string>

namespace feint::bot {

/// What every connection of the process shares, fetched once over HTTP from the server: the
/// motion library and the scenes' static obstacles. Used on the io thread only.
class SharedData {
  public:
    /// Data of the server at `server`.
    explicit SharedData(ServerUrl server) : m_server(std::move(server)) {}

    /// The motion library at `path` (e.g. /motions/default.json), fetched and validated on first
    /// use; throws (HttpError, MotionLibraryError) naming the URL and the field at fault.
    const motion::MotionLibrary& library(const std::string& path);
    /// The static obstacles of the scene at `path`; throws like library().
    const SceneObstacles& scene(const std::string& path);
    /// The server's address.
    const ServerUrl& server() const { return m_server; }

  private:
    ServerUrl m_server;
    std::map<std::string, std::unique_ptr<motion::MotionLibrary>> m_libraries;
    std::map<std::string, std::unique_ptr<SceneObstacles>> m_scenes;
};

}  // namespace feint::bot
