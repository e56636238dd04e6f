#include "sim/AvatarOverlaps.h"

#include "motion/MotionLibraryFile.h"
#include "world/ClipVolumes.h"
#include "world/Scene.h"

#include "TestPaths.h"

#include <catch2/catch.hpp>

#include <string>

using namespace feint;

namespace {

struct Data {
    motion::MotionLibrary library =
        motion::loadMotionLibrary(std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json");
    world::ClipVolumes volumes{library};
    world::Scene scene =
        world::Scene::load(std::string(FEINT_SCENARIOS_DIR) + "/scenes/open_field.json");
};

const Data& data() {
    static const Data d;
    return d;
}

constexpr int kStand = 13;

}  // namespace

TEST_CASE("AvatarOverlaps: avatars standing in one another overlap, apart they do not") {
    world::WorldSettings settings;
    settings.max_avatars = 8;
    world::World w(data().scene, data().library, data().volumes, settings);
    const auto a = *w.spawnAvatar({{0.0f, 0.0f}, 0.0f}, kStand);
    const auto b = *w.spawnAvatar({{0.3f, 0.0f}, 0.0f}, kStand);   // shoulder in shoulder
    const auto c = *w.spawnAvatar({{5.0f, 0.0f}, 0.0f}, kStand);   // far
    const auto d = *w.spawnAvatar({{5.0f, 1.0f}, 1.57f}, kStand);  // a metre from c: no touch
    sim::AvatarOverlaps overlaps;
    std::vector<bool> out;
    overlaps.find(w, {a, b, c, d}, 0.0, out);
    CHECK(out == std::vector<bool>{true, true, false, false});
    CHECK(overlaps.pairsTested() == 2);  // (a, b) and (c, d): the others are out of reach
}

TEST_CASE("AvatarOverlaps: the pairs tested follow the neighbours, not the crowd squared") {
    for (const int side : {10, 30}) {
        world::WorldSettings settings;
        settings.max_avatars = static_cast<std::size_t>(side * side);
        world::World w(data().scene, data().library, data().volumes, settings);
        std::vector<world::AvatarHandle> crowd;
        for (int x = 0; x < side; ++x) {
            for (int z = 0; z < side; ++z) {
                // 2 m apart: each has its 4 grid neighbours within reach, none touching.
                crowd.push_back(*w.spawnAvatar(
                    {{2.0f * static_cast<float>(x) - side, 2.0f * static_cast<float>(z) - side},
                     0.0f},
                    kStand));
            }
        }
        sim::AvatarOverlaps overlaps;
        std::vector<bool> out;
        overlaps.find(w, crowd, 0.0, out);
        CHECK(std::none_of(out.begin(), out.end(), [](bool o) { return o; }));
        // The grid's edges: 2 side (side - 1) pairs of neighbours.
        CHECK(overlaps.pairsTested() == 2 * side * (side - 1));
    }
}
