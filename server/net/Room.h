#pragma once

#include "net/Interest.h"
#include "net/LatencyHistogram.h"
#include "net/RoomGame.h"
#include "net/RoomInput.h"
#include "net/RoomStream.h"
#include "net/Stream.h"
#include "protocol/ProtocolVersion.h"
#include "protocol/ServerMessages.h"
#include "sim/CrossingGroups.h"
#include "sim/PilotProbe.h"
#include "sim/RoomScenario.h"
#include "sim/RouteFollower.h"
#include "sim/Simulation.h"
#include "world/Shooter.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

namespace feint::net {

class Metrics;

/// What a room did, for the summary at exit and the tests.
struct RoomSummary {
    std::string name;
    std::int64_t ticks = 0;
    double tick_p50_ms = 0.0;
    double tick_p99_ms = 0.0;
    double tick_max_ms = 0.0;
    /// The longest a tick started after its time in the room's fixed-rate schedule (the tick
    /// thread woke late, or the tick before ran over): a stall clients see as a gap.
    double tick_late_max_ms = 0.0;
    double plan_p99_ms = 0.0;
    double world_p99_ms = 0.0;
    double publish_p99_ms = 0.0;
    double inputs_p99_ms = 0.0;
    double min_budget_scale = 1.0;
    std::int64_t avatars = 0;
    std::int64_t fire_requested = 0;
    std::int64_t fire_accepted = 0;
    std::map<std::string, std::int64_t> fire_rejected;  ///< by reason
    std::int64_t rockets_launched = 0;                  ///< all sources
    std::map<std::string, std::int64_t> rockets_ended;  ///< hit, obstacle, expired
    std::map<std::string, std::int64_t> player_rockets_ended;
    /// In flight after the last tick: launched and not ended (launched = ended + in flight).
    std::int64_t rockets_in_flight = 0;
    std::int64_t player_rockets_in_flight = 0;
    std::int64_t expansions = 0;
    std::int64_t knockouts = 0;  ///< avatars knocked out (health 0)
    std::int64_t respawns = 0;   ///< knocked-out avatars that stood again
    /// Knockouts whose every way to fall met a neighbour (sim::Simulation::crowdedKnockouts).
    std::int64_t crowded_knockouts = 0;
    /// Knockouts that staggered before they fell (sim::Simulation::staggeredKnockouts).
    std::int64_t staggered_knockouts = 0;
    /// Times an avatar held up face to face gave way (sim::Simulation::giveWays).
    std::int64_t give_ways = 0;
    /// Avatar-ticks in which a part box of one avatar overlapped another's.
    std::int64_t overlap_ticks = 0;
    /// World::hash, taken once a second while ticking (it walks the whole world) and at stop()
    /// or hashWorld(): exact for the last tick once the room no longer ticks.
    std::uint64_t world_hash = 0;
    std::int64_t world_hash_tick = 0;  ///< the tick count world_hash was taken at
    double time_s = 0.0;
};

/// One room: one world from a scenario, its planning avatars, its players. The tick thread owns
/// everything here; the network thread only posts inputs (post) and receives encoded frames
/// (through the deliver callback, called on the tick thread: it must hand them over, not send).
class Room {
  public:
    using Deliver = std::function<void(std::vector<RoomOutput>)>;

    /// `scene`, the motion graph and the volumes (of the graph's library) must outlive the room.
    Room(std::string name, sim::RoomScenario scenario, const world::Scene& scene,
         const motion::MotionGraph& graph, const world::ClipVolumes& volumes, std::uint32_t seed,
         Metrics* metrics, Deliver deliver);
    ~Room();

    const std::string& name() const { return m_name; }
    const sim::RoomScenario& scenario() const { return m_scenario; }
    const world::Scene& scene() const { return m_scene; }

    /// Records an intent; thread-safe; applied at the start of the next tick.
    void post(RoomInput input);

    /// Runs one tick now (the tick thread's body; headless replays call it directly).
    void tickOnce();
    /// Starts the tick thread at the scenario's rate.
    void start();
    /// Stops the tick thread (idempotent), then takes the world hash of the last tick.
    void stop();
    /// Takes the world hash of the last tick into the summary now. Only while no tick runs:
    /// after stop(), or between tickOnce() calls (a headless replay).
    void hashWorld();

    /// Called on the tick thread with every input applied and the tick it was applied in
    /// (for --record).
    void setInputObserver(std::function<void(std::int64_t, const RoomInput&)> observer);

    /// A snapshot of the counters; thread-safe.
    RoomSummary summary() const;
    std::int64_t tickCount() const { return m_tick_count.load(); }
    /// The room clock now (milliseconds): the last tick's time plus the wall time since it.
    /// Thread-safe: the network thread answers pings with it.
    std::int64_t clockMs() const;
    bool running() const { return m_running.load(); }
    /// The last tick's profile (the tick thread's, or a headless caller's): the simulation's,
    /// its publish phase grown by the room's own (the streams built and handed over).
    const sim::TickProfile& lastProfile() const { return m_last_profile; }
    /// The world, for a headless caller between tickOnce() calls (a replay's motion log).
    const world::World& world() const { return m_sim->world(); }

  private:
    struct Player {
        protocol::PlayerId id = 0;
        protocol::Role role = protocol::Role::Spectator;
        std::string name;
        std::optional<world::AvatarHandle> avatar;  // pilot
        bool has_camera = false;
        glm::vec3 camera_position{0.0f};
        glm::vec3 camera_view{0.0f, 0.0f, 1.0f};
        double last_fire_s = -1e30;
    };

    void build();
    void applyInput(const RoomInput& input);
    void join(std::uint64_t session, const protocol::Hello& hello);
    void leave(std::uint64_t session);
    /// The player who pilots an avatar, or nullptr.
    const Player* pilotOf(world::AvatarHandle avatar) const;
    void handleMessage(std::uint64_t session, Player& player, const protocol::ClientMessage& m);
    /// Rebuilds the world from the scenario (an operator's op_reset); never inside a tick.
    void reset(std::uint64_t session);
    void fire(std::uint64_t session, Player& player, const protocol::FireRequest& request);
    void reject(std::uint64_t session, const std::string& code, const std::string& message,
                const std::string& field);
    std::optional<protocol::AvatarId> spawnAvatar(const motion::Placement& placement);
    /// Gives an avatar just added to the world its AvatarId and announces its spawn.
    protocol::AvatarId enlist(world::AvatarHandle avatar, const motion::Placement& placement);
    /// The crossing's groups (script.crossing) with their launchers: the room's avatars.
    void buildCrossing();
    void wanderPhase();
    /// The scenario's scripted agents act on the first avatar (RoomScenario::script_*).
    /// Where a due respawn stands the avatar up: its spawn point, else the first of the places
    /// around it that is clear (Simulation::placeIsClear); nullopt when none is.
    std::optional<motion::Placement> respawnPlace(world::AvatarHandle avatar,
                                                  const motion::Placement& spawn);
    void scriptPhase();
    /// The game's phase, after the simulation's tick: the tick's hits score and knock avatars
    /// out, the knocked-out ones due stand again at their spawn, a round may turn.
    void gamePhase();
    /// The tick's stream (RoomStream::publishTick): the phases' events, the world's segments
    /// and rockets.
    void publish();
    protocol::Keyframe keyframe() const;
    /// Sends the keyframes asked for this tick (RoomStream::flushKeyframes).
    void flushKeyframes();
    /// The ids the stream gives the room's avatars.
    StreamIds streamIds() const;
    /// The id of the player piloting the avatar, if any.
    std::optional<protocol::PlayerId> pilotIdOf(world::AvatarHandle avatar) const;
    /// The summary's and the metrics' counts of the tick's rocket launches and ends.
    void countRockets(const std::vector<world::WorldEvent>& events);
    std::int64_t nowMs() const;
    void run();

    std::string m_name;
    sim::RoomScenario m_scenario;
    const world::Scene& m_scene;
    const motion::MotionGraph& m_graph;
    const motion::MotionLibrary& m_library;  // the graph's pieces
    const world::ClipVolumes& m_volumes;
    std::uint32_t m_seed;
    Metrics* m_metrics;
    Deliver m_deliver;

    std::unique_ptr<sim::Simulation> m_sim;
    sim::TickProfile m_last_profile;                  ///< lastProfile()
    std::vector<world::AvatarHandle> m_avatar_by_id;  // index: AvatarId
    std::vector<int> m_id_of_slot;  ///< world slot -> the last AvatarId given it (-1: none)
    std::map<std::uint64_t, Player> m_players;  // by session
    /// The session piloting each avatar, by world slot (pilotOf in constant time: keyframes and
    /// pilots' joins look every avatar up).
    std::unordered_map<std::uint32_t, std::uint64_t> m_pilot_by_slot;
    protocol::PlayerId m_next_player = 1;
    int m_stand_clip = 0;     // the source clip avatars spawn in (the library's "Stand")
    int m_collapse_clip = 0;  // the knockout clip a knocked-out avatar plays (0: none)
    RoomGame m_game;          // knockouts, scores, rounds
    std::vector<motion::Placement> m_spawn_at;      // by AvatarId: where it spawned (respawns)
    std::set<protocol::AvatarId> m_respawned;       // this tick's respawns (older streams)
    std::size_t m_fill_next = 0;                    // where the operator's fill spiral goes on
    std::optional<world::Shooter> m_shooter;        // script.shooter, from build()
    std::optional<sim::RouteFollower> m_follower;   // script.route, from build()
    std::optional<world::Command> m_route_command;  // the follower's last command
    std::optional<sim::PilotProbe> m_probe;         // script.probe, from build()
    std::optional<sim::CrossingGroups> m_crossing;  // script.crossing, from build()
    std::mt19937 m_wander_rng;            // the wandering commands, seeded by the room's seed
    std::vector<double> m_wander_next_s;  // by AvatarId: when its command changes next
    protocol::Events m_pending;           // this tick's joined/left/spawned/health
    std::vector<protocol::AvatarId> m_pending_segments;  // spawned this tick: first segments
    RoomStream m_stream;                      // what the sessions are sent, queued for delivery
    std::optional<std::uint64_t> m_reset_by;  // the session whose op_reset waits for the tick's end

    std::mutex m_inbox_mutex;
    std::vector<RoomInput> m_inbox;
    std::function<void(std::int64_t, const RoomInput&)> m_observer;

    mutable std::mutex m_summary_mutex;
    RoomSummary m_summary;
    LatencyHistogram m_tick_ms;  // every tick of the run, for percentiles
    LatencyHistogram m_plan_ms;
    LatencyHistogram m_world_ms;
    LatencyHistogram m_publish_ms;
    LatencyHistogram m_inputs_ms;

    std::atomic<std::int64_t> m_tick_count{0};
    std::atomic<std::int64_t> m_last_tick_ms{0};
    std::atomic<std::int64_t> m_last_tick_wall_us{0};
    std::atomic<bool> m_running{false};
    std::atomic<bool> m_stop{false};
    std::thread m_thread;
};

}  // namespace feint::net
