#include "sim/AvatarOverlaps.h"

#include "SceneFixture.h"

#include <catch2/catch.hpp>

#include <functional>
#include <string>

using namespace feint;

namespace {

const world::Scene& openField() {
    static const world::Scene scene =
        world::Scene::load(std::string(FEINT_SCENARIOS_DIR) + "/scenes/open_field.json");
    return scene;
}

constexpr int kStand = 13;

}  // namespace

TEST_CASE("AvatarOverlaps: avatars standing in one another overlap, apart they do not") {
    world::WorldSettings settings;
    settings.max_avatars = 8;
    world::World w(openField(), test::defaultLibrary(), test::defaultVolumes(), settings);
    const auto a = *w.spawnAvatar({{0.0f, 0.0f}, 0.0f}, kStand);
    const auto b = *w.spawnAvatar({{0.3f, 0.0f}, 0.0f}, kStand);   // shoulder in shoulder
    const auto c = *w.spawnAvatar({{5.0f, 0.0f}, 0.0f}, kStand);   // far
    const auto d = *w.spawnAvatar({{5.0f, 1.0f}, 1.57f}, kStand);  // a metre from c: no touch
    sim::AvatarOverlaps overlaps;
    std::vector<bool> out;
    overlaps.find(w, {a, b, c, d}, 0.0, out);
    CHECK(out == std::vector<bool>{true, true, false, false});
    CHECK(overlaps.pairsTested() == 2);    // (a, b) and (c, d): the others are out of reach
    CHECK(overlaps.pairsCompared() == 1);  // only (a, b) have boxes around their parts meeting
    CHECK(overlaps.avatarsPlaced() == 2);  // so only a and b placed their 16 part boxes

    // Taken through a loop that runs the avatars in any order (a worker pool's), the same.
    const world::ParallelFor backwards = [](std::size_t n,
                                            const std::function<void(std::size_t)>& body) {
        for (std::size_t i = n; i-- > 0;) {
            body(i);
        }
    };
    std::vector<bool> again;
    overlaps.find(w, {a, b, c, d}, 0.0, again, backwards);
    CHECK(again == out);
    CHECK(overlaps.pairsTested() == 2);
    CHECK(overlaps.pairsCompared() == 1);
}

TEST_CASE("AvatarOverlaps: the pairs tested follow the neighbours, not the crowd squared") {
    for (const int side : {10, 30}) {
        world::WorldSettings settings;
        settings.max_avatars = static_cast<std::size_t>(side * side);
        world::World w(openField(), test::defaultLibrary(), test::defaultVolumes(), settings);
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
        CHECK(overlaps.pairsCompared() == 0);  // 2 m apart, no part box compared with another
        CHECK(overlaps.avatarsPlaced() == 0);  // nor placed
    }
}
