#include "world/AvatarForecast.h"

#include <algorithm>
#include <cmath>

namespace feint::world {

void AvatarForecast::build(const World& world, const std::vector<AvatarHandle>& avatars, double t_s,
                           double horizon_s, const ParallelFor& each) {
    m_library = &world.library();
    const bool same_horizon = horizon_s == m_horizon_s;
    m_time_s = t_s;
    m_horizon_s = horizon_s;
    // Windows stay with their index while the avatar there stays the same one.
    if (avatars.size() != m_avatars.size() || !same_horizon) {
        m_windows.assign(avatars.size(), Window{});
    }
    m_avatars = avatars;
    m_pieces.resize(avatars.size() * kMaxPieces);
    m_slots.resize(avatars.size() * kSlots);
    m_strays.assign(avatars.size(), 0.0f);
    std::vector<std::uint8_t>& stale = m_stale;
    stale.assign(avatars.size(), 0);
    for (std::size_t i = 0; i < avatars.size(); ++i) {
        const Window& w = m_windows[i];
        const Avatar* a = world.avatar(avatars[i]);
        stale[i] = a == nullptr || !(w.avatar == avatars[i]) ||
                   w.committed != a->segments_committed || t_s + horizon_s > w.until_s;
    }
    const auto one = [&](std::size_t i) {
        if (stale[i] != 0) {
            std::vector<motion::MotionSegment> scratch;  // a few segments, for this avatar
            take(i, world, avatars[i], scratch);
        }
        m_strays[i] = strays(i);
    };
    if (each) {
        each(avatars.size(), one);
    } else {
        for (std::size_t i = 0; i < avatars.size(); ++i) {
            one(i);
        }
    }
    m_taken = static_cast<std::size_t>(std::count(stale.begin(), stale.end(), 1));
    m_reach_m = 0.0f;
    for (const float r : m_strays) {
        m_reach_m = std::max(m_reach_m, r);
    }
}

void AvatarForecast::take(std::size_t i, const World& world, AvatarHandle avatar,
                          std::vector<motion::MotionSegment>& scratch) {
    const motion::MotionLibrary& library = world.library();
    const ClipVolumes& volumes = world.volumes();
    Window& w = m_windows[i];
    w = Window{};
    w.avatar = avatar;
    w.from_s = m_time_s;
    w.until_s = m_time_s + m_horizon_s + kSlackS;
    motion::Aabb* slots = &m_slots[i * kSlots];
    std::fill(slots, slots + kSlots, motion::Aabb::empty());
    const Avatar* a = world.avatar(avatar);
    scratch.clear();
    if (a == nullptr || !world.motionDuring(avatar, w.from_s, w.until_s, scratch)) {
        return;
    }
    w.committed = a->segments_committed;
    w.committed_until_s =
        a->segments.back().start_time_s + library.advanceSeconds(a->segments.back().clip);
    const double slot_s = (w.until_s - w.from_s) / kSlots;
    for (std::size_t k = 0; k < scratch.size(); ++k) {
        const motion::MotionSegment& s = scratch[k];
        const motion::PlacementTransform placement(s.placement);
        if (k < kMaxPieces) {
            Piece& p = m_pieces[i * kMaxPieces + k];
            p.start_s = s.start_time_s;
            p.clip = s.clip;
            p.placement = placement;
            ++w.pieces;
        }
        // The piece plays from its start until the next one's: its frames over each span it
        // meets go into that span's box.
        const double end_s = k + 1 < scratch.size() ? scratch[k + 1].start_time_s : w.until_s;
        const double from_s = std::max(s.start_time_s, w.from_s);
        for (int slot = slotOf(w, from_s); slot < kSlots; ++slot) {
            const double lo = std::max(from_s, w.from_s + slot * slot_s);
            const double hi = std::min(end_s, w.from_s + (slot + 1) * slot_s);
            if (lo > hi) {
                break;
            }
            const int f0 = segmentFrameAt(library, s, lo);
            const int f1 = segmentFrameAt(library, s, hi);
            slots[slot].merge(volumes.clipBox(s.clip, placement, f0, f1 + 1));
        }
    }
    for (int slot = 0; slot < kSlots; ++slot) {
        w.box.merge(slots[slot]);
    }
}

float AvatarForecast::strays(std::size_t i) const {
    const Window& w = m_windows[i];
    const Sample now = at(i, m_time_s);
    if (now.clip == 0) {
        return 0.0f;
    }
    const motion::Placement& g =
        m_library->clip(now.clip).ground[static_cast<std::size_t>(now.frame)];
    const glm::vec3 at = now.placement->apply({g.position.x, 0.0f, g.position.y});
    const float dx = std::max(at.x - w.box.min.x, w.box.max.x - at.x);
    const float dz = std::max(at.z - w.box.min.z, w.box.max.z - at.z);
    return std::sqrt(dx * dx + dz * dz);
}

int AvatarForecast::slotOf(const Window& w, double t_s) const {
    const double slot_s = (w.until_s - w.from_s) / kSlots;
    const int slot = static_cast<int>(std::floor((t_s - w.from_s) / slot_s));
    return std::clamp(slot, 0, kSlots - 1);
}

motion::Aabb AvatarForecast::bound(std::size_t i, double t0_s, double t1_s) const {
    motion::Aabb out = motion::Aabb::empty();
    const Window& w = m_windows[i];
    if (w.pieces == 0 || t1_s < m_time_s || t0_s > m_time_s + m_horizon_s) {
        return out;
    }
    const int last = slotOf(w, t1_s);
    for (int slot = slotOf(w, std::max(t0_s, m_time_s)); slot <= last; ++slot) {
        out.merge(m_slots[i * kSlots + static_cast<std::size_t>(slot)]);
    }
    return out;
}

AvatarForecast::Sample AvatarForecast::at(std::size_t i, double t_s) const {
    const std::size_t first = i * kMaxPieces;
    const std::size_t last = first + m_windows[i].pieces;
    if (first == last) {
        return {};
    }
    // Few pieces an avatar (a window of clips): the last that started by t_s plays.
    std::size_t k = first;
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
