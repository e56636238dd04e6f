#include "world/AvatarForecast.h"

#include "motion/SegmentPlayback.h"
#include "world/AvatarGrid.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace feint::world {

void AvatarForecast::build(const World& world, const std::vector<AvatarHandle>& avatars, double t_s,
                           double horizon_s, const ParallelFor& each, const Planned& planned) {
    m_library = &world.library();
    m_volumes = &world.volumes();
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
        const std::vector<int>* p = m_stops != nullptr && planned ? planned(i) : nullptr;
        // A clip handed from the planned ones to the queue changes neither the sum nor the
        // motion; a new choice changes the sum. A restart (a knockout, a respawn) may not: it
        // drops the planned clips and commits one.
        const std::uint64_t committed =
            a == nullptr ? 0 : a->segments_committed + (p != nullptr ? p->size() : 0);
        stale[i] = a == nullptr || !(w.avatar == avatars[i]) || w.committed != committed ||
                   w.restarts != a->motion_restarts || t_s + horizon_s > w.until_s;
    }
    const auto one = [&](std::size_t i) {
        if (stale[i] != 0) {
            std::vector<motion::MotionSegment> scratch;  // a few segments, for this avatar
            take(i, world, avatars[i], m_stops != nullptr && planned ? planned(i) : nullptr,
                 scratch);
        }
        m_strays[i] = strays(i);
    };
    forEachIndex(each, avatars.size(), one);
    m_taken = static_cast<std::size_t>(std::count(stale.begin(), stale.end(), 1));
    m_restarted.clear();  // the grid has them where they stand now
    m_reach_m = 0.0f;
    for (const float r : m_strays) {
        m_reach_m = std::max(m_reach_m, r);
    }
}

void AvatarForecast::retake(std::size_t i, const World& world, const std::vector<int>* planned) {
    std::vector<motion::MotionSegment> scratch;
    take(i, world, m_avatars[i], planned, scratch);
    m_strays[i] = strays(i);
}

void AvatarForecast::retakeRestarted(std::size_t i, const World& world) {
    retake(i, world, nullptr);
    refreshReach();
    if (std::find(m_restarted.begin(), m_restarted.end(), i) == m_restarted.end()) {
        m_restarted.push_back(i);
    }
}

void AvatarForecast::refreshReach() {
    m_reach_m = 0.0f;
    for (const float r : m_strays) {
        m_reach_m = std::max(m_reach_m, r);
    }
}

std::optional<std::size_t> AvatarForecast::indexOf(AvatarHandle avatar, std::size_t hint) const {
    const std::size_t n = m_avatars.size();
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = (hint + k) % n;
        if (m_avatars[i] == avatar) {
            return i;
        }
    }
    return std::nullopt;
}

void AvatarForecast::appendWayToRest(const motion::MotionLibrary& library,
                                     const motion::StopPaths& stops,
                                     std::vector<motion::MotionSegment>& motion, double limit_s) {
    while (!motion.empty() && !stops.rests(motion.back().clip) &&
           stops.reachesRest(motion.back().clip) && motion.back().start_time_s < limit_s) {
        motion.push_back(
            motion::followingSegment(library, motion.back(), stops.next(motion.back().clip)));
    }
}

void AvatarForecast::reservation(const World& world, const Avatar& a,
                                 const std::vector<int>* planned, double from_s,
                                 std::vector<motion::MotionSegment>& out) const {
    const motion::MotionLibrary& library = world.library();
    const auto& queue = a.segments;
    std::size_t k = 0;
    while (k + 1 < queue.size() && queue[k + 1].start_time_s <= from_s) {
        ++k;
    }
    out.assign(queue.begin() + static_cast<std::ptrdiff_t>(k), queue.end());
    if (planned != nullptr) {
        for (const int clip : *planned) {
            out.push_back(motion::followingSegment(library, out.back(), clip));
        }
    }
    appendWayToRest(library, *m_stops, out, from_s + kMaxWindowS);
}

int AvatarForecast::frameAt(const motion::MotionSegment& s, double t_s) const {
    if (m_stops != nullptr && m_stops->rests(s.clip)) {
        // Played on in place: the clip again every advanceSeconds.
        const double period = m_library->advanceSeconds(s.clip);
        if (period > 0.0 && t_s >= s.start_time_s + period) {
            motion::MotionSegment again = s;
            again.start_time_s += period * std::floor((t_s - s.start_time_s) / period);
            return segmentFrameAt(*m_library, again, t_s);
        }
    }
    return segmentFrameAt(*m_library, s, t_s);
}

void AvatarForecast::take(std::size_t i, const World& world, AvatarHandle avatar,
                          const std::vector<int>* planned,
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
    if (a == nullptr) {
        return;
    }
    if (m_stops != nullptr) {
        reservation(world, *a, planned, w.from_s, scratch);
        // The window holds the way to rest and one round of the resting clip (past that, it
        // plays on the same).
        const motion::MotionSegment& last = scratch.back();
        w.until_s =
            std::max(w.until_s, std::min(last.start_time_s + library.advanceSeconds(last.clip),
                                         w.from_s + kMaxWindowS));
        if (m_stops->rests(last.clip) && scratch.size() <= kMaxPieces) {
            w.rest_from_s = last.start_time_s;
            w.rest_box = volumes.clipBox(last.clip, motion::PlacementTransform(last.placement), 0,
                                         library.clip(last.clip).frameCount());
        }
    } else if (!world.motionDuring(avatar, w.from_s, w.until_s, scratch)) {
        return;
    }
    w.committed = a->segments_committed + (planned != nullptr ? planned->size() : 0);
    w.restarts = a->motion_restarts;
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
            // A resting clip played on shows any of its frames.
            const bool round = m_stops != nullptr && m_stops->rests(s.clip) &&
                               hi - s.start_time_s >= library.advanceSeconds(s.clip);
            const int f0 = round ? 0 : segmentFrameAt(library, s, lo);
            const int f1 =
                round ? library.clip(s.clip).frameCount() - 1 : segmentFrameAt(library, s, hi);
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
    if (w.pieces == 0 || t1_s < m_time_s) {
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
    return {p.clip, frameAt(s, t_s), &p.placement};
}

std::optional<double> AvatarForecast::firstContact(const AvatarGrid& grid, std::size_t self,
                                                   const std::vector<motion::MotionSegment>& motion,
                                                   const std::vector<std::uint8_t>* only) const {
    if (motion.empty() || m_library == nullptr) {
        return std::nullopt;
    }
    const motion::MotionLibrary& lib = *m_library;
    const ClipVolumes& volumes = *m_volumes;
    const double dt = 1.0 / lib.fps();
    const double end_s = m_time_s + kMaxWindowS;
    // Each segment plays from its start until the next one's; the last, played on if it rests.
    const auto until = [&](std::size_t k) {
        if (k + 1 < motion.size()) {
            return motion[k + 1].start_time_s;
        }
        const motion::MotionSegment& s = motion[k];
        const bool rests = m_stops != nullptr && m_stops->rests(s.clip);
        return rests ? std::max(end_s, s.start_time_s + lib.advanceSeconds(s.clip))
                     : s.start_time_s + lib.clip(s.clip).frameCount() * dt;
    };
    // The whole motion's box, and the neighbours whose windows meet it.
    std::vector<motion::PlacementTransform> placements;
    placements.reserve(motion.size());
    motion::Aabb all = motion::Aabb::empty();
    for (std::size_t k = 0; k < motion.size(); ++k) {
        placements.emplace_back(motion[k].placement);
        const int frames = lib.clip(motion[k].clip).frameCount();
        all.merge(volumes.clipBox(motion[k].clip, placements.back(), 0, frames));
    }
    const glm::vec2 center{0.5f * (all.min.x + all.max.x), 0.5f * (all.min.z + all.max.z)};
    const glm::vec2 half{0.5f * (all.max.x - all.min.x), 0.5f * (all.max.z - all.min.z)};
    std::vector<std::size_t> near;
    const auto consider = [&](std::size_t i) {
        if (i != self && i < m_windows.size() && m_windows[i].pieces > 0 &&
            m_windows[i].box.overlaps(all) && (only == nullptr || (*only)[i] != 0)) {
            near.push_back(i);
        }
    };
    grid.forEachNear(center, std::sqrt(glm::dot(half, half)) + m_reach_m, consider);
    for (const std::size_t i : m_restarted) {
        consider(i);  // perhaps far from where the grid has it
    }
    if (near.empty()) {
        return std::nullopt;
    }
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    // When this motion rests (its last clip) and a neighbour does, with boxes that do not meet,
    // nothing after both rest can meet: the neighbour is done with from then on.
    const motion::MotionSegment& last = motion.back();
    const bool rests = m_stops != nullptr && m_stops->rests(last.clip);
    const motion::Aabb rest_box =
        rests ? volumes.clipBox(last.clip, placements.back(), 0, lib.clip(last.clip).frameCount())
              : motion::Aabb::empty();
    std::vector<double> done_s(near.size(), 1e300);
    double all_done_s = -1e300;
    for (std::size_t j = 0; j < near.size(); ++j) {
        const Window& w = m_windows[near[j]];
        if (rests && w.rest_from_s < 1e299 && !rest_box.overlaps(w.rest_box)) {
            done_s[j] = std::max(last.start_time_s, w.rest_from_s);
        }
        all_done_s = std::max(all_done_s, done_s[j]);
    }
    motion::PartBoxes mine{};
    motion::PartBoxes other{};
    for (std::size_t k = 0; k < motion.size(); ++k) {
        const motion::MotionSegment& s = motion[k];
        const double to_s = until(k);
        // Its frames from the first that shows at or after time() (frames start on its grid).
        double t = s.start_time_s;
        if (t < m_time_s) {
            t += dt * std::ceil((m_time_s - t) / dt - 1e-9);
        }
        for (; t < std::min(to_s, all_done_s + dt) - 1e-9; t += dt) {
            const int f = frameAt(s, t);
            const motion::Aabb frame_box = volumes.frameBox(s.clip, f, placements[k]);
            bool placed = false;
            for (std::size_t j = 0; j < near.size(); ++j) {
                if (t > done_s[j]) {
                    continue;
                }
                const std::size_t i = near[j];
                const Window& w = m_windows[i];
                const motion::Aabb span =
                    m_slots[i * kSlots + static_cast<std::size_t>(slotOf(w, t))];
                const motion::Aabb span_end =
                    m_slots[i * kSlots + static_cast<std::size_t>(slotOf(w, t + dt))];
                if (!frame_box.overlaps(span) && !frame_box.overlaps(span_end)) {
                    continue;
                }
                // Both frames the neighbour shows while this one does (their grids differ).
                const std::array<Sample, 2> shown{at(i, t), at(i, t + dt * (1.0 - 1e-6))};
                for (std::size_t m = 0; m < shown.size(); ++m) {
                    const Sample& n = shown[m];
                    const bool again = m == 1 && n.clip == shown[0].clip &&
                                       n.frame == shown[0].frame &&
                                       n.placement == shown[0].placement;
                    if (n.clip == 0 || again) {
                        continue;
                    }
                    if (!frame_box.overlaps(volumes.frameBox(n.clip, n.frame, *n.placement))) {
                        continue;
                    }
                    if (!placed) {
                        volumes.partBoxes(s.clip, f, placements[k], mine);
                        placed = true;
                    }
                    volumes.partBoxes(n.clip, n.frame, *n.placement, other);
                    for (const motion::Aabb& a : mine) {
                        for (const motion::Aabb& b : other) {
                            if (a.overlaps(b)) {
                                return t;
                            }
                        }
                    }
                }
            }
        }
    }
    return std::nullopt;
}

}  // namespace feint::world
