#include "TestPaths.h"

#include "world/Scene.h"
#include "world/SceneVariant.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <string>

using feint::world::sceneVariant;

namespace {

nlohmann::json shippedScene(const std::string& name) {
    std::ifstream in(std::string(FEINT_SCENARIOS_DIR) + "/scenes/" + name + ".json");
    return nlohmann::json::parse(in);
}

/// The x extent of one named box of one named object.
std::pair<float, float> boxX(const nlohmann::json& scene, const std::string& object,
                             std::size_t box = 0) {
    for (const auto& o : scene["objects"]) {
        if (o["name"] == object) {
            return {o["boxes"][box]["min"][0].get<float>(), o["boxes"][box]["max"][0].get<float>()};
        }
    }
    FAIL("no object " << object);
    return {};
}

}  // namespace

TEST_CASE("SceneVariant: a seed gives one variant, always the same, and a valid scene") {
    const nlohmann::json base = shippedScene("narrow_gap");
    CHECK(sceneVariant(base, 3) == sceneVariant(base, 3));
    CHECK(sceneVariant(base, 3) != sceneVariant(base, 4));
    for (std::uint32_t seed = 0; seed < 40; ++seed) {
        for (const std::string name :
             {"table_chair", "revolving_door", "narrow_gap", "office_desk"}) {
            INFO(name << " seed " << seed);
            const nlohmann::json v = sceneVariant(shippedScene(name), seed);
            CHECK_NOTHROW(feint::world::Scene::parse(v, name + " variant"));
            CHECK(v["spawns"] == shippedScene(name)["spawns"]);
            CHECK(v["goals"] == shippedScene(name)["goals"]);
        }
    }
}

TEST_CASE("SceneVariant: the gap moves within 1.5 m of the line and keeps its width") {
    const nlohmann::json base = shippedScene("narrow_gap");
    float lowest = 1e9f;
    float highest = -1e9f;
    for (std::uint32_t seed = 0; seed < 200; ++seed) {
        const nlohmann::json v = sceneVariant(base, seed);
        const auto a = boxX(v, "box_left");
        const auto b = boxX(v, "box_right");
        // Mirrored or not, the gap lies between the inner edges of the two boxes.
        const float gap_lo = std::min(a.second, b.second);
        const float gap_hi = std::max(a.first, b.first);
        CHECK(gap_hi - gap_lo == Approx(0.42).margin(1e-4));
        const float centre = 0.5f * (gap_lo + gap_hi);
        CHECK(std::fabs(centre) <= 1.5f);
        lowest = std::min(lowest, centre);
        highest = std::max(highest, centre);
    }
    CHECK(lowest < -1.2f);
    CHECK(highest > 1.2f);
}

TEST_CASE("SceneVariant: crates leave room to walk by and stay clear of the start") {
    int crates = 0;
    for (std::uint32_t seed = 0; seed < 100; ++seed) {
        const nlohmann::json v = sceneVariant(shippedScene("table_chair"), seed);
        std::vector<nlohmann::json> boxes;
        for (const auto& o : v["objects"]) {
            for (const auto& b : o["boxes"]) {
                boxes.push_back(b);
            }
        }
        for (const auto& o : v["objects"]) {
            if (o["name"].get<std::string>().rfind("crate_", 0) != 0) {
                continue;
            }
            ++crates;
            const auto& c = o["boxes"][0];
            const float x0 = c["min"][0].get<float>();
            const float x1 = c["max"][0].get<float>();
            const float z0 = c["min"][2].get<float>();
            const float z1 = c["max"][2].get<float>();
            CHECK((x1 < -1.5f || x0 > 1.5f || z0 > 1.5f));  // 1 m beyond the start's half metre
            for (const auto& b : boxes) {
                if (b == c) {
                    continue;
                }
                const bool apart = b["max"][0].get<float>() + 1.0f <= x0 ||
                                   x1 + 1.0f <= b["min"][0].get<float>() ||
                                   b["max"][2].get<float>() + 1.0f <= z0 ||
                                   z1 + 1.0f <= b["min"][2].get<float>();
                CHECK(apart);
            }
        }
    }
    CHECK(crates > 30);
}

TEST_CASE("SceneVariant: a scene with a sliding object is refused by the object's name") {
    nlohmann::json scene = shippedScene("narrow_gap");
    scene["objects"][1]["kind"] = "sliding";
    CHECK_THROWS_WITH(sceneVariant(scene, 1), Catch::Contains("'box_right' of kind 'sliding'"));
    scene["goals"][0]["position"] = {2.0, 9.0};
    CHECK_THROWS_WITH(sceneVariant(scene, 1), Catch::Contains("straight ahead"));
}
