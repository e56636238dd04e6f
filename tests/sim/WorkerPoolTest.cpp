#include "sim/WorkerPool.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <vector>

using feint::sim::WorkerPool;

TEST_CASE("WorkerPool: every index runs exactly once, loop after loop") {
    for (std::size_t threads : {0u, 1u, 3u}) {
        WorkerPool pool(threads);
        for (int round = 0; round < 50; ++round) {
            std::vector<std::atomic<int>> seen(97);
            pool.run(seen.size(), [&](std::size_t i) { seen[i].fetch_add(1); });
            for (const auto& s : seen) {
                REQUIRE(s.load() == 1);
            }
        }
        pool.run(0, [](std::size_t) { FAIL("no index to run"); });
    }
}
