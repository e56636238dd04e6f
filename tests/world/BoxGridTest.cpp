#include "world/BoxGrid.h"

#include <catch2/catch.hpp>

#include <random>

using feint::motion::Aabb;
using feint::world::BoxGrid;
using feint::world::BoxGridSettings;

namespace {

Aabb randomBox(std::mt19937& rng, float field, float max_size) {
    std::uniform_real_distribution<float> pos(-field, field);
    std::uniform_real_distribution<float> size(0.01f, max_size);
    const glm::vec3 lo{pos(rng), pos(rng) * 0.05f, pos(rng)};
    return {lo, lo + glm::vec3(size(rng), size(rng), size(rng))};
}

}  // namespace

TEST_CASE("BoxGrid: queries report exactly what a linear scan finds (seeded property)") {
    std::mt19937 rng(20240611u);
    int overlaps_seen = 0;
    for (int scene = 0; scene < 200; ++scene) {
        std::uniform_int_distribution<int> count(0, 60);
        std::vector<Aabb> boxes;
        const int n = count(rng);
        const float field = scene % 3 == 0 ? 5.0f : 40.0f;
        for (int i = 0; i < n; ++i) {
            // A few very large boxes span many cells.
            boxes.push_back(randomBox(rng, field, i % 17 == 0 ? 30.0f : 3.0f));
        }
        BoxGridSettings settings;
        settings.cell_m = scene % 2 == 0 ? 2.0f : 0.5f;
        settings.max_cells_per_axis = scene % 5 == 0 ? 4 : 256;
        settings.linear_max_boxes = scene % 4 == 0 ? 32 : 0;  // the cells, mostly
        const BoxGrid grid(boxes, settings);
        for (int q = 0; q < 50; ++q) {
            // Queries partly outside the grid's extent too.
            const Aabb query = randomBox(rng, field * 1.3f, q % 7 == 0 ? 20.0f : 2.5f);
            std::vector<int> expected;
            for (std::size_t i = 0; i < boxes.size(); ++i) {
                if (boxes[i].overlaps(query)) {
                    expected.push_back(static_cast<int>(i));
                }
            }
            std::vector<int> got;
            grid.query(query, got);
            REQUIRE(got == expected);
            REQUIRE(grid.overlapsAny(query) == !expected.empty());
            overlaps_seen += expected.empty() ? 0 : 1;
        }
    }
    // The property was exercised on both answers.
    CHECK(overlaps_seen > 1000);
    CHECK(overlaps_seen < 200 * 50);
}

TEST_CASE("BoxGrid: touching boxes overlap, an empty grid finds nothing") {
    const BoxGrid grid({{{0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f}}});
    CHECK(grid.overlapsAny({{1.0f, 0.5f, 0.5f}, {2.0f, 2.0f, 2.0f}}));
    CHECK_FALSE(grid.overlapsAny({{1.001f, 0.5f, 0.5f}, {2.0f, 2.0f, 2.0f}}));
    // Same xz, above it.
    CHECK_FALSE(grid.overlapsAny({{0.2f, 1.5f, 0.2f}, {0.8f, 2.0f, 0.8f}}));
    const BoxGrid empty(std::vector<Aabb>{});
    CHECK_FALSE(empty.overlapsAny({{-1e3f, -1e3f, -1e3f}, {1e3f, 1e3f, 1e3f}}));
}
