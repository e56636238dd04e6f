// feint-bench-tick: the server's tick with N dodging avatars under random rockets, in process
// (a real net::Room, its outputs counted instead of sent). For each N it prints start-up (the
// first --startup seconds) and steady state apart: tick p50, p99, p99.9 and max, the plan and
// world phases' p99, the adaptive budget's scale and the expansions an avatar got, the commits
// and tree nodes visited per tick, the resident memory per avatar, and the bytes per avatar per
// second that the segment stream costs every client; with --trace, the adaptive budget second by
// second; and how many of the rockets that ended hit an avatar. A benchmark: it prints, it
// asserts nothing.

#include "TestPaths.h"

#include "motion/MotionLibraryFile.h"
#include "net/Room.h"
#include "protocol/ContinuationCodec.h"
#include "protocol/PoseCodec.h"
#include "protocol/PoseStreamCodec.h"
#include "sim/RoomScenario.h"
#include "world/ClipVolumes.h"
#include "world/Scene.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <thread>
#include <vector>

using namespace feint;

namespace {

double pct(std::vector<double> v, double p) {
    if (v.empty()) {
        return 0.0;
    }
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()))];
}

double maxOf(const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

/// Resident memory of this process (bytes), from /proc/self/statm.
double residentBytes() {
    std::ifstream statm("/proc/self/statm");
    double pages = 0.0;
    double resident = 0.0;
    statm >> pages >> resident;
    return resident * 4096.0;
}

/// What a run of ticks measured, start-up or steady state.
struct Span {
    std::vector<double> tick_ms, plan_ms, world_ms, scale, expansions, commits, visits;
    double overlap_ticks = 0.0;  ///< avatar-ticks with a part inside another avatar

    void add(const sim::TickProfile& p, double tick_ms_now, int avatars) {
        overlap_ticks += static_cast<double>(p.overlap_ticks);
        tick_ms.push_back(tick_ms_now);
        plan_ms.push_back(p.plan_s * 1000.0);
        world_ms.push_back(p.world_s * 1000.0);
        scale.push_back(p.budget_scale);
        expansions.push_back(static_cast<double>(p.expansions) / avatars);
        commits.push_back(static_cast<double>(p.commits));
        visits.push_back(static_cast<double>(p.rescored_nodes + p.analysed_nodes + p.freed_nodes));
    }
    double mean(const std::vector<double>& v) const {
        double sum = 0.0;
        for (double x : v) {
            sum += x;
        }
        return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
    }
    void print(const char* what, int n, double rss_per_avatar_kb) const {
        std::printf(
            "%7d %-7s %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %7.3f %7.3f %8.2f %7.1f %7.0f %8.0f "
            "%7.0f %8.1f\n",
            n, what, pct(tick_ms, 0.5), pct(tick_ms, 0.99), pct(tick_ms, 0.999), maxOf(tick_ms),
            pct(plan_ms, 0.99), pct(world_ms, 0.99), mean(scale), pct(scale, 0.0), mean(expansions),
            mean(commits), maxOf(commits), mean(visits), pct(visits, 0.99) / 1000.0,
            rss_per_avatar_kb);
    }
};

/// A room of dodging avatars under Figure 6.23's random rockets (pitch 0, 30 m, 20 m/s): each
/// avatar's launcher keeps at most `max_alive` of its own in flight, or with `room_cap` > 0 the
/// launchers share that many between them (as the shipped rooms do).
sim::RoomScenario dodgingRoom(const std::string& scene, int avatars, int max_alive,
                              double interval_s, int room_cap, std::size_t threads) {
    sim::RoomScenario scenario;
    scenario.name = "bench";
    scenario.scene = scene;
    scenario.avatar_count = avatars;
    scenario.avatar_spacing_m = 3.0;
    scenario.launcher_enabled = true;
    scenario.launcher.pitch_deg = 0.0;
    scenario.launcher.dist_m = 30.0;
    scenario.launcher.speed_mps = 20.0;
    scenario.launcher.max_alive = room_cap > 0 ? room_cap : avatars * max_alive;
    scenario.launcher.max_alive_each = room_cap > 0 ? 0 : max_alive;
    scenario.launcher.stagger = true;  // launchers made together, firing at their own times
    scenario.launcher.min_interval_s = interval_s;
    scenario.simulation.tick_hz = 60.0;
    scenario.simulation.count_collisions = false;
    scenario.simulation.planner_threads = threads;
    scenario.simulation.world.max_avatars = static_cast<std::size_t>(avatars) + 8;
    scenario.simulation.world.max_rockets =
        static_cast<std::size_t>(avatars) * static_cast<std::size_t>(max_alive + 1) + 64;
    return scenario;
}

/// Rockets that hit and rockets that ended over a run, and what avoidance did in it.
struct DodgeTally {
    std::int64_t hit = 0;
    std::int64_t ended = 0;
    std::int64_t overlap_ticks = 0;  // avatar-ticks with a part inside another avatar
    // The trees' commits, those whose first choice met a neighbour's reservation, and those
    // that found nothing clear and took the way to rest.
    std::int64_t commits = 0;
    std::int64_t refusals = 0;
    std::int64_t stops = 0;
    double rate() const { return ended == 0 ? 0.0 : 100.0 * hit / ended; }
    DodgeTally& operator+=(const DodgeTally& o) {
        hit += o.hit;
        ended += o.ended;
        overlap_ticks += o.overlap_ticks;
        commits += o.commits;
        refusals += o.refusals;
        stops += o.stops;
        return *this;
    }
};

/// The scene file at `path` with its bounds widened, where needed, to hold a square of
/// avatars `half_extent_m` from its spawn either way with room to dodge: a crowd spread wide
/// must not stand at the field's edge, where its dodges are cut short.
world::Scene fieldHolding(const std::string& path, float half_extent_m) {
    std::ifstream in(path);
    nlohmann::json document = nlohmann::json::parse(in);
    const float margin = 40.0f;
    nlohmann::json& bounds = document["bounds"];
    for (int k = 0; k < 2; ++k) {
        bounds["min"][k] = std::min(bounds["min"][k].get<float>(), -half_extent_m - margin);
        bounds["max"][k] = std::max(bounds["max"][k].get<float>(), half_extent_m + margin);
    }
    return world::Scene::parse(document, path);
}

/// One run of the quality comparison: a square of `side` x `side` avatars `spacing_m` apart,
/// each under its own random-rocket launcher (pitch 0, 30 m, 20 m/s; at most `max_alive` of its
/// rockets in flight, `interval_s` apart at least: Figure 6.23's are 5 and none), run unpaced
/// for `seconds` of simulated time at a fixed budget of expansions per avatar per second
/// (deterministic).
struct DodgeRun {
    int side = 1;
    float spacing_m = 3.0f;
    double nodes_per_second = 60.0;
    double seconds = 0.0;
    int max_alive = 5;
    double interval_s = 0.0;  // 0: none (else staggered starts, as the crowd run's)
    std::uint32_t seed = 1;
    bool only_target = false;  // rockets pass through every avatar but their target
    bool avoid_avatars = false;
    std::size_t threads = 0;
};

DodgeTally dodgeRun(const DodgeRun& run, const world::Scene& scene,
                    const motion::MotionGraph& graph, const world::ClipVolumes& volumes) {
    sim::SimulationSettings settings;
    settings.tick_hz = 60.0;
    settings.count_collisions = false;
    settings.planner_threads = run.threads;
    settings.budget.nodes_per_second = run.nodes_per_second;
    settings.world.max_avatars = static_cast<std::size_t>(run.side * run.side) + 8;
    settings.world.max_rockets = static_cast<std::size_t>(run.side * run.side) * 6 + 64;
    settings.world.rockets_hit_only_their_target = run.only_target;
    settings.planner.avoid_avatars = run.avoid_avatars;
    sim::Simulation sim(scene, graph, volumes, settings);
    const motion::Placement spawn = scene.spawnPoints().front().placement;
    int k = 0;
    for (int x = 0; x < run.side; ++x) {
        for (int z = 0; z < run.side; ++z) {
            motion::Placement p = spawn;
            p.position += glm::vec2(x - run.side / 2, z - run.side / 2) * run.spacing_m;
            const world::AvatarHandle h = *sim.addAvatar(p);
            world::RocketLauncherSettings launcher;
            launcher.pitch_deg = 0.0;
            launcher.dist_m = 30.0;
            launcher.speed_mps = 20.0;
            launcher.max_alive = run.max_alive;
            if (run.interval_s > 0.0) {
                launcher.min_interval_s = run.interval_s;
                launcher.stagger = true;
            }
            launcher.seed = run.seed * 1000003u + static_cast<std::uint32_t>(k);
            launcher.shooter = -2 - k;  // its own cap of max_alive
            sim.addLauncher(launcher, h);
            ++k;
        }
    }
    DodgeTally tally;
    while (sim.world().time() < run.seconds) {
        sim.tick();
        tally.overlap_ticks += sim.lastProfile().overlap_ticks;
        for (const world::WorldEvent& e : sim.events()) {
            if (e.kind == world::WorldEventKind::RocketHit) {
                ++tally.hit;
                ++tally.ended;
            } else if (e.kind == world::WorldEventKind::RocketExploded ||
                       e.kind == world::WorldEventKind::RocketExpired) {
                ++tally.ended;
            }
        }
    }
    for (const world::AvatarHandle h : sim.world().avatars()) {
        if (const planner::MotionTree* tree = sim.tree(h)) {
            tally.commits += tree->counters().commits;
            tally.refusals += tree->counters().reserve_refusals;
            tally.stops += tree->counters().reserve_stops;
        }
    }
    return tally;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"feint-bench-tick: tick times and stream bandwidth for crowds of dodging avatars"};
    std::vector<int> counts{100, 1000, 2000, 5000};
    double seconds = 30.0;
    double startup_s = 10.0;
    std::int64_t total_nodes = 60000;
    std::size_t threads = std::max(1u, std::thread::hardware_concurrency()) - 1;
    std::string scene_name = "open_field";
    bool trace = false;
    int max_alive = 1;
    double interval_s = 3.0;
    int room_cap = 0;
    DodgeRun quality;  // the quality comparison's runs, as the flags set them
    int quality_singles = 100;
    int quality_seeds = 1;
    // Far apart, each avatar's sky holds its own rockets only (what the crowd's machinery
    // costs the dodge); close, its neighbours' rockets fly by it too.
    std::vector<float> quality_spacings_m{80.0f, 3.0f};
    app.add_option("--avatars", counts, "Crowd sizes to run")->capture_default_str();
    app.add_option("--seconds", seconds, "Simulated seconds per crowd (run in real time)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--startup", startup_s, "Seconds reported apart as start-up")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    app.add_option("--total-nodes", total_nodes,
                   "Planning budget per tick, split across avatars (adaptive: scaled from the "
                   "measured cost of planning)")
        ->capture_default_str();
    app.add_option("--planner-threads", threads, "Planner worker threads")->capture_default_str();
    app.add_option("--scene", scene_name, "Scene")->capture_default_str();
    app.add_flag("--trace", trace, "Print the adaptive budget and the tick, second by second");
    double slow_tick_ms = 0.0;
    app.add_option("--slow-ticks", slow_tick_ms,
                   "Print every tick longer than this (ms) with its phases and work (0: none)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    app.add_option("--max-alive", max_alive, "Rockets each avatar's launcher keeps flying at most")
        ->capture_default_str()
        ->check(CLI::Range(1, 32));
    app.add_option("--interval", interval_s, "Seconds between a launcher's rockets at least")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--room-cap", room_cap,
                   "Rockets the room's launchers keep flying between them at most, as the "
                   "shipped rooms do (0: --max-alive for each launcher instead)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    app.add_option("--quality-seconds", quality.seconds,
                   "Also compare each crowd's hit rate with single avatars' under Figure 6.23's "
                   "rockets (at most 5 alive each), this many simulated seconds each, unpaced")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    app.add_option("--quality-budget", quality.nodes_per_second,
                   "Expansions per avatar per second in the quality comparison")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--quality-max-alive", quality.max_alive,
                   "Rockets each avatar's launcher keeps flying at most in the quality comparison")
        ->capture_default_str()
        ->check(CLI::Range(1, 32));
    app.add_option("--quality-interval", quality.interval_s,
                   "Seconds between a launcher's rockets at least in the quality comparison (0: "
                   "none; else staggered starts, as the crowd run's)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    app.add_option("--quality-singles", quality_singles,
                   "Single-avatar runs (seeds) in the quality comparison")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--quality-seeds", quality_seeds,
                   "Runs (seeds) of each crowd in the quality comparison, summed; each seed's "
                   "rate is printed too, so a gap can be told from the spread between seeds")
        ->capture_default_str()
        ->check(CLI::Range(1, 64));
    app.add_option("--quality-spacing", quality_spacings_m,
                   "Metres between neighbours in the quality comparison's crowds, one crowd each")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    std::string graph_kind = "thesis";
    app.add_option("--motion-graph", graph_kind, "Motion graph: thesis, exits or warps")
        ->capture_default_str()
        ->check(CLI::IsMember({"exits", "thesis", "warps"}));
    bool avoid_avatars = false;
    app.add_flag("--avoid-avatars", avoid_avatars,
                 "Avatars are obstacles to each other's trees (the planner's avoid_avatars); "
                 "overlapping avatar-ticks are counted either way");
    int pose_hz = 0;
    app.add_option("--pose-hz", pose_hz,
                   "Sampled poses of every avatar at this rate to a spectator of protocol 7 "
                   "(predicted frames) and one of 6 (0: none; their sampling costs tick time)")
        ->check(CLI::Range(0, 30));
    CLI11_PARSE(app, argc, argv);

    const motion::MotionLibrary library =
        motion::loadMotionLibrary(std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json");
    motion::MotionGraphSettings graph_settings;
    graph_settings.kind = motion::parseMotionGraphKind(graph_kind);
    const motion::MotionGraph graph(library, graph_settings);
    const world::ClipVolumes volumes(graph.pieces());
    const world::Scene scene =
        world::Scene::load(std::string(FEINT_SCENARIOS_DIR) + "/scenes/" + scene_name + ".json");
    std::printf(
        "tick at 60 Hz on %u hardware threads, planner threads %zu, total budget %lld "
        "nodes/tick (adaptive), motion graph %s, %s, %.0f s per run of which %.0f s start-up; a "
        "spectator of each protocol version (1-5) joins at the start, so five keyframes are "
        "built\n",
        std::thread::hardware_concurrency(), threads, static_cast<long long>(total_nodes),
        graph_kind.c_str(), scene_name.c_str(), seconds, startup_s);
    if (room_cap > 0) {
        std::printf(
            "rockets: a launcher an avatar, one every %.1f s at most, %d in flight "
            "between them all\n",
            interval_s, room_cap);
    } else {
        std::printf(
            "rockets: a launcher an avatar, one every %.1f s at most, %d of its own in "
            "flight at most (staggered starts)\n",
            interval_s, max_alive);
    }
    std::printf("%7s %-7s %8s %8s %8s %8s %8s %8s %7s %7s %8s %7s %7s %8s %7s %8s\n", "avatars",
                "span", "p50_ms", "p99_ms", "p999_ms", "max_ms", "plan99", "world99", "scale",
                "min_sc", "exp/av", "commit", "com_max", "visits", "vis99k", "RSS_KB/av");
    for (int n : counts) {
        sim::RoomScenario scenario =
            dodgingRoom(scene_name, n, max_alive, interval_s, room_cap, threads);
        scenario.simulation.budget.total_nodes_per_tick = total_nodes;
        scenario.simulation.budget.adaptive = true;
        scenario.simulation.planner.avoid_avatars = avoid_avatars;
        scenario.simulation.count_overlaps = true;
        // Broadcast bytes by protocol version (index 1..5), and of them in binary frames: 5
        // sends rocket events in binary frames, 3 and 4 continuations, 2 leaves predictable
        // segments out, 1 sends all.
        constexpr int kVersions = 5;
        std::array<std::size_t, kVersions + 1> broadcast_bytes{};
        std::array<std::size_t, kVersions + 1> binary_bytes{};
        // And a pilot of protocol 6 in the middle of the crowd: its own stream, of its interest.
        constexpr std::uint64_t kPilotSession = 100;
        std::size_t interest_bytes = 0;
        // And spectators of protocols 7 and 6 subscribed to sampled poses (--pose-hz): the
        // bytes and avatar records of their frames after the start-up, key frames apart.
        constexpr std::uint64_t kPredictedSession = 101;
        constexpr std::uint64_t kSampledSession = 102;
        bool counting_poses = false;
        struct PoseBytes {
            std::size_t bytes = 0;
            std::size_t records = 0;
            std::size_t key_bytes = 0;
            std::size_t key_records = 0;
            std::size_t key_frames = 0;
        };
        PoseBytes predicted_poses;
        PoseBytes sampled_poses;
        const double rss_before = residentBytes();
        protocol::PoseStreamDecoder pose_decoder;
        auto room = std::make_unique<net::Room>(
            "bench", scenario, scene, graph, volumes, 1, nullptr,
            [&](std::vector<net::RoomOutput> outs) {
                for (const net::RoomOutput& o : outs) {
                    if (o.session == kPilotSession) {
                        interest_bytes += o.payload->size();
                    }
                    if (counting_poses && o.binary &&
                        (o.session == kPredictedSession || o.session == kSampledSession) &&
                        protocol::binaryFrameKind(*o.payload) == 1) {
                        const bool predicted = o.session == kPredictedSession;
                        std::size_t records = 0;
                        bool key = false;
                        if (predicted) {
                            const auto r = pose_decoder.decode(*o.payload);
                            const auto* f = std::get_if<protocol::PoseStreamFrame>(&r);
                            if (f == nullptr) {
                                std::fprintf(stderr, "a predicted pose frame refused\n");
                                std::exit(1);
                            }
                            records = f->avatars.size();
                            key = f->key;
                        } else {
                            records = (o.payload->size() - protocol::kPoseHeaderBytes) /
                                      protocol::kPoseAvatarBytes;
                        }
                        PoseBytes& into = predicted ? predicted_poses : sampled_poses;
                        into.key_frames += key ? 1 : 0;
                        (key ? into.key_bytes : into.bytes) += o.payload->size();
                        (key ? into.key_records : into.records) += records;
                    } else if (o.session == kPredictedSession && o.binary &&
                               protocol::binaryFrameKind(*o.payload) == 1) {
                        pose_decoder.decode(*o.payload);  // the chain, before counting
                    }
                    if (o.session == 0 && o.version >= 1 && o.version <= kVersions) {
                        const auto v = static_cast<std::size_t>(o.version);
                        broadcast_bytes[v] += o.payload->size();
                        binary_bytes[v] += o.binary ? o.payload->size() : 0;
                    }
                }
            });
        // A spectator of each version, so that every stream is built and counted.
        for (int version = 1; version <= kVersions; ++version) {
            protocol::Hello hello;
            hello.versions = {version};
            hello.role = protocol::Role::Spectator;
            hello.room = "bench";
            room->post({net::RoomInput::Kind::Join, static_cast<std::uint64_t>(version), hello});
        }
        {
            protocol::Hello hello;
            hello.versions = {6};
            hello.role = protocol::Role::Pilot;
            hello.room = "bench";
            hello.avatar = static_cast<protocol::AvatarId>(n / 2);
            room->post({net::RoomInput::Kind::Join, kPilotSession, hello});
        }
        if (pose_hz > 0) {
            for (const auto& [session, version] :
                 {std::pair{kPredictedSession, 7}, std::pair{kSampledSession, 6}}) {
                protocol::Hello hello;
                hello.versions = {version};
                hello.role = protocol::Role::Spectator;
                hello.room = "bench";
                room->post({net::RoomInput::Kind::Join, session, hello});
                protocol::SubscribePoses sub;
                sub.rate_hz = pose_hz;
                net::RoomInput input;
                input.kind = net::RoomInput::Kind::Message;
                input.session = session;
                input.message = sub;
                room->post(input);
            }
        }
        using Clock = std::chrono::steady_clock;
        const auto period =
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / 60.0));
        const int ticks = static_cast<int>(seconds * 60.0);
        const int warmup = std::min(ticks - 1, static_cast<int>(startup_s * 60.0));
        Span startup;
        Span steady;
        Span second;  // the last second, for --trace
        Clock::time_point next = Clock::now();
        std::array<std::size_t, kVersions + 1> bytes_at_warmup{};
        std::array<std::size_t, kVersions + 1> binary_at_warmup{};
        std::size_t interest_at_warmup = 0;
        std::map<std::string, std::int64_t> ended_at_warmup;  // rockets by outcome
        // Trees in line for new threats (not choosing this tick) that took them, and those that
        // waited a tick for them (steady state).
        std::int64_t threat_trees = 0;
        std::int64_t threats_deferred = 0;
        std::int64_t reserve_overrides = 0;  // choices replaced by the way to rest (steady state)
        for (int t = 0; t < ticks; ++t) {
            const Clock::time_point start = Clock::now();
            room->tickOnce();
            const double ms =
                std::chrono::duration<double, std::milli>(Clock::now() - start).count();
            if (t == warmup) {
                bytes_at_warmup = broadcast_bytes;
                ended_at_warmup = room->summary().rockets_ended;
                binary_at_warmup = binary_bytes;
                interest_at_warmup = interest_bytes;
                counting_poses = true;
            }
            const sim::TickProfile& p = room->lastProfile();
            (t < warmup ? startup : steady).add(p, ms, n);
            if (t >= warmup) {
                threat_trees += p.threat_trees;
                threats_deferred += p.threats_deferred;
                reserve_overrides += p.reserve_overrides;
            }
            if (slow_tick_ms > 0.0 && ms > slow_tick_ms) {
                std::printf(
                    "  slow tick %d: %.2f ms inputs %.2f plan %.2f world %.2f publish %.2f exp "
                    "%lld "
                    "prepared %lld rescored %lld analysed %lld freed %lld late %lld\n",
                    t, ms, p.inputs_s * 1e3, p.plan_s * 1e3, p.world_s * 1e3, p.publish_s * 1e3,
                    static_cast<long long>(p.expansions),
                    static_cast<long long>(p.prepared_commits),
                    static_cast<long long>(p.rescored_nodes),
                    static_cast<long long>(p.analysed_nodes), static_cast<long long>(p.freed_nodes),
                    static_cast<long long>(p.late_commits));
            }
            second.add(p, ms, n);
            if (trace && t % 60 == 59) {
                std::printf(
                    "  trace %5.1f s%s: scale mean %.4f (min %.4f, max %.4f), "
                    "expansions/avatar/tick %.2f, tick p50 %.2f ms, max %.2f ms, "
                    "plan max %.2f ms\n",
                    (t + 1) / 60.0, t < warmup ? " (start-up)" : "", second.mean(second.scale),
                    pct(second.scale, 0.0), maxOf(second.scale), second.mean(second.expansions),
                    pct(second.tick_ms, 0.5), maxOf(second.tick_ms), maxOf(second.plan_ms));
                second = Span{};
            }
            next += period;
            if (Clock::now() < next) {
                std::this_thread::sleep_until(next);  // pacing the 60 Hz tick
            } else {
                next = Clock::now();
            }
        }
        const double rss_per_avatar_kb = (residentBytes() - rss_before) / n / 1024.0;
        const double measured_s = (ticks - warmup) / 60.0;
        const auto perAvatarSecond = [&](std::size_t bytes, std::size_t at_warmup) {
            return static_cast<double>(bytes - at_warmup) / measured_s / n;
        };
        startup.print("startup", n, rss_per_avatar_kb);
        steady.print("steady", n, rss_per_avatar_kb);
        const auto stream = [&](int v) {
            const auto i = static_cast<std::size_t>(v);
            return perAvatarSecond(broadcast_bytes[i], bytes_at_warmup[i]);
        };
        const auto binary = [&](int v) {
            const auto i = static_cast<std::size_t>(v);
            return perAvatarSecond(binary_bytes[i], binary_at_warmup[i]);
        };
        std::printf(
            "%7d stream: %.1f B/avatar/s per client (protocol 5, rocket events and continuations "
            "in binary frames: %.1f of it; protocol 4: %.1f, %.1f binary; protocol 3, "
            "continuations in binary frames: %.1f, %.1f binary; protocol 2, predictable segments "
            "left out: %.1f; protocol 1, every segment: %.1f), %.0f B/avatar per pose snapshot up "
            "to "
            "protocol 6 (--pose-hz: protocol 7)\n",
            n, stream(5), binary(5), stream(4), binary(4), stream(3), binary(3), stream(2),
            stream(1), static_cast<double>(protocol::kPoseAvatarBytes));
        std::printf(
            "%7d interest: %.1f B/avatar/s of the room to a pilot of protocol 6 in its middle "
            "(the avatars within %.0f m, %d at most; %.0f B/s in all)\n",
            n, perAvatarSecond(interest_bytes, interest_at_warmup), scenario.stream.interest_m,
            scenario.stream.interest_avatars,
            perAvatarSecond(interest_bytes, interest_at_warmup) * n);
        if (pose_hz > 0) {
            const auto per = [](std::size_t bytes, std::size_t records) {
                return records > 0 ? static_cast<double>(bytes) / static_cast<double>(records)
                                   : 0.0;
            };
            std::printf(
                "%7d poses: %.1f B/avatar per snapshot at %d Hz to protocol 7 (predicted "
                "frames, headers included; %zu key frames, %.1f B/avatar), %.1f to protocol 6\n",
                n, per(predicted_poses.bytes, predicted_poses.records), pose_hz,
                predicted_poses.key_frames,
                per(predicted_poses.key_bytes, predicted_poses.key_records),
                per(sampled_poses.bytes + sampled_poses.key_bytes, sampled_poses.records));
        }
        std::printf(
            "%7d overlaps: %.2f avatar-ticks with a part inside another avatar per "
            "avatar-minute (steady state; avoid_avatars %s; %.2f choices an avatar-minute "
            "replaced by the way to rest, as another's choice of the same tick met them; %lld "
            "knockouts in the run, %lld of them staggering as every way to fall met a "
            "neighbour, %lld of those falling onto one)\n",
            n, steady.overlap_ticks / n / (measured_s / 60.0), avoid_avatars ? "on" : "off",
            static_cast<double>(reserve_overrides) / n / (measured_s / 60.0),
            static_cast<long long>(room->summary().knockouts),
            static_cast<long long>(room->summary().staggered_knockouts),
            static_cast<long long>(room->summary().crowded_knockouts));
        std::int64_t ended = 0;
        std::int64_t hit = 0;
        for (const auto& [outcome, count] : room->summary().rockets_ended) {
            const auto before = ended_at_warmup.find(outcome);
            const std::int64_t since =
                count - (before == ended_at_warmup.end() ? 0 : before->second);
            ended += since;
            hit += outcome == "hit" ? since : 0;
        }
        std::printf(
            "%7d rockets: %lld ended, %lld of them hit an avatar (%.1f%%; steady state)\n", n,
            static_cast<long long>(ended), static_cast<long long>(hit),
            ended > 0 ? 100.0 * static_cast<double>(hit) / static_cast<double>(ended) : 0.0);
        std::printf(
            "%7d threats: %.1f%% of the trees in line for new threats waited a tick (%lld of "
            "%lld; steady state)\n",
            n,
            threat_trees + threats_deferred > 0
                ? 100.0 * static_cast<double>(threats_deferred) /
                      static_cast<double>(threat_trees + threats_deferred)
                : 0.0,
            static_cast<long long>(threats_deferred),
            static_cast<long long>(threat_trees + threats_deferred));
        std::fflush(stdout);
        room.reset();
        if (quality.seconds > 0.0) {
            const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
            const float widest =
                *std::max_element(quality_spacings_m.begin(), quality_spacings_m.end());
            const std::string scene_path =
                std::string(FEINT_SCENARIOS_DIR) + "/scenes/" + scene_name + ".json";
            const auto half_extent = [&](float spacing_m) {
                return spacing_m * static_cast<float>(side) / 2.0f;
            };
            DodgeTally alone;
            {
                const world::Scene field = fieldHolding(scene_path, half_extent(widest));
                DodgeRun single = quality;
                single.spacing_m = widest;
                for (int k = 0; k < quality_singles; ++k) {
                    single.seed = static_cast<std::uint32_t>(100 + k);
                    const DodgeTally h = dodgeRun(single, field, graph, volumes);
                    alone.hit += h.hit;
                    alone.ended += h.ended;
                }
            }
            std::printf(
                "%7d quality at %.0f expansions/avatar/s, rockets at most %d alive each, %.1f s "
                "apart at least (Figure 6.23's: 5, 0):\n",
                n, quality.nodes_per_second, quality.max_alive, quality.interval_s);
            std::printf("%7d   alone (%d runs of %.0f s): %.1f%% (%lld of %lld)\n", n,
                        quality_singles, quality.seconds, alone.rate(),
                        static_cast<long long>(alone.hit), static_cast<long long>(alone.ended));
            for (const float spacing_m : quality_spacings_m) {
                const world::Scene field = fieldHolding(scene_path, half_extent(spacing_m));
                // With --avoid-avatars, each crowd twice: blind, then avoiding, the same seeds.
                for (const bool avoid :
                     avoid_avatars ? std::vector<bool>{false, true} : std::vector<bool>{false}) {
                    DodgeRun crowd = quality;
                    crowd.side = side;
                    crowd.spacing_m = spacing_m;
                    crowd.avoid_avatars = avoid;
                    crowd.threads = threads;
                    DodgeTally in_crowd;
                    DodgeTally apart;
                    std::string per_seed;
                    for (int seed = 1; seed <= quality_seeds; ++seed) {
                        crowd.seed = static_cast<std::uint32_t>(seed);
                        crowd.only_target = false;
                        const DodgeTally meet = dodgeRun(crowd, field, graph, volumes);
                        crowd.only_target = true;
                        const DodgeTally own = dodgeRun(crowd, field, graph, volumes);
                        in_crowd += meet;
                        apart += own;
                        char line[64];
                        std::snprintf(line, sizeof line, " %.1f/%.1f", meet.rate(), own.rate());
                        per_seed += line;
                    }
                    std::printf(
                        "%7d   %d avatars %.0f m apart, avoid_avatars %s, rockets hit whoever "
                        "they meet: %.1f%% (%lld of %lld, %lld avatar-ticks inside another); "
                        "only their target: %.1f%% (%lld of %lld, %lld inside)\n",
                        n, side * side, static_cast<double>(spacing_m), avoid ? "on" : "off",
                        in_crowd.rate(), static_cast<long long>(in_crowd.hit),
                        static_cast<long long>(in_crowd.ended),
                        static_cast<long long>(in_crowd.overlap_ticks), apart.rate(),
                        static_cast<long long>(apart.hit), static_cast<long long>(apart.ended),
                        static_cast<long long>(apart.overlap_ticks));
                    if (quality_seeds > 1) {
                        std::printf("%7d     by seed (whoever they meet/only their target):%s\n", n,
                                    per_seed.c_str());
                    }
                    if (avoid) {
                        std::printf(
                            "%7d     (of %lld commits, %lld met a reservation first and %lld "
                            "found nothing clear; only their target: %lld, %lld and %lld)\n",
                            n, static_cast<long long>(in_crowd.commits),
                            static_cast<long long>(in_crowd.refusals),
                            static_cast<long long>(in_crowd.stops),
                            static_cast<long long>(apart.commits),
                            static_cast<long long>(apart.refusals),
                            static_cast<long long>(apart.stops));
                    }
                    std::fflush(stdout);
                }
            }
            std::fflush(stdout);
        }
    }
    return 0;
}
