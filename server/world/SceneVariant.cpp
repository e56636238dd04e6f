#include "world/SceneVariant.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace feint::world {
namespace {

/// A uniform number in [lo, hi) from the generator's bits (the same on every standard library).
float uniform(std::mt19937& rng, float lo, float hi) {
    const float u = static_cast<float>(rng() >> 8) * (1.0f / 16777216.0f);
    return lo + (hi - lo) * u;
}

struct Footprint {
    float min_x, max_x, min_z, max_z;
};

bool near(const Footprint& a, const Footprint& b, float clearance) {
    return a.min_x - clearance < b.max_x && b.min_x - clearance < a.max_x &&
           a.min_z - clearance < b.max_z && b.min_z - clearance < a.max_z;
}

}  // namespace

nlohmann::json sceneVariant(const nlohmann::json& scene, std::uint32_t seed,
                            const SceneVariantRanges& ranges) {
    if (!scene.contains("spawns") || !scene.contains("goals") || scene["spawns"].empty() ||
        scene["goals"].empty()) {
        throw std::invalid_argument("a scene variant needs a spawn and a goal");
    }
    const auto& spawns = scene.at("spawns");
    const auto& goals = scene.at("goals");
    const float line_x = spawns[0].at("position")[0].get<float>();
    const float start_z = spawns[0].at("position")[1].get<float>();
    if (std::fabs(goals[0].at("position")[0].get<float>() - line_x) > 1e-3f ||
        goals[0].at("position")[1].get<float>() <= start_z) {
        throw std::invalid_argument(
            "a scene variant needs a goal straight ahead of the spawn, along +Z");
    }
    std::mt19937 rng(seed);
    const bool mirror = (rng() & 1u) != 0;
    const float dx = uniform(rng, -ranges.lateral_m, ranges.lateral_m);
    const float dz = uniform(rng, -ranges.forward_m, ranges.forward_m);
    const float bound_min_x = scene.at("bounds").at("min")[0].get<float>();
    const float bound_max_x = scene.at("bounds").at("max")[0].get<float>();

    nlohmann::json out = scene;
    const auto moveX = [&](float x) { return (mirror ? 2.0f * line_x - x : x) + dx; };
    std::vector<Footprint> taken;
    float nearest_z = 1e30f;
    nlohmann::json objects = nlohmann::json::array();
    for (nlohmann::json object : scene.at("objects")) {
        const std::string kind = object.at("kind").get<std::string>();
        if (kind != "static" && kind != "rotating") {
            throw std::invalid_argument("a scene variant cannot move object '" +
                                        object.at("name").get<std::string>() + "' of kind '" +
                                        kind + "' (static and rotating only)");
        }
        nlohmann::json boxes = nlohmann::json::array();
        for (nlohmann::json box : object.at("boxes")) {
            float x0 = moveX(box["min"][0].get<float>());
            float x1 = moveX(box["max"][0].get<float>());
            if (x0 > x1) {
                std::swap(x0, x1);
            }
            if (kind == "static") {
                // A wall that ran to the field's edge is cut there.
                x0 = std::max(x0, bound_min_x);
                x1 = std::min(x1, bound_max_x);
                if (x1 - x0 < 0.01f) {
                    continue;
                }
            }
            box["min"][0] = x0;
            box["max"][0] = x1;
            box["min"][2] = box["min"][2].get<float>() + dz;
            box["max"][2] = box["max"][2].get<float>() + dz;
            taken.push_back({x0, x1, box["min"][2].get<float>(), box["max"][2].get<float>()});
            nearest_z = std::min(nearest_z, box["min"][2].get<float>());
            boxes.push_back(box);
        }
        object["boxes"] = boxes;
        if (kind == "rotating") {
            object["pivot"][0] = moveX(object["pivot"][0].get<float>());
            object["pivot"][1] = object["pivot"][1].get<float>() + dz;
            if (mirror) {
                object["rate_deg_per_s"] = -object.value("rate_deg_per_s", 0.0f);
                object["phase_deg"] = -object.value("phase_deg", 0.0f);
            }
        }
        objects.push_back(object);
    }

    // Crates between the start and the obstacles, clear of the start and of every other box.
    const int crates = static_cast<int>(rng() % static_cast<unsigned>(ranges.max_crates + 1));
    const Footprint start{line_x - 0.5f, line_x + 0.5f, start_z - 0.5f, start_z + 0.5f};
    for (int c = 0, tries = 0; c < crates && tries < 50; ++tries) {
        const float w = uniform(rng, 0.3f, 0.6f);
        const float d = uniform(rng, 0.3f, 0.6f);
        const float h = uniform(rng, 0.4f, 0.8f);
        const float x = line_x + uniform(rng, -2.0f, 2.0f);
        const float z = uniform(rng, start_z + 1.5f, std::max(start_z + 1.5f, nearest_z - 1.0f));
        const Footprint f{x - w / 2, x + w / 2, z - d / 2, z + d / 2};
        const bool crowded = near(f, start, ranges.crate_clearance_m) ||
                             std::any_of(taken.begin(), taken.end(), [&](const Footprint& other) {
                                 return near(f, other, ranges.crate_clearance_m);
                             });
        if (crowded) {
            continue;
        }
        taken.push_back(f);
        objects.push_back({{"name", "crate_" + std::to_string(c + 1)},
                           {"kind", "static"},
                           {"boxes",
                            {{{"part", "body"},
                              {"min", {f.min_x, 0.0f, f.min_z}},
                              {"max", {f.max_x, h, f.max_z}}}}}});
        ++c;
    }
    out["objects"] = objects;
    out["name"] = scene.at("name").get<std::string>() + "_variant_" + std::to_string(seed);
    char what[160];
    std::snprintf(what, sizeof what,
                  "A variant (seed %u) of %s: %sobstacles moved %.2f m across and %.2f m along "
                  "the line, %d crate(s) added. ",
                  static_cast<unsigned>(seed), scene.at("name").get<std::string>().c_str(),
                  mirror ? "mirrored, " : "", static_cast<double>(dx), static_cast<double>(dz),
                  crates);
    out["description"] = what + scene.value("description", std::string());
    return out;
}

}  // namespace feint::world
