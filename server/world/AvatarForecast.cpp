#include "world/AvatarForecast.h"

#include <algorithm>
#include <cmath>

namespace feint::world {

void AvatarForecast::build(const World& world, const std::vector<AvatarHandle>& avatars, double t_s,
                           double horizon_s) {
    const motion::MotionLibrary& library = world.library();
    const ClipVolumes& volumes = world.volumes();
    m_library = &library;
    m_time_s = t_s;
    m_horizon_s = horizon_s;
    m_reach_m = 0.0f;
    m_pieces.clear();
    m_first.assign(1, 0);
    m_slots.assign(avatars.size() * kSlots, motion::Aabb::empty());
    const double slot_s = horizon_s / kSlots;
    for (std::size_t i = 0; i < avatars.size(); ++i) {
        m_scratch.clear();
        if (world.motionDuring(avatars[i], t_s, t_s + horizon_s, m_scratch)) {
            for (std::size_t k = 0; k < m_scratch.size(); ++k) {
                const motion::MotionSegment& s = m_scratch[k];
                Piece p;
                p.start_s = s.start_time_s;
                p.clip = s.clip;
                p.placement = motion::PlacementTransform(s.placement);
                m_pieces.push_back(p);
                // The piece plays from its start until the next one's: its frames over each
                // span it meets go into that span's box.
                const double end_s =
                    k + 1 < m_scratch.size() ? m_scratch[k + 1].start_time_s : t_s + horizon_s;
                const double from_s = std::max(p.start_s, t_s);
                for (int slot = slotOf(from_s); slot < kSlots; ++slot) {
                    const double a = std::max(from_s, t_s + slot * slot_s);
                    const double b = std::min(end_s, t_s + (slot + 1) * slot_s);
                    if (a > b) {
                        break;
                    }
                    const int f0 = segmentFrameAt(library, s, a);
                    const int f1 = segmentFrameAt(library, s, b);
                    m_slots[i * kSlots + static_cast<std::size_t>(slot)].merge(
                        volumes.clipBox(s.clip, p.placement, f0, f1 + 1));
                }
            }
            // How far its parts stray from where it stands now.
            const motion::MotionSegment& now = m_scratch.front();
            const motion::Clip& clip = library.clip(now.clip);
            const glm::vec2 at =
                now.placement
                    .compose(
                        clip.ground[static_cast<std::size_t>(segmentFrameAt(library, now, t_s))])
                    .position;
            motion::Aabb all = motion::Aabb::empty();
            for (int slot = 0; slot < kSlots; ++slot) {
                all.merge(m_slots[i * kSlots + static_cast<std::size_t>(slot)]);
            }
            const float dx = std::max(at.x - all.min.x, all.max.x - at.x);
            const float dz = std::max(at.y - all.min.z, all.max.z - at.y);
            m_reach_m = std::max(m_reach_m, std::sqrt(dx * dx + dz * dz));
        }
        m_first.push_back(static_cast<std::uint32_t>(m_pieces.size()));
    }
}

int AvatarForecast::slotOf(double t_s) const {
    const double slot_s = m_horizon_s / kSlots;
    const int slot = static_cast<int>(std::floor((t_s - m_time_s) / slot_s));
    return std::clamp(slot, 0, kSlots - 1);
}

motion::Aabb AvatarForecast::bound(std::size_t i, double t0_s, double t1_s) const {
    motion::Aabb out = motion::Aabb::empty();
    if (t1_s < m_time_s || t0_s > m_time_s + m_horizon_s) {
        return out;
    }
    const int last = slotOf(t1_s);
    for (int slot = slotOf(t0_s); slot <= last; ++slot) {
        out.merge(m_slots[i * kSlots + static_cast<std::size_t>(slot)]);
    }
    return out;
}

AvatarForecast::Sample AvatarForecast::at(std::size_t i, double t_s) const {
    const std::uint32_t first = m_first[i];
    const std::uint32_t last = m_first[i + 1];
    if (first == last) {
        return {};
    }
    // Few pieces an avatar (a horizon of clips): the last that started by t_s plays.
    std::uint32_t k = first;
    while (k + 1 < last && m_pieces[k + 1].start_s <= t_s) {
        ++k;
    }
    const Piece& p = m_pieces[k];
    motion::MotionSegment s;
    s.clip = p.clip;
    s.start_time_s = p.start_s;
    return {p.clip, segmentFrameAt(*m_library, s, t_s), &p.placement};
}

}  // namespace feint::world
