#pragma once

// A small world in one line for planner tests: a three-clip library (walk 1 m forward, turn
// 90 degrees left in place, stand still; each may follow each) and scenes from inline boxes.

#include "motion/MotionLibrary.h"
#include "motion/PlacedPose.h"
#include "world/ClipVolumes.h"
#include "world/Scene.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace feint::test {

inline constexpr int kWalk = 1;
inline constexpr int kTurnLeft = 2;
inline constexpr int kStand = 3;

inline motion::MotionLibrary tinyLibrary() {
    auto clip = [](int id, const char* name, float preference, int frames, float forward_m,
                   float turn_rad) {
        motion::Clip c;
        c.id = id;
        c.name = name;
        c.next = {kWalk, kTurnLeft, kStand};
        c.preference = preference;
        for (int f = 0; f < frames; ++f) {
            const float s = static_cast<float>(f) / static_cast<float>(frames - 1);
            motion::Pose p;
            p.root = {0.0f, motion::Skeleton::standard().standing_root_height, forward_m * s};
            p.rotations[0] = motion::yawRotation(turn_rad * s);
            c.frames.push_back(p);
        }
        return c;
    };
    std::vector<motion::Clip> clips;
    clips.push_back(clip(kWalk, "walk", 1.0f, 31, 1.0f, 0.0f));
    clips.push_back(clip(kTurnLeft, "turn left", 0.8f, 31, 0.0f, 1.5707963f));
    clips.push_back(clip(kStand, "stand", 0.5f, 16, 0.0f, 0.0f));
    return motion::MotionLibrary(30.0f, 1, std::move(clips));
}

/// A scene of static boxes, each given as {min x, min y, min z, max x, max y, max z}.
inline world::Scene boxScene(const std::vector<std::vector<float>>& boxes) {
    nlohmann::json objects = nlohmann::json::array();
    int i = 0;
    for (const auto& b : boxes) {
        objects.push_back(
            {{"name", "box" + std::to_string(i++)},
             {"kind", "static"},
             {"boxes",
              {{{"part", "body"}, {"min", {b[0], b[1], b[2]}}, {"max", {b[3], b[4], b[5]}}}}}});
    }
    const nlohmann::json doc = {
        {"format", "feint-scene"}, {"version", 1},
        {"name", "test"},          {"bounds", {{"min", {-50, -50}}, {"max", {50, 50}}}},
        {"objects", objects},      {"spawns", {{{"name", "start"}, {"position", {0, 0}}}}}};
    return world::Scene::parse(doc, "test scene");
}

}  // namespace feint::test
