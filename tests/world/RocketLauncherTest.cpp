#include "world/RocketLauncher.h"

#include "WorldFixture.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

using feint::motion::Placement;
using feint::world::AvatarHandle;
using feint::world::RocketLauncher;
using feint::world::RocketLauncherSettings;
using feint::world::Scene;
using feint::world::World;
using feint::world::WorldEvent;
using feint::world::WorldEventKind;

namespace {

struct Tally {
    int launched = 0;
    int hit = 0;
    int other = 0;
};

// Fires at an avatar that only stands for `seconds`, then lets every rocket end.
Tally standAndShoot(RocketLauncherSettings settings, double seconds, World& world,
                    AvatarHandle avatar) {
    RocketLauncher launcher(settings);
    Tally t;
    const double dt = 1.0 / 60.0;
    while (world.time() < seconds + 10.0) {
        for (const AvatarHandle h : world.avatarsNeedingSegment(dt)) {
            world.appendSegment(h, 13);
        }
        if (world.time() < seconds) {
            launcher.update(world, avatar);
        }
        world.step(dt);
        for (const WorldEvent& e : world.drainEvents()) {
            t.launched += e.kind == WorldEventKind::RocketLaunched ? 1 : 0;
            t.hit += e.kind == WorldEventKind::RocketHit ? 1 : 0;
            t.other +=
                e.kind == WorldEventKind::RocketExploded || e.kind == WorldEventKind::RocketExpired
                    ? 1
                    : 0;
        }
    }
    return t;
}

}  // namespace

TEST_CASE("RocketLauncher: against an avatar that only stands, every rocket hits") {
    const Scene field = feint::test::shippedScene("open_field");
    for (double pitch : {0.0, 30.0, 60.0}) {
        for (double speed : {10.0, 25.0, 40.0}) {
            INFO("pitch " << pitch << " speed " << speed);
            World world(field, feint::test::library(), feint::test::volumes());
            const AvatarHandle a = *world.spawnAvatar(Placement{}, 13);
            RocketLauncherSettings s;
            s.pitch_deg = pitch;
            s.speed_mps = speed;
            s.dist_m = 30.0;
            s.max_alive = 20;
            s.seed = static_cast<std::uint32_t>(pitch * 100 + speed);
            const Tally t = standAndShoot(s, 10.0, world, a);
            CHECK(t.launched > 30);
            CHECK(t.hit == t.launched);
            CHECK(t.other == 0);
        }
    }
    // Random pitch too.
    World world(field, feint::test::library(), feint::test::volumes());
    const AvatarHandle a = *world.spawnAvatar(Placement{}, 13);
    RocketLauncherSettings s;
    s.pitch_deg.reset();
    s.max_alive = 15;
    const Tally t = standAndShoot(s, 10.0, world, a);
    CHECK(t.launched > 30);
    CHECK(t.hit == t.launched);
}

namespace {

// Rockets launched at an avatar that walks 2 -> 3 -> 2 ... for 8 s, and how many hit it.
std::pair<int, int> shootWalker(bool lead) {
    const Scene field = feint::test::shippedScene("open_field");
    World world(field, feint::test::library(), feint::test::volumes());
    const AvatarHandle a = *world.spawnAvatar(Placement{}, 2);
    RocketLauncherSettings s;
    s.speed_mps = 20.0;
    s.max_alive = 5;
    s.lead = lead;
    RocketLauncher launcher(s);
    int launched = 0;
    int hit = 0;
    const double dt = 1.0 / 60.0;
    while (world.time() < 12.0) {
        for (const AvatarHandle h : world.avatarsNeedingSegment(dt)) {
            world.appendSegment(h, world.avatar(h)->segments.back().clip == 2 ? 3 : 2);
        }
        if (world.time() < 8.0) {
            launcher.update(world, a);
        }
        world.step(dt);
        for (const WorldEvent& e : world.drainEvents()) {
            launched += e.kind == WorldEventKind::RocketLaunched ? 1 : 0;
            hit += e.kind == WorldEventKind::RocketHit ? 1 : 0;
        }
    }
    return {launched, hit};
}

}  // namespace

TEST_CASE("RocketLauncher: leading, it aims where the walking avatar's motion takes it") {
    const auto [launched, hit] = shootWalker(true);
    CHECK(launched > 10);
    CHECK(hit == launched);
}

TEST_CASE("RocketLauncher: by default it aims where the avatar is at launch, as the thesis") {
    // A walker (about 0.9 m/s) is 1.4 m on by the time a 1.5 s rocket arrives: most miss.
    const auto [launched, hit] = shootWalker(false);
    CHECK(launched > 10);
    CHECK(hit * 4 < launched);
}

TEST_CASE("RocketLauncher: yaw in steps of 20 degrees, interval and cap respected") {
    const Scene field = feint::test::shippedScene("open_field");
    World world(field, feint::test::library(), feint::test::volumes());
    const AvatarHandle a = *world.spawnAvatar(Placement{}, 13);
    RocketLauncherSettings s;
    s.max_alive = 3;
    s.min_interval_s = 0.1;
    s.seed = 3;
    RocketLauncher launcher(s);
    std::set<int> yaws;
    double last_launch = -1.0;
    const double dt = 1.0 / 120.0;
    for (int i = 0; i < 6000; ++i) {
        for (const AvatarHandle h : world.avatarsNeedingSegment(dt)) {
            world.appendSegment(h, 13);
        }
        if (const auto r = launcher.update(world, a)) {
            const auto* rocket = world.rocket(*r);
            REQUIRE(rocket != nullptr);
            // Direction from the aim point to the launch point is -velocity.
            const double yaw =
                std::atan2(-rocket->velocity.x, -rocket->velocity.z) * 180.0 / 3.14159265358979;
            const double wrapped = std::fmod(yaw + 360.0, 360.0);
            const int step = static_cast<int>(std::lround(wrapped / 20.0)) % 18;
            CHECK(std::fabs(wrapped - step * 20.0) < 0.01);
            yaws.insert(step);
            CHECK(world.time() - last_launch >= 0.1 - 1e-9);
            last_launch = world.time();
            CHECK(glm::length(rocket->velocity) == Approx(20.0f));
        }
        CHECK(world.rocketsAlive(s.shooter) <= 3);
        world.step(dt);
        world.drainEvents();
    }
    CHECK(yaws.size() == 18);
    CHECK(launcher.launched() > 100);
}

TEST_CASE(
    "RocketLauncher: launchers that share a shooter share its cap, and each may have its own") {
    const Scene field = feint::test::shippedScene("open_field");
    // The most rockets in flight at once over 10 s, three launchers at three standing avatars.
    const auto flying = [&](int max_alive, int max_alive_each) {
        World world(field, feint::test::library(), feint::test::volumes());
        std::vector<AvatarHandle> avatars;
        for (int i = 0; i < 3; ++i) {
            avatars.push_back(
                *world.spawnAvatar(Placement{{4.0f * static_cast<float>(i), 0.0f}, 0.0f}, 13));
        }
        std::vector<RocketLauncher> launchers;
        for (std::uint32_t i = 0; i < 3; ++i) {
            RocketLauncherSettings s;
            s.max_alive = max_alive;
            s.max_alive_each = max_alive_each;
            s.min_interval_s = 0.1;
            s.seed = 10 + i;
            s.shooter = -2;
            launchers.emplace_back(s);
        }
        int most = 0;
        const double dt = 1.0 / 60.0;
        for (int t = 0; t < 600; ++t) {
            for (const AvatarHandle h : world.avatarsNeedingSegment(dt)) {
                world.appendSegment(h, 13);
            }
            for (std::size_t i = 0; i < launchers.size(); ++i) {
                launchers[i].update(world, avatars[i]);
            }
            world.step(dt);
            world.drainEvents();
            most = std::max(most, world.rocketsAlive(-2));
        }
        return most;
    };
    CHECK(flying(2, 0) == 2);    // two between the three of them
    CHECK(flying(100, 1) == 3);  // one each
    CHECK(flying(100, 2) == 6);
}

TEST_CASE("RocketLauncher: staggered launchers made together fire at their own times") {
    const Scene field = feint::test::shippedScene("open_field");
    World world(field, feint::test::library(), feint::test::volumes());
    const AvatarHandle a = *world.spawnAvatar(Placement{}, 13);
    std::vector<RocketLauncher> launchers;
    for (std::uint32_t i = 0; i < 20; ++i) {
        RocketLauncherSettings s;
        s.min_interval_s = 3.0;
        s.max_alive = 1000;
        s.max_alive_each = 1;
        s.seed = 100 + i;
        s.stagger = true;
        launchers.emplace_back(s);
    }
    std::set<int> launch_ticks;
    const double dt = 1.0 / 60.0;
    for (int t = 0; t < 180; ++t) {
        for (const AvatarHandle h : world.avatarsNeedingSegment(dt)) {
            world.appendSegment(h, 13);
        }
        for (RocketLauncher& l : launchers) {
            if (l.update(world, a)) {
                CHECK(world.time() < 3.0);  // each within its first interval
                launch_ticks.insert(t);
            }
        }
        world.step(dt);
        world.drainEvents();
    }
    int launched = 0;
    for (const RocketLauncher& l : launchers) {
        launched += l.launched();
    }
    CHECK(launched == 20);
    CHECK(launch_ticks.size() >= 15);  // spread over the interval, not all in the first tick
}
