#include "bot/SharedData.h"

#include "bot/HttpGet.h"
#include "motion/MotionLibraryFile.h"

#include <nlohmann/json.hpp>

namespace feint::bot {
namespace {

nlohmann::json fetchJson(const ServerUrl& server, const std::string& path) {
    const std::string where = "http://" + server.host + ":" + server.port + path;
    const nlohmann::json doc = nlohmann::json::parse(httpGet(server, path), nullptr, false);
    if (doc.is_discarded()) {
        throw HttpError(where + ": not JSON");
    }
    return doc;
}

}  // namespace

const motion::MotionLibrary& SharedData::library(const std::string& path) {
    auto it = m_libraries.find(path);
    if (it == m_libraries.end()) {
        const std::string where = "http://" + m_server.host + ":" + m_server.port + path;
        auto lib = std::make_unique<motion::MotionLibrary>(
            motion::parseMotionLibrary(fetchJson(m_server, path), where));
        it = m_libraries.emplace(path, std::move(lib)).first;
    }
    return *it->second;
}

const SceneObstacles& SharedData::scene(const std::string& path) {
    auto it = m_scenes.find(path);
    if (it == m_scenes.end()) {
        const std::string where = "http://" + m_server.host + ":" + m_server.port + path;
        auto s = std::make_unique<SceneObstacles>(
            SceneObstacles::fromJson(fetchJson(m_server, path), where));
        it = m_scenes.emplace(path, std::move(s)).first;
    }
    return *it->second;
}

}  // namespace feint::bot
