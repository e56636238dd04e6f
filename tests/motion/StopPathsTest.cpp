#include "DefaultLibraryFixture.h"

#include "motion/MotionGraph.h"
#include "motion/StopPaths.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using namespace feint::motion;
using feint::motion::test::defaultLibrary;

TEST_CASE(
    "StopPaths: every clip of the default library stops the quickest way, standing or lying") {
    const MotionLibrary& lib = defaultLibrary();
    const StopPaths stops(lib);
    int resting = 0;
    for (const Clip& clip : lib.clips()) {
        INFO(clip.name);
        resting += stops.rests(clip.id) ? 1 : 0;
        REQUIRE(stops.reachesRest(clip.id));
        if (stops.rests(clip.id)) {
            // Standing, on hands and knees, knocked out.
            CHECK((clip.name == "Stand" || clip.name == "Craw" || clip.name == "Lie"));
            CHECK(stops.next(clip.id) == clip.id);
            CHECK(stops.secondsToRest(clip.id) == 0.0);
            continue;
        }
        // Its way begins with a successor, and its seconds are its own plus the rest of the way.
        const int next = stops.next(clip.id);
        CHECK(std::find(clip.next.begin(), clip.next.end(), next) != clip.next.end());
        CHECK(stops.secondsToRest(clip.id) ==
              Approx(lib.advanceSeconds(clip.id) + stops.secondsToRest(next)));
        // And no successor begins a quicker one.
        for (const int s : clip.next) {
            CHECK(stops.secondsToRest(clip.id) <=
                  lib.advanceSeconds(clip.id) + stops.secondsToRest(s) + 1e-9);
        }
    }
    CHECK(resting == 3);
    // A walk stops through its stop clip; a crawl stops where it lies.
    const auto id = [&](const std::string& name) {
        for (const Clip& c : lib.clips()) {
            if (c.name == name) {
                return c.id;
            }
        }
        return 0;
    };
    CHECK(stops.next(id("Walk forward 1")) == id("Walk_forward1 to Stop"));
    CHECK(stops.next(id("Craw forward")) == id("Craw"));
    CHECK(stops.next(id("Turn left in place")) == id("Stand"));
    // A knocked-out avatar lies where it fell: its way never leaves the knockout clips.
    CHECK(stops.next(id("Collapse")) == id("Lie"));
    for (const Clip& clip : lib.clips()) {
        INFO(clip.name);
        CHECK(lib.clip(stops.next(clip.id)).knockout == clip.knockout);
    }
}

TEST_CASE("StopPaths: a warps graph's pieces stop through pieces played as recorded or warped") {
    MotionGraphSettings settings;
    settings.kind = MotionGraphKind::Warps;
    const MotionGraph graph(defaultLibrary(), settings);
    const MotionLibrary& pieces = graph.pieces();
    const StopPaths stops(pieces);
    int resting = 0;
    for (const Clip& clip : pieces.clips()) {
        REQUIRE(stops.reachesRest(clip.id));
        resting += stops.rests(clip.id) ? 1 : 0;
        // Following next() reaches rest within the seconds it says.
        int c = clip.id;
        double seconds = 0.0;
        for (int guard = 0; guard < 100 && !stops.rests(c); ++guard) {
            seconds += pieces.advanceSeconds(c);
            c = stops.next(c);
        }
        CHECK(stops.rests(c));
        CHECK(seconds == Approx(stops.secondsToRest(clip.id)));
    }
    CHECK(resting >= 1);
}
