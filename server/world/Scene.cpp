#include "world/Scene.h"

#include "world/SegmentHitsBox.h"

#include <glm/common.hpp>

namespace feint::world {

const SpawnPoint* Scene::spawnPoint(const std::string& name) const {
    for (const SpawnPoint& s : m_spawns) {
        if (s.name == name) {
            return &s;
        }
    }
    return nullptr;
}

const Goal* Scene::goal(const std::string& name) const {
    for (const Goal& g : m_goals) {
        if (g.name == name) {
            return &g;
        }
    }
    return nullptr;
}

const Route* Scene::route(const std::string& name) const {
    for (const Route& r : m_routes) {
        if (r.name == name) {
            return &r;
        }
    }
    return nullptr;
}

bool Scene::overlapsMoving(const motion::Aabb& box, double t_s) const {
    for (const MovingObject& m : m_moving) {
        if (m.overlapsAt(box, t_s)) {
            return true;
        }
    }
    return false;
}

bool Scene::mayOverlapMoving(const motion::Aabb& box) const {
    for (const MovingObject& m : m_moving) {
        if (m.sweptBound().overlaps(box)) {
            return true;
        }
    }
    return false;
}

std::optional<SceneContact> Scene::firstContact(const glm::vec3& p0, const glm::vec3& p1,
                                                double t_s) const {
    std::optional<SceneContact> best;
    const motion::Aabb span{glm::min(p0, p1), glm::max(p0, p1)};
    m_grid.visit(span, [&](int b) {
        const Box& box = m_static[static_cast<std::size_t>(b)];
        const std::optional<float> f = segmentHitsBox(p0, p1, box.box);
        if (f && (!best || *f < best->fraction || (*f == best->fraction && b < best->index))) {
            best = SceneContact{*f, false, b, box.object, box.part};
        }
        return false;
    });
    for (std::size_t i = 0; i < m_moving.size(); ++i) {
        const MovingObject& m = m_moving[i];
        const auto hit = m.firstHitAt(p0, p1, t_s);
        if (hit && (!best || hit->first < best->fraction)) {
            best = SceneContact{hit->first, true, static_cast<int>(i), m.name,
                                m.partOfBox(static_cast<std::size_t>(hit->second))};
        }
    }
    return best;
}

}  // namespace feint::world
