#pragma once

#include "motion/MotionGraph.h"
#include "motion/StopPaths.h"
#include "planner/MotionTree.h"
#include "sim/AdaptiveBudget.h"
#include "sim/AvatarOverlaps.h"
#include "sim/CommitSchedule.h"
#include "sim/DitherWatch.h"
#include "sim/ProgressWatch.h"
#include "sim/SimulationSettings.h"
#include "sim/TickProfile.h"
#include "sim/WorkerPool.h"
#include "world/AvatarForecast.h"
#include "world/Command.h"
#include "world/ParallelFor.h"
#include "world/RocketLauncher.h"
#include "world/World.h"

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace feint::sim {

/// Ground truth about one avatar over a run.
struct AvatarStats {
    std::int64_t collision_ticks = 0;  ///< ticks whose played frame overlapped an obstacle
    std::int64_t overlap_ticks = 0;    ///< ticks whose played frame overlapped another avatar
    std::int64_t commits = 0;
    std::map<int, std::int64_t> clips_used;  ///< source clip id -> times started
    std::vector<int> clip_sequence;          ///< every source clip started, in order (when
                                             ///< SimulationSettings::record_clip_sequence)
    std::int64_t loops = 0;  ///< loops between two opposite clips under one command (DitherWatch)
    std::int64_t warped_clips = 0;  ///< clips started as a warps graph's variant
    std::int64_t give_ways = 0;     ///< times it gave way to a neighbour (Simulation::giveWay)
};

/// A world whose avatars plan their own motion: the tick of ARCHITECTURE.md without the network.
/// Each tick runs the named phases in order, each timed into the TickProfile:
///   1. inputs: apply queued intents (commands are held for the plan phase);
///   2. world: launchers fire, the world steps (rockets fly and hit), and every avatar whose clip
///      reaches its blend window gets the clip its tree chose in the plan phase before: O(1)
///      per avatar, nothing here touches a tree;
///   3. plan: two avatars held up face to face settle who gives way (giveWay); then on the
///      worker pool, every avatar's tree takes its command, health and threats,
///      grows within its budget and, when its clip reaches its blend window before the next
///      world phase is over, chooses and re-roots (the world is read-only here); with an
///      adaptive budget the threats' work is bounded a tick, and a tree left out neither takes
///      them nor grows until its turn (it always does in the tick it chooses);
///   4. publish: the tick's world events are handed over (drainEvents).
/// A choice is thus made one tick before it plays, with everything known at the end of that
/// tick's plan phase: a command or hit of the tick it is applied in reaches the clip after.
class Simulation {
  public:
    /// Avatars play the pieces of a motion graph; the scene, graph and volumes (of the graph's
    /// library) must outlive the simulation.
    Simulation(const world::Scene& scene, const motion::MotionGraph& graph,
               const world::ClipVolumes& volumes, SimulationSettings settings);
    /// Avatars play the thesis' graph of a library (its clips); the scene, library and volumes
    /// must outlive the simulation.
    Simulation(const world::Scene& scene, const motion::MotionLibrary& library,
               const world::ClipVolumes& volumes, SimulationSettings settings);

    /// A planning avatar standing at a placement (playing the source clip `clip` from its
    /// start, by default Stand); nullopt when the world is full.
    std::optional<world::AvatarHandle> addAvatar(const motion::Placement& placement, int clip = 13);
    /// Queues a command for an avatar (applied in the next tick's input phase); none to stop
    /// steering. The command is a direction in the scene (world::Command).
    void setCommand(world::AvatarHandle avatar, std::optional<world::Command> command);
    /// Queues a command as a world direction (x, z), e.g. relative to a pilot's view.
    void setCommandDirection(world::AvatarHandle avatar, std::optional<glm::vec2> direction);
    /// Knocks an avatar out, between ticks: from now it plays the source clip `clip` (a
    /// collapse) at the ground placement where it stands, and then that clip's first successor
    /// again and again (a knockout clip lies on); its tree neither grows nor chooses until it
    /// respawns. It falls the way it faces, or else another of 8 ways, whichever first meets
    /// nothing of the scene nor any neighbour's reservation. Where every way meets a
    /// neighbour's reservation (avoid_avatars_reserve), it first staggers: it plays its own
    /// reservation on (the clips its tree chose, then its way to rest), and falls at the end
    /// of the first tick in which a way is clear, or after kMostStaggerS the way that meets
    /// them latest (crowdedKnockouts). The world's events of it join the last tick's
    /// (events()). False for an unknown avatar or clip, or one knocked out already.
    bool knockOut(world::AvatarHandle avatar, int clip);
    /// The longest a knocked-out avatar staggers on before it falls (knockOut).
    static constexpr double kMostStaggerS = 2.0;
    /// Giving way (SimulationSettings::give_way): how near ahead the neighbour it gives way to
    /// stands, how long both must have been held up, and for how long it walks the
    /// neighbour's way.
    static constexpr double kGiveWayHeldS = 5.0;
    static constexpr float kGiveWayNearM = 3.0f;
    static constexpr double kGiveWayS = 5.0;
    /// Times so far that an avatar gave way to a neighbour.
    std::int64_t giveWays() const { return m_give_ways; }
    /// Starts a knocked-out avatar over, between ticks: the source clip `clip` from now at a
    /// placement, the health of a new avatar, its tree from scratch, its command kept. The
    /// world's events join the last tick's. False for an unknown avatar or clip.
    bool respawn(world::AvatarHandle avatar, const motion::Placement& placement, int clip);
    /// Whether an avatar standing up with the source clip `clip` from now at a placement meets
    /// nothing of the scene and keeps clear of every neighbour's reservation (of the scene alone
    /// without avoidance): where a respawn may put it without it standing inside another.
    bool placeIsClear(world::AvatarHandle avatar, const motion::Placement& placement, int clip);
    /// Whether the avatar is knocked out (knockOut, until respawn).
    bool knockedOut(world::AvatarHandle avatar) const;
    /// Knockouts so far whose every way to fall met a neighbour's reservation, so that the
    /// fall met them (the one that met them latest was taken): the one way a knockout puts an
    /// avatar inside another.
    std::int64_t crowdedKnockouts() const { return m_crowded_knockouts; }
    /// Knockouts so far that staggered before they fell (knockOut), crowded or not.
    std::int64_t staggeredKnockouts() const { return m_staggered_knockouts; }
    /// Adds a random-rocket launcher (Figure 6.23) aimed at an avatar; it holds its fire while
    /// the avatar is knocked out.
    void addLauncher(const world::RocketLauncherSettings& settings, world::AvatarHandle target);

    /// Runs one tick of 1 / tick_hz seconds. `apply_inputs`, if given, runs first within the
    /// timed inputs phase (a room applies its clients' queued intents there).
    void tick(const std::function<void()>& apply_inputs = {});
    /// Runs ticks until the world's time reaches t_s.
    void runUntil(double t_s);

    const world::World& world() const { return m_world; }
    world::World& world() { return m_world; }
    const TickProfile& lastProfile() const { return m_profile; }
    const SimulationSettings& settings() const { return m_settings; }
    /// The tree of an avatar, or nullptr.
    const planner::MotionTree* tree(world::AvatarHandle avatar) const;
    /// Where the avatar stands now (its played frame's ground placement), if it exists.
    std::optional<motion::Placement> placementOf(world::AvatarHandle avatar) const;
    /// Ground truth counters of an avatar, or nullptr.
    const AvatarStats* stats(world::AvatarHandle avatar) const;
    /// The events of the last tick (moved out by the caller or left to be overwritten).
    std::vector<world::WorldEvent>& events() { return m_events; }
    /// Total node expansions so far, all avatars.
    std::int64_t expansions() const { return m_expansions; }
    /// Ticks run so far.
    std::int64_t ticks() const { return m_ticks; }

  private:
    struct Agent {
        world::AvatarHandle handle;
        std::unique_ptr<planner::MotionTree> tree;
        std::optional<glm::vec2> command;
        bool command_dirty = false;       ///< the tree has not had `command` yet
        std::optional<float> health;      ///< a hit's health, for the tree in the plan phase
        std::vector<int> prepared;        ///< clips chosen in a plan phase, for the world phase
        std::size_t prepared_before = 0;  ///< prepared's size when this plan phase began
        double prepare_by = -1e300;       ///< this plan phase chooses the clips due by then
        std::int64_t threat_work = 0;     ///< what taking this tick's threats costs its tree
        bool threats_now = true;          ///< its tree takes the threats and grows this tick
        int waited_ticks = 0;             ///< ticks its threats' work has waited
        std::int64_t last_expansions = 0;
        bool rechecked = false;  ///< its turn to re-check against neighbours this tick
        /// Its tree's re-scored, analysed and freed nodes at the last plan phase, and since the
        /// one before (TickProfile's sums).
        std::array<std::int64_t, 3> work_seen{};
        std::array<std::int64_t, 3> work_since{};
        std::int64_t nodes_held = 0;  ///< its tree pool's high-water mark at the last plan phase
        double accrued_nodes = 0.0;   ///< expansions accrued and not yet spent (nodes_per_second)
        AvatarStats stats;
        std::optional<DitherWatch> dither;
        std::optional<std::pair<int, int>> loop;  ///< a loop for the tree to break
        bool down = false;  ///< knocked out: plays its knockout clips, its tree waits
        /// Knocked out and staggering (knockOut): the collapse it falls with, 0 once fallen.
        int stagger_clip = 0;
        double stagger_until_s = 0.0;  ///< when it falls, clear or not
        /// How it makes its way along its command (held up: under 0.5 m in kGiveWayHeldS).
        ProgressWatch progress{0.5f, kGiveWayHeldS};
        /// Giving way (giveWay): the direction its tree is steered instead of its command,
        /// until give_way_until_s.
        std::optional<glm::vec2> giving_way;
        double give_way_until_s = 0.0;
    };
    /// Where a knocked-out avatar falls, and whether that way is clear of every neighbour's
    /// reservation.
    struct Fall {
        motion::Placement placement;
        bool clear = true;
    };
    struct Launcher {
        world::RocketLauncher launcher;
        world::AvatarHandle target;
    };

    /// The forecast takes the avatar's window again after a knockout or a respawn started its
    /// motion over (AvatarForecast::retakeRestarted).
    void retakeRestarted(const Agent& a);
    /// The plan phase's first step (SimulationSettings::give_way): an avatar whose command has
    /// been held up (ProgressWatch), with a neighbour held up too less than kGiveWayNearM ahead
    /// of it, steered against it and of a lower handle index, and no one that near behind it,
    /// gives way: for kGiveWayS its tree is steered the neighbour's way, then by its command
    /// again. Two who would otherwise wait on each
    /// other for ever (a corridor too narrow to pass) so get past, one walking back out ahead
    /// of the other; an avatar in a crowd's jam, with others behind it, has no way to give.
    void giveWay();
    /// What the avatar's tree is steered by: its command, or the way it gives way.
    static std::optional<glm::vec2> steering(const Agent& a);
    /// The way an avatar standing at `at` falls with the source clip `clip` (knockOut): of the
    /// 8 ways that meet nothing of the scene, the first that meets no neighbour's reservation,
    /// else the one that meets them latest (not clear); the way it faces when all meet the
    /// scene.
    Fall wayToFall(world::AvatarHandle avatar, int clip, const motion::Placement& at);
    /// The avatar falls now: its motion starts over with the collapse at a placement.
    bool collapse(Agent& a, const motion::Placement& at, int clip, bool clear);
    /// The tick's last step: every staggering avatar falls if a way is clear now, or its time
    /// is up.
    void fallStaggering();
    void worldPhase();
    void planPhase();
    /// body(i) for every i in [0, n): on the worker pool when there is one, else in turn.
    void forEachIndex(std::size_t n, const std::function<void(std::size_t)>& body);
    /// The worker pool as a loop to hand the world's parts (empty without a pool: they run
    /// their loops themselves).
    world::ParallelFor parallelFor();
    /// Hands an avatar's tree its command and health now. Runs on any thread.
    void updateTree(Agent& a);
    /// When the avatar's next clip not yet chosen falls due.
    std::optional<double> nextChoiceDue(const Agent& a) const;
    /// Chooses into `prepared` the avatar's clips due by `a.prepare_by`, re-rooting its tree on
    /// each. Runs on any thread.
    void prepareCommits(Agent& a);
    /// Appends the avatar's prepared clips that are due before the next tick ends, and chooses
    /// on the tick thread whatever is due and was not prepared (an avatar that no plan phase
    /// has seen yet): counted as a late commit.
    void applyCommits(std::size_t i);
    /// Keeps avatar i's reservation clear of every other's (PlannerSettings::
    /// avoid_avatars_reserve): the clips it chose from prepared[first] on, with its way to rest
    /// after them, are checked against the reservations as they stand now, the avatars
    /// checked before it this tick included. Clips that meet one are replaced by the way to
    /// rest from before them, and the tree starts over from there. Either way the forecast
    /// takes the avatar's reservation again. Runs on the tick thread, avatar after avatar.
    /// With `only`, its reservation was taken already and only the avatars marked there are
    /// looked at (the others were, by its tree).
    void reserve(std::size_t i, std::size_t first, const std::vector<std::uint8_t>* only = nullptr);
    /// The plan phase's last step: every avatar that chose clips in it has its reservation
    /// taken (on the worker pool), then reserve() in turn against those before it.
    void keepReservationsApart();
    void publishPhase();
    /// Whether the source clip `clip` played through from now at a placement (a collapse, a
    /// respawn's stand) meets an obstacle of the scene.
    bool collapseMeetsScene(int clip, const motion::Placement& placement) const;
    /// When the source clip `clip` played from now at a placement, and its way to rest after,
    /// first meets a neighbour's reservation (world::AvatarForecast::firstContact); nullopt when
    /// never, or when the avatars do not see each other (no forecast of this tick's avatars).
    std::optional<double> meetsNeighbours(world::AvatarHandle avatar, int clip,
                                          const motion::Placement& placement);
    Agent* agent(world::AvatarHandle avatar);
    const Agent* agent(world::AvatarHandle avatar) const;
    planner::Threats threatsNow();

    /// `graph` null: the owned one.
    Simulation(const world::Scene& scene, std::shared_ptr<const motion::MotionGraph> owned,
               const motion::MotionGraph* graph, const motion::MotionLibrary& library,
               const world::ClipVolumes& volumes, SimulationSettings settings);

    const world::Scene& m_scene;
    std::shared_ptr<const motion::MotionGraph> m_owned_graph;  // the thesis' graph of a library
    const motion::MotionGraph& m_graph;
    const motion::MotionLibrary& m_library;  // the graph's pieces
    // Unread since the planner context holds the volumes (clang: an unused private field).
    SimulationSettings m_settings;
    world::World m_world;
    planner::PlannerContext m_context;
    std::vector<Agent> m_agents;
    std::vector<Launcher> m_launchers;
    // The predicted end of every live rocket, sorted by id (launches only append; a search of
    // a few kilobytes, where a map's walk missed the cache at every node).
    std::vector<std::pair<std::uint32_t, double>> m_rocket_end_s;
    std::vector<world::WorldEvent> m_pending;  // this tick's, until published
    std::vector<world::WorldEvent> m_events;   // the last tick's, published
    TickProfile m_profile;
    std::int64_t m_crowded_knockouts = 0;    ///< crowdedKnockouts()
    std::int64_t m_staggered_knockouts = 0;  ///< staggeredKnockouts()
    std::int64_t m_give_ways = 0;            ///< giveWays()
    std::int64_t m_expansions = 0;
    std::int64_t m_ticks = 0;
    double m_budget_scale = 1.0;
    AdaptiveBudget m_adaptive;
    CommitSchedule m_schedule;
    double m_mean_successors = 1.0;  // of the library's clips: nodes an expansion creates
    double m_nodes_per_clip = 1.0;   // the source clips' mean advance over the pieces'
    double m_mean_share = 0.0;       // expansions an avatar gets a tick, smoothed
    std::unique_ptr<WorkerPool> m_pool;
    AvatarOverlaps m_overlaps;
    world::AvatarForecast m_forecast;  // where the avatars' committed motion takes them
    std::unique_ptr<const motion::StopPaths> m_stops;     // with reservations: ways to rest
    std::vector<motion::MotionSegment> m_reserve_motion;  // reserve()'s scratch
    std::vector<std::size_t> m_committers;       // keepReservationsApart()'s: who chose this tick
    std::vector<std::uint8_t> m_checked;         // keepReservationsApart()'s: reserve()d so far
    std::vector<world::AvatarHandle> m_handles;  // scratch: the agents' avatars, in order
    std::vector<bool> m_overlapping;             // scratch: AvatarOverlaps' answer
    std::vector<world::AvatarHandle> m_moved;    // avatars that committed this world phase
    // The last avatar_recheck_ticks world phases' m_moved, and their union (sorted, with
    // avoid_avatars): what a tree whose turn it is to re-check takes.
    std::deque<std::vector<world::AvatarHandle>> m_moved_recent;
    std::vector<world::AvatarHandle> m_moved_window;
    std::vector<std::uint8_t> m_down_slots;  // by world slot: knocked out (its launchers wait)
};

}  // namespace feint::sim
