// Progress along a command (sim::ProgressWatch): an avatar is held up once it has gone less
// than the progress asked for its command's way over the time allowed.

#include "sim/ProgressWatch.h"

#include <catch2/catch.hpp>

using namespace feint;

TEST_CASE("ProgressWatch: a walker is never held up, one standing is after the time allowed") {
    sim::ProgressWatch walker(0.5f, 3.0);
    sim::ProgressWatch stander(0.5f, 3.0);
    const glm::vec2 north{0.0f, 1.0f};
    for (int t = 0; t <= 600; ++t) {  // 10 s at 60 Hz
        const double time_s = t / 60.0;
        walker.observe(time_s, {0.0f, 1.2f * static_cast<float>(time_s)}, north);
        stander.observe(time_s, {0.0f, 0.0f}, north);
        CHECK_FALSE(walker.held());
        CHECK(stander.held() == (time_s >= 3.0));
    }
}

TEST_CASE("ProgressWatch: only the command's way counts, and a reset starts the time again") {
    sim::ProgressWatch watch(0.5f, 3.0);
    const glm::vec2 north{0.0f, 1.0f};
    // Walking sideways, or back, makes no way north.
    for (int t = 0; t <= 240; ++t) {
        const double time_s = t / 60.0;
        watch.observe(
            time_s, {1.0f * static_cast<float>(time_s), -0.2f * static_cast<float>(time_s)}, north);
    }
    CHECK(watch.held());
    watch.reset();
    CHECK_FALSE(watch.held());
    watch.observe(4.0, {4.0f, -0.8f}, north);
    watch.observe(6.9, {4.0f, -0.8f}, north);
    CHECK_FALSE(watch.held());
    watch.observe(7.0, {4.0f, -0.8f}, north);
    CHECK(watch.held());
    // Half a metre north starts it over.
    watch.observe(7.5, {4.0f, -0.3f}, north);
    CHECK_FALSE(watch.held());
}
