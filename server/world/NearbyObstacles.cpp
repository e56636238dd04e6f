#include "world/NearbyObstacles.h"

#include "world/Scene.h"

namespace feint::world {

void NearbyObstacles::gather(const Scene& scene, const motion::Aabb& region) {
    m_region = region;
    m_statics.clear();
    m_movers.clear();
    scene.broadphase().query(region, m_statics);
    const std::vector<MovingObject>& moving = scene.movingObjects();
    for (std::size_t i = 0; i < moving.size(); ++i) {
        if (moving[i].sweptBound().overlaps(region)) {
            m_movers.push_back(static_cast<int>(i));
        }
    }
}

}  // namespace feint::world
