#include "net/SlowConsumer.h"

#include <catch2/catch.hpp>

using feint::net::SlowConsumer;
using Verdict = SlowConsumer::Verdict;

namespace {

constexpr std::size_t kLimit = 1000;

SlowConsumer::Clock::time_point at(double seconds) {
    return SlowConsumer::Clock::time_point{} +
           std::chrono::duration_cast<SlowConsumer::Clock::duration>(
               std::chrono::duration<double>(seconds));
}

}  // namespace

TEST_CASE("SlowConsumer: a client that keeps up gets every update and is never looked at") {
    SlowConsumer c(kLimit, 5.0);
    CHECK(c.sendUpdate(0, at(0.0)));
    CHECK(c.sendUpdate(kLimit, at(1.0)));  // at the limit, not over it
    CHECK_FALSE(c.behind());
    CHECK(c.check(kLimit, at(100.0)) == Verdict::Nothing);
}

TEST_CASE("SlowConsumer: once over the limit, updates wait for a keyframe sent after it drains") {
    SlowConsumer c(kLimit, 5.0);
    CHECK_FALSE(c.sendUpdate(kLimit + 1, at(0.0)));
    CHECK(c.behind());
    // Under the limit again, but it missed one: every update waits for its keyframe.
    CHECK_FALSE(c.sendUpdate(10, at(0.1)));
    // Not drained to half the limit yet: nothing to do.
    CHECK(c.check(kLimit / 2 + 1, at(0.2)) == Verdict::Nothing);
    CHECK(c.check(kLimit / 2, at(0.3)) == Verdict::Resync);
    CHECK_FALSE(c.behind());
    CHECK_FALSE(c.sendUpdate(10, at(0.35)));  // the keyframe is asked for, not sent yet
    c.keyframeSent();
    CHECK(c.sendUpdate(10, at(0.4)));
}

TEST_CASE("SlowConsumer: a client over the limit for longer than its time is closed") {
    SlowConsumer c(kLimit, 5.0);
    CHECK_FALSE(c.sendUpdate(kLimit + 1, at(10.0)));
    CHECK_FALSE(c.sendUpdate(kLimit + 1, at(12.0)));  // still behind since 10 s
    CHECK(c.check(kLimit * 4, at(15.0)) == Verdict::Nothing);
    CHECK(c.check(kLimit * 4, at(15.01)) == Verdict::Close);
}

TEST_CASE("SlowConsumer: its time runs from when it fell behind again, not the first time") {
    SlowConsumer c(kLimit, 5.0);
    CHECK_FALSE(c.sendUpdate(kLimit + 1, at(0.0)));
    CHECK(c.check(0, at(1.0)) == Verdict::Resync);
    c.keyframeSent();
    CHECK_FALSE(c.sendUpdate(kLimit + 1, at(20.0)));
    CHECK(c.check(kLimit + 1, at(24.0)) == Verdict::Nothing);
    CHECK(c.check(kLimit + 1, at(25.5)) == Verdict::Close);
}
