// feint-bench-tick: the server's tick with N dodging avatars under random rockets, in process
// (a real net::Room, its outputs counted instead of sent). Prints tick p50/p99 and per-phase
// times at 60 Hz for each N, what the adaptive budget did, and the bytes per avatar per second
// that the segment stream costs every client. A benchmark: it prints, it asserts nothing.

#include "TestPaths.h"

#include "motion/MotionLibraryFile.h"
#include "net/Room.h"
#include "protocol/PoseCodec.h"
#include "sim/RoomScenario.h"
#include "world/ClipVolumes.h"
#include "world/Scene.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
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

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"feint-bench-tick: tick times and stream bandwidth for crowds of dodging avatars"};
    std::vector<int> counts{100, 500, 1000};
    double seconds = 20.0;
    std::int64_t total_nodes = 60000;
    std::size_t threads = std::max(1u, std::thread::hardware_concurrency()) - 1;
    std::string scene_name = "open_field";
    app.add_option("--avatars", counts, "Crowd sizes to run")->capture_default_str();
    app.add_option("--seconds", seconds, "Simulated seconds per crowd (run in real time)")
        ->capture_default_str();
    app.add_option("--total-nodes", total_nodes,
                   "Planning budget per tick, split across avatars (adaptive: shrinks when a "
                   "tick runs long)")
        ->capture_default_str();
    app.add_option("--planner-threads", threads, "Planner worker threads")->capture_default_str();
    app.add_option("--scene", scene_name, "Scene")->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    const motion::MotionLibrary library =
        motion::loadMotionLibrary(std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json");
    const world::ClipVolumes volumes(library);
    const world::Scene scene =
        world::Scene::load(std::string(FEINT_SCENARIOS_DIR) + "/scenes/" + scene_name + ".json");
    std::printf(
        "tick at 60 Hz on %u hardware threads, planner threads %zu, total budget %lld "
        "nodes/tick (adaptive), %s, %.0f s per run\n",
        std::thread::hardware_concurrency(), threads, static_cast<long long>(total_nodes),
        scene_name.c_str(), seconds);
    std::printf("%7s %9s %9s %9s %9s %9s %10s %11s %12s %12s\n", "avatars", "tick_p50", "tick_p99",
                "plan_p99", "world_p99", "pub_p99", "min_scale", "exp/avatar", "B/avatar/s",
                "pose B/av");
    for (int n : counts) {
        sim::RoomScenario scenario;
        scenario.name = "bench";
        scenario.scene = scene_name;
        scenario.avatar_count = n;
        scenario.avatar_spacing_m = 3.0;
        scenario.launcher_enabled = true;
        scenario.launcher.pitch_deg = 0.0;
        scenario.launcher.dist_m = 30.0;
        scenario.launcher.speed_mps = 20.0;
        scenario.launcher.max_alive = 1;
        scenario.launcher.min_interval_s = 3.0;
        scenario.simulation.tick_hz = 60.0;
        scenario.simulation.count_collisions = false;
        scenario.simulation.planner_threads = threads;
        scenario.simulation.planner.node_capacity = 4096;
        scenario.simulation.budget.total_nodes_per_tick = total_nodes;
        scenario.simulation.budget.adaptive = true;
        scenario.simulation.world.max_avatars = static_cast<std::size_t>(n) + 8;
        scenario.simulation.world.max_rockets = static_cast<std::size_t>(n) * 2 + 64;
        std::size_t broadcast_bytes = 0;
        net::Room room("bench", scenario, scene, library, volumes, 1, nullptr,
                       [&](std::vector<net::RoomOutput> outs) {
                           for (const net::RoomOutput& o : outs) {
                               if (o.session == 0) {
                                   broadcast_bytes += o.payload->size();
                               }
                           }
                       });
        using Clock = std::chrono::steady_clock;
        const auto period =
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / 60.0));
        const int ticks = static_cast<int>(seconds * 60.0);
        const int warmup = std::min(ticks / 4, 120);
        std::vector<double> tick_ms;
        Clock::time_point next = Clock::now();
        std::size_t bytes_at_warmup = 0;
        for (int t = 0; t < ticks; ++t) {
            const Clock::time_point start = Clock::now();
            room.tickOnce();
            const double ms =
                std::chrono::duration<double, std::milli>(Clock::now() - start).count();
            if (t == warmup) {
                bytes_at_warmup = broadcast_bytes;
            }
            if (t >= warmup) {
                tick_ms.push_back(ms);
            }
            next += period;
            if (Clock::now() < next) {
                std::this_thread::sleep_until(next);  // pacing the 60 Hz tick
            } else {
                next = Clock::now();
            }
        }
        const net::RoomSummary s = room.summary();
        const double measured_s = (ticks - warmup) / 60.0;
        const double bytes_per_avatar_s =
            static_cast<double>(broadcast_bytes - bytes_at_warmup) / measured_s / n;
        const double pose_bytes = static_cast<double>(protocol::kPoseAvatarBytes);
        std::printf("%7d %8.2fms %8.2fms %8.2fms %8.2fms %8.2fms %10.3f %11.1f %12.1f %12.0f\n", n,
                    pct(tick_ms, 0.5), pct(tick_ms, 0.99), s.plan_p99_ms, s.world_p99_ms,
                    s.publish_p99_ms, s.min_budget_scale,
                    static_cast<double>(s.expansions) / static_cast<double>(s.ticks) / n,
                    bytes_per_avatar_s, pose_bytes);
        std::fflush(stdout);
    }
    return 0;
}
