#include "bot/ClockSync.h"
#include "bot/SampleSet.h"
#include "bot/WilsonInterval.h"

#include <catch2/catch.hpp>

using namespace feint::bot;

TEST_CASE("WilsonInterval: known values and edge cases") {
    // 19 of 27: p = 0.7037; Wilson 95% = [0.5152, 0.8415].
    const ProportionInterval a = wilsonInterval(19, 27);
    CHECK(a.low == Approx(0.5152).margin(1e-4));
    CHECK(a.high == Approx(0.8415).margin(1e-4));
    // No success still has a positive upper bound: 0 of 10 gives [0, 0.2775].
    const ProportionInterval b = wilsonInterval(0, 10);
    CHECK(b.low == Approx(0.0).margin(1e-12));
    CHECK(b.high == Approx(0.2775).margin(1e-4));
    const ProportionInterval c = wilsonInterval(0, 0);
    CHECK(c.low == 0.0);
    CHECK(c.high == 1.0);
}

TEST_CASE("SampleSet: nearest-rank percentiles, merge keeps the counts") {
    SampleSet s;
    for (int i = 1; i <= 100; ++i) {
        s.add(i);
    }
    CHECK(s.percentile(0.5) == 50.0);
    CHECK(s.percentile(0.99) == 99.0);
    CHECK(s.percentile(1.0) == 100.0);
    CHECK(s.max() == 100.0);
    SampleSet small(2);
    small.add(7);
    small.add(8);
    small.add(9);  // counted, not kept
    CHECK(small.count() == 3);
    SampleSet both;
    both.merge(s);
    both.merge(small);
    CHECK(both.count() == 103);
    CHECK(SampleSet().percentile(0.5) == 0.0);
}

TEST_CASE("ClockSync: the offset of the least-delayed pong among the recent ones") {
    ClockSync c(3);
    CHECK_FALSE(c.offsetMs());
    c.addSample(0.0, 10.0, 1005.0);   // rtt 10, offset 1000
    c.addSample(20.0, 22.0, 1031.0);  // rtt 2, offset 1010
    c.addSample(40.0, 60.0, 1100.0);  // rtt 20, offset 1050
    REQUIRE(c.offsetMs());
    CHECK(*c.offsetMs() == Approx(1010.0));
    CHECK(c.bestRttMs() == Approx(2.0));
    c.addSample(80.0, 90.0, 1105.0);  // pushes out the rtt-2 sample... not yet (window 3)
    c.addSample(100.0, 110.0, 1125.0);
    CHECK(*c.offsetMs() == Approx(1020.0));  // the first rtt-10 sample of the window
}
