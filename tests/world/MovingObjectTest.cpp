#include "world/MovingObject.h"

#include <catch2/catch.hpp>

#include <cmath>

using feint::motion::Aabb;
using feint::world::MovingObject;

namespace {

constexpr double kPi = 3.14159265358979323846;

bool inside(const Aabb& b, const glm::vec3& p, float eps = 1e-4f) {
    return p.x >= b.min.x - eps && p.x <= b.max.x + eps && p.y >= b.min.y - eps &&
           p.y <= b.max.y + eps && p.z >= b.min.z - eps && p.z <= b.max.z + eps;
}

// One wing of 1.3 m along +X from the pivot (0, 5), 6 cm thick.
MovingObject door(double rate) {
    return MovingObject::rotating("door", {"wing"}, {{{0.0f, 0.0f, 4.97f}, {1.3f, 2.2f, 5.03f}}},
                                  {0.0f, 5.0f}, rate, 0.0, 0.2f);
}

}  // namespace

TEST_CASE("MovingObject: a turning wing is covered by its chain of boxes at every time") {
    const MovingObject d = door(kPi / 6);  // 30 deg/s
    CHECK(d.boxCount() == 7);              // 1.3 m in pieces of at most 0.2 m
    std::vector<Aabb> boxes;
    for (int step = 0; step < 240; ++step) {
        const double t = step * 0.05;
        d.boxesAt(t, boxes);
        REQUIRE(boxes.size() == d.boxCount());
        const double a = kPi / 6 * t;
        // Sample the true turned wing (corners and inner points); each lies in some box.
        for (int i = 0; i <= 26; ++i) {
            for (float across : {-0.03f, 0.0f, 0.03f}) {
                const double r = 1.3 * i / 26.0;
                // Yaw rotation of the point (r, across) about the pivot: +X -> (cos, -sin).
                const glm::vec3 p{static_cast<float>(std::cos(a) * r + std::sin(a) * across), 1.0f,
                                  static_cast<float>(5.0 - std::sin(a) * r + std::cos(a) * across)};
                bool covered = false;
                for (const Aabb& b : boxes) {
                    covered = covered || inside(b, p);
                }
                REQUIRE(covered);
            }
        }
        for (const Aabb& b : boxes) {
            REQUIRE(inside(d.sweptBound(), b.min));
            REQUIRE(inside(d.sweptBound(), b.max));
        }
    }
}

TEST_CASE("MovingObject: the chain stays tight (no box much larger than its piece)") {
    const MovingObject d = door(1.0);
    std::vector<Aabb> boxes;
    d.boxesAt(kPi / 4, boxes);  // 45 degrees: the worst case
    for (const Aabb& b : boxes) {
        CHECK(b.extent().x < 0.2f);
        CHECK(b.extent().z < 0.2f);
    }
}

TEST_CASE("MovingObject: a quarter turn later the wing points along -Z") {
    const MovingObject d = door(kPi / 2);  // 90 deg/s
    CHECK(d.overlapsAt({{0.9f, 1.0f, 4.9f}, {1.0f, 1.1f, 5.1f}}, 0.0));
    CHECK_FALSE(d.overlapsAt({{0.9f, 1.0f, 4.9f}, {1.0f, 1.1f, 5.1f}}, 1.0));
    // Positive yaw turns +X towards -Z (counter-clockwise seen from above).
    CHECK(d.overlapsAt({{-0.1f, 1.0f, 3.9f}, {0.1f, 1.1f, 4.0f}}, 1.0));
}

TEST_CASE("MovingObject: a sliding box goes to its offset and back each period") {
    const MovingObject s =
        MovingObject::sliding("crate", {"body"}, {{{0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f}}},
                              {4.0f, 0.0f, 0.0f}, 8.0, 0.0);
    std::vector<Aabb> boxes;
    s.boxesAt(0.0, boxes);
    CHECK(boxes[0].min.x == Approx(0.0f).margin(1e-6));
    s.boxesAt(4.0, boxes);
    CHECK(boxes[0].min.x == Approx(4.0f));
    s.boxesAt(8.0, boxes);
    CHECK(boxes[0].min.x == Approx(0.0f).margin(1e-5));
    s.boxesAt(2.0, boxes);
    CHECK(boxes[0].min.x == Approx(2.0f));
    CHECK(s.sweptBound().min.x == Approx(0.0f));
    CHECK(s.sweptBound().max.x == Approx(5.0f));
    const auto hit = s.firstHitAt({-1.0f, 0.5f, 0.5f}, {9.0f, 0.5f, 0.5f}, 4.0);
    REQUIRE(hit);
    CHECK(hit->first == Approx(0.5f));
}

TEST_CASE("MovingObject: over a span, every place the object passes meanwhile counts") {
    // A wing turning at 180 deg/s sweeps 6 degrees in a frame of 1/30 s. A box on the wing's
    // line halfway through the frame, 6 cm from its line at either end (the wing is 6 cm
    // thick), is clear at both ends of the span, not during it.
    const MovingObject d = door(kPi);
    const double t0 = 0.0;
    const double t1 = 1.0 / 30.0;
    const float r = 1.2f;
    const float a = static_cast<float>(kPi * 0.5 * (t1 - t0));
    const glm::vec3 p{r * std::cos(a), 1.0f, 5.0f - r * std::sin(a)};
    const Aabb small{p - glm::vec3(0.004f), p + glm::vec3(0.004f)};
    CHECK_FALSE(d.overlapsAt(small, t0));
    CHECK_FALSE(d.overlapsAt(small, t1));
    CHECK(d.overlapsAt(small, 0.5 * (t0 + t1)));
    CHECK(d.overlapsDuring(small, t0, t1));
    // Every time sampled within the span is covered by the span's boxes.
    std::vector<Aabb> during;
    std::vector<Aabb> at;
    d.boxesDuring(t0, t1, during);
    REQUIRE(during.size() == d.boxCount());
    for (int k = 0; k <= 16; ++k) {
        d.boxesAt(t0 + (t1 - t0) * k / 16.0, at);
        for (std::size_t i = 0; i < at.size(); ++i) {
            REQUIRE(inside(during[i], at[i].min, 0.0f));
            REQUIRE(inside(during[i], at[i].max, 0.0f));
        }
    }
    // Far from anywhere the wing goes in the span: clear.
    CHECK_FALSE(d.overlapsDuring({{-0.5f, 1.0f, 6.0f}, {-0.4f, 1.1f, 6.1f}}, t0, t1));
    // A slide over a span covers its whole travel meanwhile, the turning point included.
    const MovingObject s =
        MovingObject::sliding("crate", {"body"}, {{{0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f}}},
                              {4.0f, 0.0f, 0.0f}, 8.0, 0.0);
    s.boxesDuring(3.9, 4.1, during);  // the turning point (4 m) at 4.0 s
    CHECK(during[0].max.x >= 5.0f);
    // Widened both ways by no more than the path strays (about 6 mm here): it stays tight.
    CHECK(during[0].max.x <= 5.01f);
    CHECK(during[0].min.x >= 3.98f);
}
