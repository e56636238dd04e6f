// The scenes are sized for the motion library: only the intended reaction passes. Checked
// against the shipped library's actual part boxes when it exists.
#include "TestPaths.h"

#include "WorldFixture.h"
#include "motion/MotionLibraryFile.h"
#include "world/ClipVolumes.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <glm/geometric.hpp>
#include <memory>

using feint::motion::Aabb;
using feint::world::ClipVolumes;
using feint::world::Scene;

namespace {

struct Shipped {
    feint::motion::MotionLibrary library;
    ClipVolumes volumes;
    explicit Shipped(feint::motion::MotionLibrary lib)
        : library(std::move(lib)), volumes(library) {}
};

// The shipped library, or nullptr (with a warning) while it does not exist yet.
const Shipped* shipped() {
    static const std::unique_ptr<Shipped> s = []() -> std::unique_ptr<Shipped> {
        const std::string path = std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json";
        if (!std::filesystem::exists(path)) {
            return nullptr;
        }
        return std::make_unique<Shipped>(feint::motion::loadMotionLibrary(path));
    }();
    return s.get();
}

// Extent of a frame's part boxes along a ground axis (x, z) of the clip's frame.
float extentAlong(const Shipped& s, int clip, int frame, glm::vec2 axis) {
    feint::motion::PartBoxes parts{};
    s.volumes.partBoxes(clip, frame, feint::motion::Placement{}, parts);
    float lo = 1e30f;
    float hi = -1e30f;
    for (const Aabb& b : parts) {
        const glm::vec3 c = b.center();
        const glm::vec3 h = b.extent() * 0.5f;
        const float mid = c.x * axis.x + c.z * axis.y;
        const float half = std::fabs(axis.x) * h.x + std::fabs(axis.y) * h.z;
        lo = std::min(lo, mid - half);
        hi = std::max(hi, mid + half);
    }
    return hi - lo;
}

// The unit direction across a clip's travel (its ground displacement turned a quarter).
glm::vec2 acrossTravel(const feint::motion::Clip& clip) {
    const glm::vec2 d = clip.ground.back().position - clip.ground.front().position;
    const glm::vec2 u = glm::normalize(d);
    return {-u.y, u.x};
}

float highestTop(const Shipped& s, int clip, int frame) {
    feint::motion::PartBoxes parts{};
    s.volumes.partBoxes(clip, frame, feint::motion::Placement{}, parts);
    float top = -1e30f;
    for (const Aabb& b : parts) {
        top = std::max(top, b.max.y);
    }
    return top;
}

Aabb part(const Scene& scene, const std::string& object, const std::string& name) {
    for (const auto& b : scene.staticBoxes()) {
        if (b.object == object && b.part == name) {
            return b.box;
        }
    }
    FAIL("no part " << object << "/" << name);
    return {};
}

}  // namespace

TEST_CASE("Scene C: the gap is narrower than a forward walk and wider than a sideway walk") {
    const Shipped* s = shipped();
    if (s == nullptr) {
        WARN("scenarios/motions/default.json does not exist yet: sizing of scene C not checked");
        return;
    }
    const Scene c = feint::test::shippedScene("narrow_gap");
    const float gap = part(c, "box_left", "body").min.x - part(c, "box_right", "body").max.x;
    for (int clip : {2, 3}) {
        const auto& k = s->library.clip(clip);
        const glm::vec2 across = acrossTravel(k);
        for (int f = 0; f < k.frameCount(); ++f) {
            INFO("walk clip " << clip << " frame " << f);
            CHECK(extentAlong(*s, clip, f, across) > gap);
        }
    }
    for (int clip : {19, 20}) {
        const auto& k = s->library.clip(clip);
        const glm::vec2 across = acrossTravel(k);
        for (int f = 0; f < k.frameCount(); ++f) {
            INFO("sideway clip " << clip << " frame " << f);
            CHECK(extentAlong(*s, clip, f, across) < gap);
        }
    }
}

TEST_CASE("Scene D: the desk's clearance is above a crawl and below a walk") {
    const Shipped* s = shipped();
    if (s == nullptr) {
        WARN("scenarios/motions/default.json does not exist yet: sizing of scene D not checked");
        return;
    }
    const Scene d = feint::test::shippedScene("office_desk");
    const float clearance = part(d, "desk", "top").min.y;
    const auto& crawl = s->library.clip(11);
    for (int f = 0; f < crawl.frameCount(); ++f) {
        INFO("crawl frame " << f);
        CHECK(highestTop(*s, 11, f) < clearance);
    }
    for (int clip : {2, 3}) {
        for (int f = 0; f < s->library.clip(clip).frameCount(); ++f) {
            INFO("walk clip " << clip << " frame " << f);
            CHECK(highestTop(*s, clip, f) > clearance);
        }
    }
}

TEST_CASE("Scene A: no crawl fits under the table, no side-step between table and chair") {
    const Shipped* s = shipped();
    if (s == nullptr) {
        WARN("scenarios/motions/default.json does not exist yet: sizing of scene A not checked");
        return;
    }
    const Scene a = feint::test::shippedScene("table_chair");
    const float room = part(a, "table", "top").min.y - part(a, "table", "shelf").max.y;
    const float slot = part(a, "chair", "seat").min.x - part(a, "table", "top").max.x;
    const auto& crawl = s->library.clip(11);
    for (int f = 0; f < crawl.frameCount(); ++f) {
        feint::motion::PartBoxes parts{};
        s->volumes.partBoxes(11, f, feint::motion::Placement{}, parts);
        float lo = 1e30f;
        float hi = -1e30f;
        for (const Aabb& b : parts) {
            lo = std::min(lo, b.min.y);
            hi = std::max(hi, b.max.y);
        }
        CHECK(hi - lo > room);
    }
    for (int clip : {19, 20}) {
        const auto& k = s->library.clip(clip);
        for (int f = 0; f < k.frameCount(); ++f) {
            CHECK(extentAlong(*s, clip, f, acrossTravel(k)) > slot);
        }
    }
}
