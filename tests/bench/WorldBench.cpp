// feint-bench-world: throughput of the world's queries on the arena: box queries with the
// broadphase against brute force, whole-clip-against-scene checks (early rejects against brute
// force), and rocket sweeps. Prints figures; asserts nothing about time.
#include "TestPaths.h"

#include "SyntheticLibrary.h"

#include "motion/MotionLibraryFile.h"
#include "world/AvatarCollision.h"
#include "world/ClipVolumes.h"
#include "world/Scene.h"
#include "world/SegmentHitsBox.h"
#include "world/World.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Keeps results alive so the optimizer cannot drop the work.
volatile std::size_t g_sink = 0;

// A generated scene: boxes of 0.3-2 m strewn over a 100 m x 100 m field.
feint::world::Scene clutterScene(int boxes) {
    nlohmann::json doc = {{"format", "feint-scene"},
                          {"version", 1},
                          {"name", "clutter_" + std::to_string(boxes)},
                          {"bounds", {{"min", {-50, -50}}, {"max", {50, 50}}}},
                          {"objects", nlohmann::json::array()},
                          {"spawns", {{{"name", "start"}, {"position", {0, 0}}}}}};
    std::mt19937 rng(9u);
    std::uniform_real_distribution<float> pos(-49.0f, 47.0f);
    std::uniform_real_distribution<float> size(0.3f, 2.0f);
    for (int i = 0; i < boxes; ++i) {
        const float x = pos(rng);
        const float z = pos(rng);
        doc["objects"].push_back({{"name", "box_" + std::to_string(i)},
                                  {"kind", "static"},
                                  {"boxes",
                                   {{{"part", "body"},
                                     {"min", {x, 0.0, z}},
                                     {"max", {x + size(rng), size(rng), z + size(rng)}}}}}});
    }
    return feint::world::Scene::parse(doc, "generated clutter scene");
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"feint-bench-world: world query throughput on a scene"};
    std::vector<std::string> scene_paths = {std::string(FEINT_SCENARIOS_DIR) + "/scenes/arena.json",
                                            std::string(FEINT_SCENARIOS_DIR) + "/scenes/maze.json"};
    std::string library_path = std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json";
    int queries = 2000000;
    int clip_checks = 200000;
    int sweeps = 2000000;
    int clutter = 1000;
    app.add_option("--scene", scene_paths, "Scene files (default: the arena and the maze)");
    app.add_option("--library", library_path, "Motion library (synthetic when absent)");
    app.add_option("--queries", queries, "Box queries per method");
    app.add_option("--clip-checks", clip_checks, "Whole-clip checks per method");
    app.add_option("--sweeps", sweeps, "Rocket sweeps");
    app.add_option("--clutter", clutter,
                   "Boxes of a generated 100 m x 100 m scene benchmarked last (0: none)");
    CLI11_PARSE(app, argc, argv);

    try {
        const bool have_library = std::filesystem::exists(library_path);
        const feint::motion::MotionLibrary library =
            have_library ? feint::motion::loadMotionLibrary(library_path)
                         : feint::test::syntheticLibrary();
        const feint::world::ClipVolumes volumes(library);
        std::vector<feint::world::Scene> scenes;
        for (const std::string& scene_path : scene_paths) {
            scenes.push_back(feint::world::Scene::load(scene_path));
        }
        if (clutter > 0) {
            scenes.push_back(clutterScene(clutter));
        }
        for (const feint::world::Scene& scene : scenes) {
            std::printf("\nscene %s: %zu static boxes, %zu moving objects; library: %s\n",
                        scene.name().c_str(), scene.staticBoxes().size(),
                        scene.movingObjects().size(),
                        have_library ? library_path.c_str() : "synthetic (default.json absent)");

            const auto& b = scene.bounds();
            std::mt19937 rng(1u);
            std::uniform_real_distribution<float> px(b.min.x, b.max.x);
            std::uniform_real_distribution<float> pz(b.min.y, b.max.y);
            std::uniform_real_distribution<float> size(0.05f, 0.4f);
            std::vector<feint::motion::Aabb> boxes;
            for (int i = 0; i < 4096; ++i) {
                const glm::vec3 lo{px(rng), size(rng) * 4.0f, pz(rng)};
                boxes.push_back({lo, lo + glm::vec3(size(rng), size(rng), size(rng))});
            }

            // 1. Box queries: the avatar's part-box size against the static boxes.
            auto t0 = Clock::now();
            std::size_t hits = 0;
            for (int i = 0; i < queries; ++i) {
                hits += scene.overlapsStatic(boxes[static_cast<std::size_t>(i) & 4095u]) ? 1 : 0;
            }
            const double grid_s = secondsSince(t0);
            t0 = Clock::now();
            std::size_t hits_brute = 0;
            for (int i = 0; i < queries; ++i) {
                const auto& q = boxes[static_cast<std::size_t>(i) & 4095u];
                bool any = false;
                for (const auto& s : scene.staticBoxes()) {
                    if (s.box.overlaps(q)) {
                        any = true;
                        break;
                    }
                }
                hits_brute += any ? 1 : 0;
            }
            const double brute_s = secondsSince(t0);
            std::printf(
                "box queries: broadphase %.2f M/s, brute force %.2f M/s (%zu vs %zu hits)\n",
                queries / grid_s / 1e6, queries / brute_s / 1e6, hits, hits_brute);

            // 2. Whole-clip checks: every clip, random placements and times.
            std::uniform_real_distribution<float> yaw(-3.14159f, 3.14159f);
            std::uniform_real_distribution<double> time(0.0, 30.0);
            struct Query {
                int clip;
                feint::motion::Placement p;
                double t;
            };
            std::vector<Query> qs;
            for (int i = 0; i < 4096; ++i) {
                qs.push_back({1 + static_cast<int>(rng() % library.clips().size()),
                              {{px(rng), pz(rng)}, yaw(rng)},
                              time(rng)});
            }
            t0 = Clock::now();
            std::size_t collided = 0;
            for (int i = 0; i < clip_checks; ++i) {
                const Query& q = qs[static_cast<std::size_t>(i) & 4095u];
                collided += feint::world::firstCollidingFrame(scene, volumes, q.clip, q.p, q.t, 0,
                                                              volumes.frameCount(q.clip))
                                ? 1
                                : 0;
            }
            const double fast_s = secondsSince(t0);
            const int brute_checks = std::max(1, clip_checks / 20);
            t0 = Clock::now();
            std::size_t collided_brute = 0;
            for (int i = 0; i < brute_checks; ++i) {
                const Query& q = qs[static_cast<std::size_t>(i) & 4095u];
                collided_brute +=
                    feint::world::firstCollidingFrameBruteForce(scene, volumes, q.clip, q.p, q.t, 0,
                                                                volumes.frameCount(q.clip))
                        ? 1
                        : 0;
            }
            const double slow_s = secondsSince(t0);
            std::printf(
                "whole-clip checks: %.0f /s with early rejects (%.1f%% collide), %.0f /s brute "
                "force\n",
                clip_checks / fast_s, 100.0 * collided / clip_checks, brute_checks / slow_s);

            // 3. Rocket sweeps: one 1/60 s step of a 30 m/s rocket against the scene and an
            // avatar's part boxes (frame bound first, as the world does).
            std::uniform_real_distribution<float> dir(-1.0f, 1.0f);
            feint::motion::PartBoxes parts{};
            volumes.partBoxes(13 <= static_cast<int>(library.clips().size()) ? 13 : 1, 0,
                              feint::motion::Placement{}, parts);
            const feint::motion::Aabb avatar_bound =
                volumes.frameBound(1, 0, feint::motion::Placement{});
            std::vector<std::pair<glm::vec3, glm::vec3>> segs;
            for (int i = 0; i < 4096; ++i) {
                const glm::vec3 p0{px(rng) * 0.2f, 0.2f + std::fabs(dir(rng)) * 2.0f,
                                   pz(rng) * 0.2f};
                const glm::vec3 d = glm::normalize(glm::vec3(dir(rng), dir(rng) * 0.2f, dir(rng)));
                segs.emplace_back(p0, p0 + d * 0.5f);
            }
            t0 = Clock::now();
            std::size_t rocket_hits = 0;
            for (int i = 0; i < sweeps; ++i) {
                const auto& s = segs[static_cast<std::size_t>(i) & 4095u];
                const auto c = scene.firstContact(s.first, s.second, 1.0);
                bool hit = c.has_value();
                if (feint::world::segmentHitsBox(s.first, s.second, avatar_bound)) {
                    for (const auto& part : parts) {
                        hit = hit ||
                              feint::world::segmentHitsBox(s.first, s.second, part).has_value();
                    }
                }
                rocket_hits += hit ? 1 : 0;
            }
            const double sweep_s = secondsSince(t0);
            std::printf("rocket sweeps: %.2f M/s (%.1f%% hit something)\n", sweeps / sweep_s / 1e6,
                        100.0 * rocket_hits / sweeps);
            g_sink = hits + hits_brute + collided + collided_brute + rocket_hits;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}
