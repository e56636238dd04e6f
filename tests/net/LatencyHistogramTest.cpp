#include "net/LatencyHistogram.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using feint::net::LatencyHistogram;

TEST_CASE("LatencyHistogram: nearest-rank percentiles within one 1% bin") {
    LatencyHistogram h;
    CHECK(h.percentile(0.99) == 0.0);
    for (int i = 1; i <= 1000; ++i) {
        h.add(i * 0.1);  // 0.1 .. 100 ms
    }
    CHECK(h.count() == 1000);
    CHECK(h.max() == Approx(100.0));
    for (const double p : {0.01, 0.5, 0.9, 0.99}) {
        INFO("p " << p);
        const double exact = std::ceil(p * 1000) * 0.1;
        CHECK(h.percentile(p) >= exact * 0.999);
        CHECK(h.percentile(p) <= exact * 1.0101);
    }
    CHECK(h.percentile(1.0) == Approx(100.0));  // capped at the largest
    CHECK(h.percentile(0.0) <= 0.1 * 1.0101);
}

TEST_CASE("LatencyHistogram: the whole run counts, not its first million ticks") {
    LatencyHistogram h;
    for (int i = 0; i < 1200000; ++i) {
        h.add(2.0);
    }
    CHECK(h.percentile(0.99) <= 2.0 * 1.0101);
    // A slow stretch late in the run: 3% of all ticks at 90 ms.
    for (int i = 0; i < 40000; ++i) {
        h.add(90.0);
    }
    CHECK(h.percentile(0.99) == Approx(90.0).epsilon(0.011));
    CHECK(h.percentile(0.50) <= 2.0 * 1.0101);
}

TEST_CASE("LatencyHistogram: odd durations are held, not lost") {
    LatencyHistogram h;
    h.add(-5.0);
    h.add(std::numeric_limits<double>::quiet_NaN());
    h.add(std::numeric_limits<double>::infinity());
    h.add(0.0000001);
    h.add(5.0e9);  // beyond the last bin: counted there
    CHECK(h.count() == 5);
    CHECK(h.percentile(0.6) <= 0.001);
    CHECK(h.percentile(1.0) == Approx(5.0e9));
}
