#pragma once

#include "TestPaths.h"

#include "SyntheticLibrary.h"

#include "motion/Aabb.h"
#include "motion/MotionLibrary.h"
#include "world/ClipVolumes.h"
#include "world/Scene.h"

#include <nlohmann/json.hpp>

#include <string>

namespace feint::test {

/// The synthetic library and its volumes, built once per test program.
inline const motion::MotionLibrary& library() {
    static const motion::MotionLibrary lib = syntheticLibrary();
    return lib;
}

inline const world::ClipVolumes& volumes() {
    static const world::ClipVolumes v(library());
    return v;
}

/// Path of a shipped scene file by name.
inline std::string scenePath(const std::string& name) {
    return std::string(FEINT_SCENARIOS_DIR) + "/scenes/" + name + ".json";
}

/// A shipped scene by name (loaded once per name would be nicer; scenes are small).
inline world::Scene shippedScene(const std::string& name) {
    return world::Scene::load(scenePath(name));
}

/// The smallest valid scene document: an empty field with one spawn point.
inline nlohmann::json minimalSceneDocument() {
    return {{"format", "feint-scene"},
            {"version", 1},
            {"name", "test"},
            {"bounds", {{"min", {-50, -50}}, {"max", {50, 50}}}},
            {"objects", nlohmann::json::array()},
            {"spawns", {{{"name", "start"}, {"position", {0, 0}}}}}};
}

/// A static object document of one box.
inline nlohmann::json staticObject(const std::string& name, const motion::Aabb& b) {
    return {{"name", name},
            {"kind", "static"},
            {"boxes",
             {{{"part", "body"},
               {"min", {b.min.x, b.min.y, b.min.z}},
               {"max", {b.max.x, b.max.y, b.max.z}}}}}};
}

/// True when `inner` lies within `outer` (touching counts).
inline bool contains(const motion::Aabb& outer, const motion::Aabb& inner) {
    return outer.min.x <= inner.min.x && outer.min.y <= inner.min.y && outer.min.z <= inner.min.z &&
           outer.max.x >= inner.max.x && outer.max.y >= inner.max.y && outer.max.z >= inner.max.z;
}

}  // namespace feint::test
