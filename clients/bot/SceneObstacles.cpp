#include "bot/SceneObstacles.h"

#include "core/JsonSchema.h"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace feint::embedded {
extern const char* const kBotSceneSchema;
}

namespace feint::bot {

SceneObstacles SceneObstacles::fromJson(const nlohmann::json& document, const std::string& origin) {
    static const core::JsonSchema schema(embedded::kBotSceneSchema);
    const std::vector<std::string> violations = schema.validate(document);
    if (!violations.empty()) {
        throw SceneError(origin + ": not a scene: " + violations.front());
    }
    std::vector<ObstacleBox> boxes;
    int moving = 0;
    const nlohmann::json& objects = document.at("objects");
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const nlohmann::json& object = objects[i];
        const std::string name = object.at("name").get<std::string>();
        if (object.at("kind").get<std::string>() != "static") {
            ++moving;
            continue;
        }
        const nlohmann::json& list = object.at("boxes");
        for (std::size_t b = 0; b < list.size(); ++b) {
            const auto lo = list[b].at("min").get<std::vector<float>>();
            const auto hi = list[b].at("max").get<std::vector<float>>();
            for (std::size_t k = 0; k < 3; ++k) {
                if (!(lo[k] < hi[k])) {
                    throw SceneError(origin + ": object '" + name + "': /objects/" +
                                     std::to_string(i) + "/boxes/" + std::to_string(b) + "/max/" +
                                     std::to_string(k) + " must exceed min");
                }
            }
            boxes.push_back({name, {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}}});
        }
    }
    return SceneObstacles(std::move(boxes), moving);
}

int SceneObstacles::firstOverlap(const motion::PartBoxes& parts, float depth_m) const {
    for (std::size_t i = 0; i < m_boxes.size(); ++i) {
        const motion::Aabb& o = m_boxes[i].box;
        for (const motion::Aabb& p : parts) {
            const glm::vec3 overlap = glm::min(p.max, o.max) - glm::max(p.min, o.min);
            if (overlap.x > depth_m && overlap.y > depth_m && overlap.z > depth_m) {
                return static_cast<int>(i);
            }
        }
    }
    return -1;
}

}  // namespace feint::bot
