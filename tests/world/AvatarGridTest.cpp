#include "world/AvatarGrid.h"

#include "WorldFixture.h"
#include "world/World.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

using feint::motion::Placement;
using feint::world::AvatarGrid;
using feint::world::AvatarHandle;
using feint::world::Scene;
using feint::world::World;
using feint::world::WorldSettings;

namespace {

/// Every avatar of the grid within radius of p, by looking at each of them.
std::vector<std::size_t> nearByLooking(const AvatarGrid& grid, const glm::vec2& p, float radius) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < grid.size(); ++i) {
        const glm::vec2 d = grid.position(i) - p;
        if (d.x * d.x + d.y * d.y <= radius * radius) {
            out.push_back(i);
        }
    }
    return out;
}

}  // namespace

TEST_CASE("AvatarGrid: the avatars near a point are those a look at every avatar finds") {
    const Scene scene = Scene::parse(feint::test::minimalSceneDocument(), "empty");
    // A packed crowd, and one spread so thin (and so far) that its cells must widen.
    const float spread = GENERATE(20.0f, 5000.0f);
    WorldSettings settings;
    settings.max_avatars = 400;
    World world(scene, feint::test::library(), feint::test::volumes(), settings);
    std::mt19937 rng(7u);
    std::uniform_real_distribution<float> coord(-spread, spread);
    std::vector<AvatarHandle> avatars;
    for (int k = 0; k < 300; ++k) {
        Placement p;
        p.position = {coord(rng), coord(rng)};
        avatars.push_back(*world.spawnAvatar(p, 13));
    }
    // One gone: it is in no answer.
    REQUIRE(world.removeAvatar(avatars[5]));
    AvatarGrid grid;
    grid.build(world, avatars, world.time());
    REQUIRE(grid.size() == avatars.size());
    CHECK(grid.cellSize() >= AvatarGrid::kCellM);
    CHECK((spread > 1000.0f) == (grid.cellSize() > AvatarGrid::kCellM));
    for (int q = 0; q < 200; ++q) {
        const glm::vec2 p{coord(rng) * 1.2f, coord(rng) * 1.2f};
        const float radius = std::uniform_real_distribution<float>(0.0f, spread * 0.3f)(rng);
        std::vector<std::size_t> found;
        grid.forEachNear(p, radius, [&](std::size_t i) { found.push_back(i); });
        std::sort(found.begin(), found.end());
        std::vector<std::size_t> expected = nearByLooking(grid, p, radius);
        expected.erase(std::remove(expected.begin(), expected.end(), std::size_t{5}),
                       expected.end());
        REQUIRE(found == expected);
    }
}
