#include "world/AvatarGrid.h"

#include <algorithm>
#include <cmath>

namespace feint::world {

std::pair<int, int> AvatarGrid::cellOf(const glm::vec2& p) {
    return {static_cast<int>(std::floor(p.x / kCellM)), static_cast<int>(std::floor(p.y / kCellM))};
}

AvatarGrid::Cells::const_iterator AvatarGrid::lowerBound(std::int64_t k) const {
    return std::lower_bound(m_cells.begin(), m_cells.end(),
                            std::pair<std::int64_t, std::size_t>{k, 0});
}

void AvatarGrid::build(const World& world, const std::vector<AvatarHandle>& avatars, double t_s) {
    m_time_s = t_s;
    m_avatars = avatars;
    m_positions.assign(avatars.size(), glm::vec2(0.0f));
    m_cells.clear();
    for (std::size_t i = 0; i < avatars.size(); ++i) {
        const std::optional<MotionSample> s = world.sampleMotion(avatars[i], t_s);
        if (!s) {
            continue;
        }
        const motion::Clip& clip = world.library().clip(s->segment.clip);
        m_positions[i] =
            s->segment.placement.compose(clip.ground[static_cast<std::size_t>(s->frame)]).position;
        const auto [cx, cz] = cellOf(m_positions[i]);
        m_cells.push_back({key(cx, cz), i});
    }
    std::sort(m_cells.begin(), m_cells.end());
}

}  // namespace feint::world
