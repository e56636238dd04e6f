#pragma once

#include "motion/ForwardKinematics.h"
#include "motion/MotionLibrary.h"
#include "world/Avatar.h"
#include "world/BoxGrid.h"
#include "world/ClipVolumes.h"
#include "world/HandlePool.h"
#include "world/ParallelFor.h"
#include "world/Rocket.h"
#include "world/Scene.h"
#include "world/WorldEvent.h"

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace feint::world {

/// Settings of a world; plain values with defaults.
struct WorldSettings {
    std::size_t max_avatars = 64;    ///< avatar slots (fixed at construction)
    std::size_t max_rockets = 1024;  ///< rocket slots (fixed at construction)
    double initial_health = 100.0;   ///< health of a new avatar
    double damage_per_hit = 10.0;    ///< health a rocket hit takes
    /// A rocket aimed at an avatar (by a launcher) passes through every other avatar, as if it
    /// were alone: for measuring a crowd's dodging against a lone avatar's (feint-bench-tick).
    bool rockets_hit_only_their_target = false;
};

/// Why appendSegment refused.
enum class AppendResult { Appended, StaleHandle, UnknownClip, NotASuccessor };

/// Where an avatar's committed motion puts it at a time: the segment and its unblended frame.
struct MotionSample {
    motion::MotionSegment segment;
    int frame = 0;
    bool extrapolated = false;  ///< past the committed queue: the last clip played on repeat
};

/// The unblended frame of a segment that plays at t_s: 0 before it starts, its clip's last
/// after its clip ends.
int segmentFrameAt(const motion::MotionLibrary& library, const motion::MotionSegment& segment,
                   double t_s);

/// The simulated world: a scene, avatars playing committed motion segments, rockets. Time moves
/// by step(dt); rockets are swept over each step against the scene and the avatars' part boxes
/// (the unblended frame of the segment playing at each sub-step's time), so fast rockets do not
/// tunnel. The world does not choose clips: it tells which avatars need their next segment and
/// takes it. Deterministic: the same inputs give the same hash().
class World {
  public:
    /// The scene, library and volumes must outlive the world.
    World(const Scene& scene, const motion::MotionLibrary& library, const ClipVolumes& volumes,
          WorldSettings settings = {});

    /// Simulation time (seconds) since the world began.
    double time() const { return m_time; }
    /// The scene, library, volumes and settings the world runs on.
    const Scene& scene() const { return m_scene; }
    const motion::MotionLibrary& library() const { return m_library; }
    const ClipVolumes& volumes() const { return m_volumes; }
    const WorldSettings& settings() const { return m_settings; }

    /// A new avatar playing `clip` from now at a placement; nullopt when the slots are full or
    /// the clip does not exist.
    std::optional<AvatarHandle> spawnAvatar(const motion::Placement& placement, int clip);
    /// Removes an avatar; false for a stale handle.
    bool removeAvatar(AvatarHandle avatar);
    /// The avatar of a handle, or nullptr when stale.
    const Avatar* avatar(AvatarHandle avatar) const { return m_avatars.get(avatar); }
    /// Every live avatar, in slot order.
    std::vector<AvatarHandle> avatars() const { return m_avatars.handles(); }

    /// Avatars whose last committed segment reaches its blend window (start + advanceSeconds)
    /// by time() + horizon_s: they need their next segment.
    std::vector<AvatarHandle> avatarsNeedingSegment(double horizon_s = 0.0) const;
    /// When the avatar's next segment must start: its last segment's blend window.
    std::optional<double> nextSegmentTime(AvatarHandle avatar) const;
    /// Commits the next segment: `clip` must follow the last segment's clip in the motion graph;
    /// it starts at the last segment's start + advanceSeconds, placed at its placement composed
    /// with successorPlacement.
    AppendResult appendSegment(AvatarHandle avatar, int clip);

    /// Interrupts the avatar's committed motion (a knockout's collapse): from now it plays
    /// `clip` from its frame 0 at `placement`, blended with what it played as any clip is with
    /// its predecessor; the segments queued to start later are dropped. False for a stale
    /// handle or a clip the library does not hold.
    bool restartMotion(AvatarHandle avatar, const motion::Placement& placement, int clip);
    /// Starts the avatar over (a respawn): its queue dropped, `clip` from now at `placement`
    /// with nothing to blend from, its health that of a new avatar. False as restartMotion.
    bool respawnAvatar(AvatarHandle avatar, const motion::Placement& placement, int clip);

    /// Where the avatar's committed motion has it at time t_s; past the queue, the last clip
    /// is assumed to play again and again ("keeps playing what it plays").
    std::optional<MotionSample> sampleMotion(AvatarHandle avatar, double t_s) const;
    /// Where the avatar stands at time t_s: the ground of the frame it plays then (see
    /// sampleMotion), placed; nullopt when stale.
    std::optional<motion::Placement> groundAt(AvatarHandle avatar, double t_s) const;
    /// The segments of the avatar's committed motion that play over [t0_s, t1_s], in time
    /// order, appended to `out`: the one playing at t0_s, then each starting by t1_s (past the
    /// queue, the last clip again, as sampleMotion predicts it); false when stale.
    bool motionDuring(AvatarHandle avatar, double t0_s, double t1_s,
                      std::vector<motion::MotionSegment>& out) const;
    /// The avatar's 16 world part boxes at time t_s (see sampleMotion); false when stale.
    bool partBoxesAt(AvatarHandle avatar, double t_s, motion::PartBoxes& out) const;
    /// The center of a part's box at time t_s, predicted along the committed motion.
    std::optional<glm::vec3> partCenterAt(AvatarHandle avatar, motion::BodyPart part,
                                          double t_s) const;

    /// Launches a rocket now; nullopt when the rocket slots are full or the numbers are not
    /// finite (lifetime must be positive).
    /// Avatar frames placed by rockets' sweeps so far (a work counter): a sweep places the
    /// frame of an avatar only when it passes through the avatar's box for the step.
    std::int64_t sweptFrames() const { return m_swept_frames; }

    std::optional<RocketHandle> launchRocket(const glm::vec3& origin, const glm::vec3& velocity,
                                             double lifetime_s, int shooter,
                                             std::optional<AvatarHandle> target = std::nullopt);
    /// The rocket of a handle, or nullptr once it ended.
    const Rocket* rocket(RocketHandle rocket) const { return m_rockets.get(rocket); }
    /// Every live rocket, in slot order.
    std::vector<RocketHandle> rockets() const { return m_rockets.handles(); }
    /// Live rockets fired by a shooter (a count kept as rockets launch and end: every launcher
    /// asks each tick).
    int rocketsAlive(int shooter) const;

    /// Advances time by dt_s: rockets fly, hit, explode or expire; finished segments drop. The
    /// avatars' bounds over the step are taken through `each` (a worker pool's threads when
    /// given); the rockets fly in turn, so the outcome does not depend on it.
    void step(double dt_s, const ParallelFor& each = {});

    /// Hands over the events since the last call, in the order they happened.
    std::vector<WorldEvent> drainEvents();

    /// A hash over the avatars (slots, health, segments), the rockets and the time, with
    /// values quantized (1e-4 units) so that it is stable across builds of one machine.
    std::uint64_t hash() const;

  private:
    struct RocketHit {
        float fraction = 2.0f;
        bool avatar = false;
        AvatarHandle who;
        motion::BodyPart part = motion::BodyPart::Pelvis;
        SceneContact contact;
    };
    /// The avatars (m_step_avatars, in handle order) and a box around every part box any of
    /// them may show a rocket's sweep over [t0, t1] (m_step_bounds): a rocket that misses an
    /// avatar's box cannot hit it, so the sweeps of many rockets skip it at once; and a grid
    /// over those boxes (m_step_grid).
    void boundAvatarsDuring(double t0, double t1, const ParallelFor& each);
    void sweepRocket(RocketHandle handle, double t0, double t1);
    /// Removes an ended rocket and its shooter's count.
    void endRocket(RocketHandle handle);
    void dropFinishedSegments();
    /// The event of a segment that starts the avatar's motion over.
    void restarted(AvatarHandle handle, const motion::MotionSegment& s);
    /// Calls fn(segment, extrapolated) for each segment that plays over [t0_s, t1_s] (see
    /// motionDuring); false when stale.
    template <typename Fn>
    bool forEachSegmentDuring(AvatarHandle handle, double t0_s, double t1_s, Fn&& fn) const;

    const Scene& m_scene;
    const motion::MotionLibrary& m_library;
    const ClipVolumes& m_volumes;
    WorldSettings m_settings;
    double m_time = 0.0;
    std::uint32_t m_next_rocket_id = 1;
    HandlePool<Avatar, AvatarTag> m_avatars;
    HandlePool<Rocket, RocketTag> m_rockets;
    std::unordered_map<int, int> m_alive_by_shooter;  ///< shooter -> live rockets (none: absent)
    std::vector<WorldEvent> m_events;
    std::vector<AvatarHandle> m_step_avatars;  ///< boundAvatarsDuring's, for the step's sweeps
    std::vector<motion::Aabb> m_step_bounds;
    /// A ground grid over m_step_bounds, so that a rocket's sweep looks at the avatars near it
    /// and not at the crowd; and the sweep's scratch: the avatars it may meet.
    BoxGrid m_step_grid;
    std::vector<int> m_step_near;
    std::int64_t m_swept_frames = 0;
};

template <typename Fn>
bool World::forEachSegmentDuring(AvatarHandle handle, double t0_s, double t1_s, Fn&& fn) const {
    const Avatar* a = m_avatars.get(handle);
    if (a == nullptr) {
        return false;
    }
    const auto& queue = a->segments;
    std::size_t i = 0;
    while (i + 1 < queue.size() && queue[i + 1].start_time_s <= t0_s) {
        ++i;
    }
    // The queued ones: the one playing at t0_s, then each starting by t1_s.
    for (; i + 1 < queue.size(); ++i) {
        fn(queue[i], false);
        if (queue[i + 1].start_time_s > t1_s) {
            return true;
        }
    }
    // Past the queue: the last clip again and again, each at its predecessor's window.
    motion::MotionSegment s = a->segments[i];
    bool extrapolated = false;
    for (int guard = 0; guard < 100000; ++guard) {
        const double next = s.start_time_s + m_library.advanceSeconds(s.clip);
        if (t0_s < next) {
            fn(s, extrapolated);
        }
        if (next > t1_s) {
            break;
        }
        s.placement = s.placement.compose(m_library.successorPlacement(s.clip));
        s.start_time_s = next;
        extrapolated = true;
    }
    return true;
}

}  // namespace feint::world
