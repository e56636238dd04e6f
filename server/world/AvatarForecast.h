#pragma once

#include "motion/Aabb.h"
#include "motion/MotionSegment.h"
#include "motion/Placement.h"
#include "motion/StopPaths.h"
#include "world/ParallelFor.h"
#include "world/World.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace feint::world {

class AvatarGrid;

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
///
/// With stop paths (setStopPaths: PlannerSettings::avoid_avatars_reserve), an avatar's window
/// holds its reservation: its queue, the clips it has chosen but not yet handed to the world
/// (build's `planned`), then the quickest way from there to rest (motion::StopPaths) and the
/// resting clip played on for ever. That is what every avatar may assume of a neighbour past
/// what it has committed: it stops and stands. An avatar commits only motion whose own way to
/// rest keeps clear of every neighbour's reservation (firstContact), so the reservations never
/// meet, and none of the avatars walking them can meet another.
class AvatarForecast {
  public:
    static constexpr int kSlots = 16;
    /// How far beyond the horizon an avatar's window reaches when it is taken (seconds).
    static constexpr double kSlackS = 0.5;
    /// Segments kept an avatar: a window of 2.5 s holds 25 of the shortest pieces (0.1 s); were
    /// there more, the later ones' frames are in the span boxes but not sampled (at()).
    static constexpr std::size_t kMaxPieces = 96;
    /// The longest a reservation's window reaches (seconds): a flip and a way to rest fit.
    static constexpr double kMaxWindowS = 8.0;

    /// What plays for one avatar at a time: the clip, its unblended frame and its placement.
    struct Sample {
        int clip = 0;
        int frame = 0;
        const motion::PlacementTransform* placement = nullptr;
    };

    /// The clips avatar i has chosen beyond its queue, in order (nullptr: none).
    using Planned = std::function<const std::vector<int>*(std::size_t i)>;

    /// Reservations (see the class comment) when `stops` is given, built from the library the
    /// world plays; nullptr: past its queue an avatar plays its last clip on.
    void setStopPaths(const motion::StopPaths* stops) { m_stops = stops; }
    bool reserves() const { return m_stops != nullptr; }

    /// The motion of `avatars` over [t_s, t_s + horizon_s]: what is kept of each avatar, and
    /// the others taken again, each on its own (through `each` when given, a worker pool).
    /// `planned` is read only with stop paths.
    void build(const World& world, const std::vector<AvatarHandle>& avatars, double t_s,
               double horizon_s, const ParallelFor& each = {}, const Planned& planned = {});
    /// Takes avatar i's window again (after it chose more clips: `planned`, all of them). Safe
    /// on many threads at once for different avatars; reach() follows only at refreshReach().
    void retake(std::size_t i, const World& world, const std::vector<int>* planned);
    /// reach() again, after retakes.
    void refreshReach();
    /// Takes avatar i's window again after the world started its motion over outside a commit
    /// since the last build (a knockout, a respawn), with reach() again. The grid firstContact
    /// is given still has the avatar where it stood, so until the next build the avatar is a
    /// neighbour of every motion checked, wherever it stands now: the knockouts and respawns of
    /// one moment, and the commits before the next build, see each other's.
    void retakeRestarted(std::size_t i, const World& world);

    /// Avatar `avatar`'s index (as built), looked for from `hint` on; nullopt when absent.
    std::optional<std::size_t> indexOf(AvatarHandle avatar, std::size_t hint = 0) const;

    /// The first time at which `motion` (segments in order, each played until the next one
    /// starts; the last, a resting clip, played on until kMaxWindowS past time()) meets
    /// another avatar's reservation: a part box of one inside a part box of the other, at
    /// every frame of either. `self` (an index, or size() for none) is not an obstacle to
    /// itself. Exact against the overlaps the simulation counts (part boxes at unblended
    /// frames, sim::AvatarOverlaps): each frame
    /// of `motion` is compared with both frames a neighbour shows while it plays.
    /// With `only`, the neighbours i with only[i] != 0 alone are looked at. Once both this
    /// motion and a neighbour's rest, and the boxes of their resting clips' every frame do not
    /// meet, the neighbour is done with.
    std::optional<double> firstContact(const AvatarGrid& grid, std::size_t self,
                                       const std::vector<motion::MotionSegment>& motion,
                                       const std::vector<std::uint8_t>* only = nullptr) const;
    /// Appends to `motion` the quickest way from its last segment to rest, ending with one
    /// resting clip (or, when none can be reached or the way starts past limit_s, where it
    /// stops).
    static void appendWayToRest(const motion::MotionLibrary& library,
                                const motion::StopPaths& stops,
                                std::vector<motion::MotionSegment>& motion, double limit_s);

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
    /// empty for a span before time() or an avatar gone; past the window, its last span's).
    motion::Aabb bound(std::size_t i, double t0_s, double t1_s) const;
    /// What avatar i plays at t_s (within its window; past it, the last clip: a resting clip
    /// played on, another held at its last frame); clip 0 when it is gone.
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
        /// The avatar's segments_committed when taken, plus its planned clips (reservations).
        std::uint64_t committed = 0;
        std::uint64_t restarts = 0;  ///< the avatar's motion_restarts when taken
        double from_s = 0.0;
        double until_s = -1.0;  ///< before from_s: nothing taken
        double committed_until_s = -1.0;
        std::uint32_t pieces = 0;
        motion::Aabb box = motion::Aabb::empty();  ///< every span's
        /// With stop paths: from when it rests (its last piece, a resting clip; infinity when
        /// its window ends short of it), and that clip's box over all its frames there.
        double rest_from_s = 1e300;
        motion::Aabb rest_box = motion::Aabb::empty();
    };
    int slotOf(const Window& w, double t_s) const;
    /// Takes avatar i's motion over [time(), time() + horizon + kSlackS].
    void take(std::size_t i, const World& world, AvatarHandle avatar,
              const std::vector<int>* planned, std::vector<motion::MotionSegment>& scratch);
    /// The reservation's segments: the queue from the one playing at from_s, the planned clips
    /// and the way to rest.
    void reservation(const World& world, const Avatar& a, const std::vector<int>* planned,
                     double from_s, std::vector<motion::MotionSegment>& out) const;
    /// The frame a segment shows at t_s, a resting clip played on past its end.
    int frameAt(const motion::MotionSegment& s, double t_s) const;
    /// How far avatar i's parts stray over its window from where it stands at time().
    float strays(std::size_t i) const;

    double m_time_s = 0.0;
    double m_horizon_s = 0.0;
    float m_reach_m = 0.0f;
    std::size_t m_taken = 0;
    const motion::MotionLibrary* m_library = nullptr;
    const ClipVolumes* m_volumes = nullptr;
    const motion::StopPaths* m_stops = nullptr;
    std::vector<AvatarHandle> m_avatars;
    std::vector<Window> m_windows;
    std::vector<Piece> m_pieces;        ///< avatar i's: [i * kMaxPieces, .. + pieces)
    std::vector<motion::Aabb> m_slots;  ///< avatar i's span boxes: [i * kSlots, (i + 1) * kSlots)
    std::vector<float> m_strays;        ///< strays(i), by avatar
    std::vector<std::uint8_t> m_stale;  ///< build()'s scratch: avatar i is taken again
    std::vector<std::size_t> m_restarted;  ///< retakeRestarted's avatars since the last build
};

}  // namespace feint::world
