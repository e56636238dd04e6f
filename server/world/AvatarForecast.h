#pragma once

#include "motion/Aabb.h"
#include "motion/MotionSegment.h"
#include "motion/Placement.h"
#include "world/World.h"

#include <cstdint>
#include <vector>

namespace feint::world {

/// Where the avatars' committed motion takes their bodies over the next horizon_s seconds,
/// taken from the world once a tick and then read by every tree that avoids them (many
/// threads): for each avatar, the segments it plays over the horizon, with their placements
/// prepared, and boxes holding every part box over each of kSlots equal spans of it. Avatars
/// are indexed as in the `avatars` it was built from (the order of world::AvatarGrid). A tree
/// tests a neighbour's span box first and places the neighbour's frames only where that box
/// meets its own, so most neighbours cost one box test.
class AvatarForecast {
  public:
    static constexpr int kSlots = 8;

    /// What plays for one avatar at a time: the clip, its unblended frame and its placement.
    struct Sample {
        int clip = 0;
        int frame = 0;
        const motion::PlacementTransform* placement = nullptr;
    };

    /// The motion of `avatars` over [t_s, t_s + horizon_s].
    void build(const World& world, const std::vector<AvatarHandle>& avatars, double t_s,
               double horizon_s);

    std::size_t size() const { return m_first.empty() ? 0 : m_first.size() - 1; }
    double time() const { return m_time_s; }
    double horizon() const { return m_horizon_s; }
    /// The most any avatar's parts stray from its root's ground position at time(), on the
    /// ground, over the horizon: avatars standing further than this plus a box's reach from
    /// it cannot meet the box.
    float reach() const { return m_reach_m; }

    /// A box holding every part box of avatar i over [t0_s, t1_s] (clamped to the horizon;
    /// empty for a span outside it or an avatar gone).
    motion::Aabb bound(std::size_t i, double t0_s, double t1_s) const;
    /// What avatar i plays at t_s (within the horizon); clip 0 when it is gone.
    Sample at(std::size_t i, double t_s) const;

  private:
    struct Piece {
        double start_s = 0.0;
        int clip = 0;
        motion::PlacementTransform placement{motion::Placement{}};
    };
    int slotOf(double t_s) const;

    double m_time_s = 0.0;
    double m_horizon_s = 0.0;
    float m_reach_m = 0.0f;
    const motion::MotionLibrary* m_library = nullptr;
    std::vector<Piece> m_pieces;         ///< every avatar's, one after another
    std::vector<std::uint32_t> m_first;  ///< avatar i's pieces: [m_first[i], m_first[i + 1])
    std::vector<motion::Aabb> m_slots;   ///< avatar i's span boxes: [i * kSlots, (i + 1) * kSlots)
    std::vector<motion::MotionSegment> m_scratch;
};

}  // namespace feint::world
