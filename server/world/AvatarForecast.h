#pragma once

#include "motion/Aabb.h"
#include "motion/MotionSegment.h"
#include "motion/Placement.h"
#include "world/World.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace feint::world {

/// Where the avatars' committed motion takes their bodies over the next horizon_s seconds,
/// kept for every tree that avoids them (read by many threads): for each avatar, the segments
/// it plays, with their placements prepared, and boxes holding every part box over each of
/// kSlots equal spans of its window. Avatars are indexed as in the `avatars` it was built from
/// (the order of world::AvatarGrid). A tree tests a neighbour's span box first and places the
/// neighbour's frames only where that box meets its own, so most neighbours cost one box test.
///
/// An avatar's window reaches kSlackS beyond the horizon, and it is taken again only when the
/// avatar has committed since (its motion past its queue changed), it is a new avatar, or the
/// horizon has moved past the window's end: an avatar that commits every second is taken about
/// once a second, not every tick.
class AvatarForecast {
  public:
    static constexpr int kSlots = 8;
    /// How far beyond the horizon an avatar's window reaches when it is taken (seconds).
    static constexpr double kSlackS = 0.5;
    /// Segments kept an avatar: a window of 2.5 s holds 25 of the shortest pieces (0.1 s); were
    /// there more, the later ones' frames are in the span boxes but not sampled (at()).
    static constexpr std::size_t kMaxPieces = 32;

    /// What plays for one avatar at a time: the clip, its unblended frame and its placement.
    struct Sample {
        int clip = 0;
        int frame = 0;
        const motion::PlacementTransform* placement = nullptr;
    };

    /// Runs body(i) for every i in [0, count), on any threads, returning when all are done.
    using ParallelFor =
        std::function<void(std::size_t count, const std::function<void(std::size_t)>& body)>;

    /// The motion of `avatars` over [t_s, t_s + horizon_s]: what is kept of each avatar, and
    /// the others taken again, each on its own (through `each` when given, a worker pool).
    void build(const World& world, const std::vector<AvatarHandle>& avatars, double t_s,
               double horizon_s, const ParallelFor& each = {});

    std::size_t size() const { return m_avatars.size(); }
    double time() const { return m_time_s; }
    double horizon() const { return m_horizon_s; }
    /// The most any avatar's parts stray from its root's ground position at time(), on the
    /// ground, over its window: avatars standing further than this plus a box's reach from it
    /// cannot meet the box.
    float reach() const { return m_reach_m; }
    /// Avatars taken again by the last build (the work a test can bound).
    std::size_t taken() const { return m_taken; }

    /// A box holding every part box of avatar i over [t0_s, t1_s] (clamped to its window;
    /// empty for a span outside the horizon or an avatar gone).
    motion::Aabb bound(std::size_t i, double t0_s, double t1_s) const;
    /// What avatar i plays at t_s (within the horizon); clip 0 when it is gone.
    Sample at(std::size_t i, double t_s) const;
    /// When avatar i's committed motion ends: its queue's last clip's successor is due then,
    /// and what plays after it is that clip played on (World::sampleMotion's prediction).
    double committedUntil(std::size_t i) const { return m_windows[i].committed_until_s; }

  private:
    struct Piece {
        double start_s = 0.0;
        int clip = 0;
        motion::PlacementTransform placement{motion::Placement{}};
    };
    /// One avatar's window: when it was taken, what it holds.
    struct Window {
        AvatarHandle avatar;
        std::uint64_t committed = 0;  ///< the avatar's segments_committed when taken
        double from_s = 0.0;
        double until_s = -1.0;  ///< before from_s: nothing taken
        double committed_until_s = -1.0;
        std::uint32_t pieces = 0;
        motion::Aabb box = motion::Aabb::empty();  ///< every span's
    };
    int slotOf(const Window& w, double t_s) const;
    /// Takes avatar i's motion over [time(), time() + horizon + kSlackS].
    void take(std::size_t i, const World& world, AvatarHandle avatar,
              std::vector<motion::MotionSegment>& scratch);
    /// How far avatar i's parts stray over its window from where it stands at time().
    float strays(std::size_t i) const;

    double m_time_s = 0.0;
    double m_horizon_s = 0.0;
    float m_reach_m = 0.0f;
    std::size_t m_taken = 0;
    const motion::MotionLibrary* m_library = nullptr;
    std::vector<AvatarHandle> m_avatars;
    std::vector<Window> m_windows;
    std::vector<Piece> m_pieces;        ///< avatar i's: [i * kMaxPieces, .. + pieces)
    std::vector<motion::Aabb> m_slots;  ///< avatar i's span boxes: [i * kSlots, (i + 1) * kSlots)
    std::vector<float> m_strays;        ///< strays(i), by avatar
    std::vector<std::uint8_t> m_stale;  ///< build()'s scratch: avatar i is taken again
};

}  // namespace feint::world
