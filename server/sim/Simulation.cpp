#include "sim/Simulation.h"

#include "motion/SegmentPlayback.h"
#include "planner/RocketIndex.h"
#include "sim/CommandDirection.h"
#include "world/AvatarCollision.h"
#include "world/Scene.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

namespace feint::sim {

namespace {

/// The first of a range of (rocket id, predicted end) sorted by id whose id is not below id.
template <typename It>
It rocketEndOf(It first, It last, std::uint32_t id) {
    return std::lower_bound(
        first, last, id,
        [](const std::pair<std::uint32_t, double>& e, std::uint32_t x) { return e.first < x; });
}

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

Simulation::Simulation(const world::Scene& scene, const motion::MotionGraph& graph,
                       const world::ClipVolumes& volumes, SimulationSettings settings)
    : Simulation(scene, nullptr, &graph, graph.pieces(), volumes, std::move(settings)) {}

Simulation::Simulation(const world::Scene& scene, const motion::MotionLibrary& library,
                       const world::ClipVolumes& volumes, SimulationSettings settings)
    : Simulation(scene,
                 std::make_shared<const motion::MotionGraph>(
                     library, motion::MotionGraphSettings{motion::MotionGraphKind::Thesis}),
                 nullptr, library, volumes, std::move(settings)) {}

Simulation::Simulation(const world::Scene& scene, std::shared_ptr<const motion::MotionGraph> owned,
                       const motion::MotionGraph* graph, const motion::MotionLibrary& library,
                       const world::ClipVolumes& volumes, SimulationSettings settings)
    : m_scene(scene),
      m_owned_graph(std::move(owned)),
      m_graph(graph != nullptr ? *graph : *m_owned_graph),
      m_library(library),
      m_settings(settings),
      m_world(scene, library, volumes, settings.world),
      m_context{&library, &volumes, &scene, &m_graph, nullptr, &m_forecast},
      m_adaptive(1.0 / settings.tick_hz, settings.budget.adaptive_plan_share),
      m_schedule(settings.budget.commit_lead_ticks, settings.budget.min_commits_per_tick) {
    m_context.avatars = &m_overlaps.grid();  // m_overlaps is made after m_context
    // A warps graph's trees branch as the thesis' beyond warp_depth: their size follows the
    // source clips' successors, not the variants'. Knockout clips are never planned: they
    // count for neither.
    const motion::MotionLibrary& branching =
        m_graph.settings().kind == motion::MotionGraphKind::Warps ? m_graph.source() : library;
    std::size_t successors = 0;
    std::size_t planned = 0;
    for (const motion::Clip& clip : branching.clips()) {
        successors += clip.knockout ? 0 : clip.next.size();
        planned += clip.knockout ? 0 : 1;
    }
    if (planned > 0) {
        m_mean_successors = static_cast<double>(successors) / static_cast<double>(planned);
    }
    // Shorter pieces than clips: a tree needs that many more nodes to see as far ahead.
    const auto meanAdvance = [](const motion::MotionLibrary& lib) {
        double sum = 0.0;
        std::size_t count = 0;
        for (const motion::Clip& clip : lib.clips()) {
            if (!clip.knockout) {
                sum += lib.advanceSeconds(clip.id);
                ++count;
            }
        }
        return sum / static_cast<double>(std::max<std::size_t>(1, count));
    };
    m_nodes_per_clip = std::max(1.0, meanAdvance(m_graph.source()) / meanAdvance(m_library));
    if (settings.planner.avoid_avatars && settings.planner.avoid_avatars_reserve) {
        m_stops = std::make_unique<const motion::StopPaths>(library);
        m_context.stops = m_stops.get();
        m_forecast.setStopPaths(m_stops.get());
    }
    m_agents.reserve(settings.world.max_avatars);
    if (settings.planner_threads > 0) {
        m_pool = std::make_unique<WorkerPool>(settings.planner_threads);
    }
}

std::optional<world::AvatarHandle> Simulation::addAvatar(const motion::Placement& placement,
                                                         int clip) {
    if (clip < 1 || clip > static_cast<int>(m_graph.source().clips().size())) {
        return std::nullopt;
    }
    const std::optional<world::AvatarHandle> handle =
        m_world.spawnAvatar(placement, m_graph.firstPiece(clip));
    if (!handle) {
        return std::nullopt;
    }
    Agent a;
    a.handle = *handle;
    a.tree = std::make_unique<planner::MotionTree>(m_context, m_settings.planner);
    const world::Avatar* avatar = m_world.avatar(*handle);
    a.tree->reset(avatar->segments.back(), static_cast<float>(avatar->health));
    a.dither.emplace(m_graph.source());
    a.tree->setSelf(*handle);
    m_agents.push_back(std::move(a));
    return handle;
}

void Simulation::setCommand(world::AvatarHandle avatar, std::optional<world::Command> command) {
    setCommandDirection(
        avatar, command ? std::optional<glm::vec2>(commandDirection(*command, m_scene.forward()))
                        : std::nullopt);
}

void Simulation::setCommandDirection(world::AvatarHandle avatar,
                                     std::optional<glm::vec2> direction) {
    if (Agent* a = agent(avatar)) {
        const bool same = direction.has_value() == a->command.has_value() &&
                          (!direction || glm::distance(*direction, *a->command) < 1e-3f);
        if (!same && a->dither) {
            a->dither->commandChanged();
            a->loop.reset();
        }
        if (!same) {
            a->giving_way.reset();  // a new command: whatever it gave way to is its own again
            a->progress.reset();
        }
        a->command = direction;
        a->command_dirty = true;
    }
}

bool Simulation::collapseMeetsScene(int clip, const motion::Placement& placement) const {
    motion::MotionSegment s{m_graph.firstPiece(clip), m_world.time(), placement};
    for (int guard = 0; guard < 1000; ++guard) {
        if (world::firstCollidingFrame(m_scene, *m_context.volumes, s.clip, s.placement,
                                       s.start_time_s, 0, m_library.clip(s.clip).frameCount())) {
            return true;
        }
        const int goes_on = m_library.clip(s.clip).goes_on;
        if (goes_on == 0 || m_graph.piece(goes_on).clip != clip) {
            break;  // the clip's last piece
        }
        s = motion::followingSegment(m_library, s, goes_on);
    }
    return false;
}

std::optional<double> Simulation::meetsNeighbours(world::AvatarHandle avatar, int clip,
                                                  const motion::Placement& placement) {
    const Agent* a = agent(avatar);
    if (a == nullptr || !m_stops) {
        return std::nullopt;
    }
    const std::size_t hint = static_cast<std::size_t>(a - m_agents.data());
    const std::optional<std::size_t> i = m_forecast.indexOf(avatar, hint);
    if (!i || m_overlaps.grid().size() != m_forecast.size()) {
        return std::nullopt;
    }
    m_reserve_motion.clear();
    m_reserve_motion.push_back({m_graph.firstPiece(clip), m_world.time(), placement});
    world::AvatarForecast::appendWayToRest(m_library, *m_stops, m_reserve_motion,
                                           m_world.time() + world::AvatarForecast::kMaxWindowS);
    return m_forecast.firstContact(m_overlaps.grid(), *i, m_reserve_motion, nullptr);
}

bool Simulation::placeIsClear(world::AvatarHandle avatar, const motion::Placement& placement,
                              int clip) {
    return !collapseMeetsScene(clip, placement) && !meetsNeighbours(avatar, clip, placement);
}

Simulation::Fall Simulation::wayToFall(world::AvatarHandle avatar, int clip,
                                       const motion::Placement& at) {
    // A collapse falls about a metre the way the avatar faces: it falls so, or else a quarter
    // turn to either side, the way back, or an eighth or three eighths of a turn to either side,
    // whichever first meets nothing of the scene nor any neighbour's reservation (its committed
    // motion and its way to rest); of those that meet only neighbours, the one that meets them
    // latest.
    constexpr float kQuarter = 1.57079633f;
    constexpr float kEighth = 0.5f * kQuarter;
    Fall latest{at, true};
    double latest_s = -1e300;
    for (const float turn : {0.0f, kQuarter, -kQuarter, 2.0f * kQuarter, kEighth, -kEighth,
                             3.0f * kEighth, -3.0f * kEighth}) {
        motion::Placement p = at;
        p.yaw = motion::wrapAngle(at.yaw + turn);
        if (collapseMeetsScene(clip, p)) {
            continue;
        }
        const std::optional<double> contact_s = meetsNeighbours(avatar, clip, p);
        if (!contact_s) {
            return {p, true};
        }
        if (*contact_s > latest_s) {
            latest = {p, false};
            latest_s = *contact_s;
        }
    }
    return latest;
}

bool Simulation::knockOut(world::AvatarHandle avatar, int clip) {
    Agent* a = agent(avatar);
    std::optional<motion::Placement> at = placementOf(avatar);
    if (a == nullptr || a->down || !at || clip < 1 ||
        clip > static_cast<int>(m_graph.source().clips().size())) {
        return false;
    }
    const Fall fall = wayToFall(avatar, clip, *at);
    // No way clear: it staggers on along its reservation, which every neighbour keeps clear
    // of, if that reservation ends at rest (the way the world phase plays it on).
    const int last =
        a->prepared.empty() ? m_world.avatar(avatar)->segments.back().clip : a->prepared.back();
    if (!fall.clear && m_stops && m_stops->reachesRest(last)) {
        a->stagger_clip = clip;
        a->stagger_until_s = m_world.time() + kMostStaggerS;
        ++m_staggered_knockouts;
    } else if (!collapse(*a, fall.placement, clip, fall.clear)) {
        return false;
    }
    a->down = true;
    a->giving_way.reset();
    a->progress.reset();
    if (avatar.index >= m_down_slots.size()) {
        m_down_slots.resize(avatar.index + 1, 0);
    }
    m_down_slots[avatar.index] = 1;
    a->loop.reset();
    return true;
}

bool Simulation::collapse(Agent& a, const motion::Placement& at, int clip, bool clear) {
    if (!m_world.restartMotion(a.handle, at, m_graph.firstPiece(clip))) {
        return false;
    }
    a.stagger_clip = 0;
    a.prepared.clear();
    retakeRestarted(a);
    if (!clear) {
        ++m_crowded_knockouts;
    }
    m_moved.push_back(a.handle);  // the neighbours' trees look again
    for (world::WorldEvent& e : m_world.drainEvents()) {
        m_events.push_back(std::move(e));
    }
    return true;
}

void Simulation::fallStaggering() {
    for (Agent& a : m_agents) {
        if (a.stagger_clip == 0) {
            continue;
        }
        const std::optional<motion::Placement> at = placementOf(a.handle);
        if (!at) {
            continue;
        }
        const Fall fall = wayToFall(a.handle, a.stagger_clip, *at);
        if (fall.clear || m_world.time() >= a.stagger_until_s - 1e-9) {
            collapse(a, fall.placement, a.stagger_clip, fall.clear);
        }
    }
}

bool Simulation::respawn(world::AvatarHandle avatar, const motion::Placement& placement, int clip) {
    Agent* a = agent(avatar);
    if (a == nullptr || clip < 1 || clip > static_cast<int>(m_graph.source().clips().size()) ||
        !m_world.respawnAvatar(avatar, placement, m_graph.firstPiece(clip))) {
        return false;
    }
    const world::Avatar* w = m_world.avatar(avatar);
    a->down = false;
    a->stagger_clip = 0;
    a->giving_way.reset();
    a->progress.reset();
    if (avatar.index < m_down_slots.size()) {
        m_down_slots[avatar.index] = 0;
    }
    a->prepared.clear();
    retakeRestarted(*a);
    a->loop.reset();
    a->health.reset();
    a->accrued_nodes = 0.0;
    a->command_dirty = true;
    a->tree->reset(w->segments.back(), static_cast<float>(w->health));
    a->dither.emplace(m_graph.source());
    m_moved.push_back(avatar);
    for (world::WorldEvent& e : m_world.drainEvents()) {
        m_events.push_back(std::move(e));
    }
    return true;
}

void Simulation::retakeRestarted(const Agent& a) {
    const std::size_t hint = static_cast<std::size_t>(&a - m_agents.data());
    if (const std::optional<std::size_t> i = m_forecast.indexOf(a.handle, hint);
        i && m_stops != nullptr) {
        m_forecast.retakeRestarted(*i, m_world);
    }
}

bool Simulation::knockedOut(world::AvatarHandle avatar) const {
    const Agent* a = agent(avatar);
    return a != nullptr && a->down;
}

void Simulation::addLauncher(const world::RocketLauncherSettings& settings,
                             world::AvatarHandle target) {
    m_launchers.push_back({world::RocketLauncher(settings), target});
}

Simulation::Agent* Simulation::agent(world::AvatarHandle avatar) {
    for (Agent& a : m_agents) {
        if (a.handle == avatar) {
            return &a;
        }
    }
    return nullptr;
}

const Simulation::Agent* Simulation::agent(world::AvatarHandle avatar) const {
    for (const Agent& a : m_agents) {
        if (a.handle == avatar) {
            return &a;
        }
    }
    return nullptr;
}

const planner::MotionTree* Simulation::tree(world::AvatarHandle avatar) const {
    const Agent* a = agent(avatar);
    return a ? a->tree.get() : nullptr;
}

std::optional<motion::Placement> Simulation::placementOf(world::AvatarHandle avatar) const {
    return m_world.groundAt(avatar, m_world.time());
}

const AvatarStats* Simulation::stats(world::AvatarHandle avatar) const {
    const Agent* a = agent(avatar);
    return a ? &a->stats : nullptr;
}

void Simulation::tick(const std::function<void()>& apply_inputs) {
    m_profile = TickProfile{};
    m_events.clear();
    Clock::time_point start = Clock::now();
    if (apply_inputs) {
        apply_inputs();
    }
    m_profile.inputs_s = secondsSince(start);
    start = Clock::now();
    worldPhase();
    m_profile.world_s = secondsSince(start);
    start = Clock::now();
    planPhase();
    m_profile.plan_s = secondsSince(start);
    start = Clock::now();
    publishPhase();
    fallStaggering();
    m_profile.publish_s = secondsSince(start);
    ++m_ticks;
    if (m_settings.budget.adaptive) {
        m_adaptive.observe(
            m_profile.plan_s, m_profile.expansions,
            m_profile.rescored_nodes + m_profile.analysed_nodes + m_profile.freed_nodes,
            m_profile.commit_visits_expected, m_profile.total_s() - m_profile.plan_s);
    }
}

void Simulation::runUntil(double t_s) {
    const double dt = 1.0 / m_settings.tick_hz;
    while (m_world.time() + 0.5 * dt < t_s) {
        tick();
    }
}

void Simulation::forEachIndex(std::size_t n, const std::function<void(std::size_t)>& body) {
    world::forEachIndex(parallelFor(), n, body);
}

world::ParallelFor Simulation::parallelFor() {
    if (!m_pool) {
        return {};
    }
    return [this](std::size_t n, const std::function<void(std::size_t)>& body) {
        m_pool->run(n, body);
    };
}

void Simulation::applyCommits(std::size_t i) {
    Agent& a = m_agents[i];
    const auto append = [&](int clip) {
        const int last = m_world.avatar(a.handle)->segments.back().clip;
        if (m_world.appendSegment(a.handle, clip) != world::AppendResult::Appended) {
            return false;  // cannot happen: the tree only holds successors of its root
        }
        ++a.stats.commits;
        if (!m_stops) {
            m_moved.push_back(a.handle);  // with reservations: when it chose (reserve())
        }
        if (!m_graph.continues(last, clip)) {
            const int source = m_graph.piece(clip).clip;
            ++a.stats.clips_used[source];
            if (m_graph.piece(clip).warp >= 0) {
                ++a.stats.warped_clips;
                ++m_profile.warped_clips;
            }
            if (m_settings.record_clip_sequence) {
                a.stats.clip_sequence.push_back(source);
            }
            const double start = m_world.avatar(a.handle)->segments.back().start_time_s;
            if (a.command && a.dither) {
                if (const auto loop = a.dither->started(source, start)) {
                    ++a.stats.loops;
                    ++m_profile.loops;
                    a.loop = loop;
                }
            }
        }
        ++m_profile.commits;
        return true;
    };
    const double dt = 1.0 / m_settings.tick_hz;
    if (a.down) {
        // Knocked out: the knockout clip's first successor (it lies on), never the tree's;
        // staggering, its reservation (what its tree chose, then its way to rest).
        for (std::optional<double> due = m_world.nextSegmentTime(a.handle);
             due && *due <= m_world.time() + dt; due = m_world.nextSegmentTime(a.handle)) {
            const int last = m_world.avatar(a.handle)->segments.back().clip;
            const std::vector<int>& next = m_library.clip(last).next;
            int clip = next.empty() ? 0 : next.front();
            if (a.stagger_clip != 0) {
                clip = a.prepared.empty() ? m_stops->next(last) : a.prepared.front();
            }
            if (clip == 0 ||
                m_world.appendSegment(a.handle, clip) != world::AppendResult::Appended) {
                break;
            }
            if (a.stagger_clip != 0 && !a.prepared.empty()) {
                a.prepared.erase(a.prepared.begin());
            }
            m_moved.push_back(a.handle);
        }
        return;
    }
    std::size_t applied = 0;
    for (; applied < a.prepared.size(); ++applied) {
        const std::optional<double> due = m_world.nextSegmentTime(a.handle);
        if (!due || *due > m_world.time() + dt || !append(a.prepared[applied])) {
            break;
        }
    }
    a.prepared.erase(a.prepared.begin(), a.prepared.begin() + static_cast<std::ptrdiff_t>(applied));
    while (a.prepared.empty()) {
        const std::optional<double> due = m_world.nextSegmentTime(a.handle);
        if (!due || *due > m_world.time() + dt) {
            break;
        }
        const planner::TreeCounters before = a.tree->counters();
        updateTree(a);
        const motion::MotionSegment next = a.tree->commit();
        const planner::TreeCounters& after = a.tree->counters();
        m_profile.tick_thread_nodes += (after.analysed_nodes - before.analysed_nodes) +
                                       (after.rescored_nodes - before.rescored_nodes) +
                                       (after.freed_nodes - before.freed_nodes);
        ++m_profile.late_commits;
        a.prepared.push_back(next.clip);
        reserve(i, a.prepared.size() - 1);
        const int clip = a.prepared.front();
        a.prepared.erase(a.prepared.begin());
        if (!append(clip)) {
            break;
        }
    }
}

void Simulation::reserve(std::size_t i, std::size_t first, const std::vector<std::uint8_t>* only) {
    Agent& a = m_agents[i];
    const world::Avatar* avatar = m_world.avatar(a.handle);
    if (!m_stops || avatar == nullptr || first >= a.prepared.size() ||
        m_forecast.indexOf(a.handle, i) != std::optional<std::size_t>(i) ||
        m_overlaps.grid().size() != m_forecast.size()) {
        return;  // alone, or joined since the forecast was built: nothing to keep clear of
    }
    motion::MotionSegment before = avatar->segments.back();
    for (std::size_t k = 0; k < first; ++k) {
        before = motion::followingSegment(m_library, before, a.prepared[k]);
    }
    m_reserve_motion.clear();
    motion::MotionSegment s = before;
    for (std::size_t k = first; k < a.prepared.size(); ++k) {
        s = motion::followingSegment(m_library, s, a.prepared[k]);
        m_reserve_motion.push_back(s);
    }
    world::AvatarForecast::appendWayToRest(m_library, *m_stops, m_reserve_motion,
                                           m_forecast.time() + world::AvatarForecast::kMaxWindowS);
    const bool taken = only != nullptr;  // keepReservationsApart took it already
    // A clip with no way to rest (every clip of a graph whose resting clip is cut into pieces
    // that play on one another, none its own successor: the exits graph's) has nothing to play
    // instead: it keeps what it chose, as overriding would leave it fewer clips than it chose,
    // or none.
    if (m_stops->reachesRest(before.clip) &&
        m_forecast.firstContact(m_overlaps.grid(), i, m_reserve_motion, only)) {
        // Its old reservation is clear (every commit since kept clear of it): play its way to
        // rest instead, as many clips as it chose.
        const std::size_t chosen = a.prepared.size() - first;
        a.prepared.resize(first);
        s = before;
        for (std::size_t k = 0; k < chosen && m_stops->reachesRest(s.clip); ++k) {
            s = motion::followingSegment(m_library, s, m_stops->next(s.clip));
            a.prepared.push_back(s.clip);
        }
        a.tree->restart(s);
        ++m_profile.reserve_overrides;
        m_forecast.retake(i, m_world, &a.prepared);
    } else if (!taken) {
        m_forecast.retake(i, m_world, &a.prepared);
    }
    if (!taken) {
        m_forecast.refreshReach();  // a late commit (the world phase's): none follows
    }
    m_moved.push_back(a.handle);
}

void Simulation::keepReservationsApart() {
    if (!m_stops) {
        return;
    }
    m_committers.clear();
    for (std::size_t i = 0; i < m_agents.size(); ++i) {
        if (m_agents[i].prepared.size() > m_agents[i].prepared_before &&
            m_forecast.indexOf(m_agents[i].handle, i) == std::optional<std::size_t>(i)) {
            m_committers.push_back(i);
        }
    }
    if (m_committers.empty() || m_overlaps.grid().size() != m_forecast.size()) {
        return;
    }
    // Their new reservations, each on its own: every tree checked what it chose against every
    // reservation as the tick began.
    const auto take = [&](std::size_t k) {
        const std::size_t i = m_committers[k];
        m_forecast.retake(i, m_world, &m_agents[i].prepared);
    };
    forEachIndex(m_committers.size(), take);
    m_forecast.refreshReach();
    // The trees chose blind to each other's choices in this tick: each in turn against those
    // before it (what it chose, or the way to rest it plays instead).
    m_checked.assign(m_forecast.size(), 0);
    for (const std::size_t i : m_committers) {
        reserve(i, m_agents[i].prepared_before, &m_checked);
        m_checked[i] = 1;
    }
    m_forecast.refreshReach();
}

void Simulation::updateTree(Agent& a) {
    if (a.command_dirty) {
        a.tree->setCommand(steering(a));
        a.command_dirty = false;
    }
    if (a.health) {
        a.tree->setHealth(*a.health);
        a.health.reset();
    }
    if (a.loop) {
        a.tree->breakLoop(a.loop->first, a.loop->second);
        a.loop.reset();
    }
}

std::optional<double> Simulation::nextChoiceDue(const Agent& a) const {
    std::optional<double> due = m_world.nextSegmentTime(a.handle);
    // The world appends a clip at its predecessor's start plus advanceSeconds: the same sums.
    for (std::size_t i = 0; due && i < a.prepared.size(); ++i) {
        *due += m_library.advanceSeconds(a.prepared[i]);
    }
    return due;
}

void Simulation::prepareCommits(Agent& a) {
    std::optional<double> due = nextChoiceDue(a);
    while (due && *due <= a.prepare_by) {
        const motion::MotionSegment next = a.tree->commit();
        a.prepared.push_back(next.clip);
        *due += m_library.advanceSeconds(next.clip);
    }
    a.prepare_by = -1e300;
}

void Simulation::worldPhase() {
    const double dt = 1.0 / m_settings.tick_hz;
    for (Launcher& l : m_launchers) {
        // A launcher holds its fire while its avatar lies knocked out.
        if (l.target.index >= m_down_slots.size() || m_down_slots[l.target.index] == 0) {
            l.launcher.update(m_world, l.target);
        }
    }
    m_world.step(dt, parallelFor());
    std::vector<world::WorldEvent> events = m_world.drainEvents();
    for (const world::WorldEvent& e : events) {
        if (e.kind == world::WorldEventKind::RocketHit) {
            if (Agent* a = agent(e.avatar)) {
                a->health = static_cast<float>(e.health_after);
            }
        }
        if (e.kind == world::WorldEventKind::RocketHit ||
            e.kind == world::WorldEventKind::RocketExploded ||
            e.kind == world::WorldEventKind::RocketExpired) {
            const auto it = rocketEndOf(m_rocket_end_s.begin(), m_rocket_end_s.end(), e.rocket_id);
            if (it != m_rocket_end_s.end() && it->first == e.rocket_id) {
                m_rocket_end_s.erase(it);
            }
        }
    }
    // Every avatar whose clip reaches its blend window before the next tick ends plays on.
    for (std::size_t i = 0; i < m_agents.size(); ++i) {
        Agent& a = m_agents[i];
        applyCommits(i);
        if (m_settings.count_collisions) {
            motion::PartBoxes boxes{};
            if (m_world.partBoxesAt(a.handle, m_world.time(), boxes)) {
                for (const motion::Aabb& box : boxes) {
                    if (m_scene.overlapsStatic(box) ||
                        m_scene.overlapsMoving(box, m_world.time())) {
                        ++a.stats.collision_ticks;
                        break;
                    }
                }
            }
        }
    }
    // Where every avatar stands now: counted for overlaps, and the trees' neighbours when they
    // avoid each other (the grid is read in the plan phase).
    if ((m_settings.count_overlaps || m_settings.planner.avoid_avatars) && m_agents.size() > 1) {
        m_handles.clear();
        for (const Agent& a : m_agents) {
            m_handles.push_back(a.handle);
        }
        const world::ParallelFor each = parallelFor();
        m_overlaps.find(m_world, m_handles, m_world.time(), m_overlapping, each);
        if (m_settings.planner.avoid_avatars) {
            m_forecast.build(m_world, m_handles, m_world.time(),
                             m_settings.planner.avoid_avatars_horizon_s, each,
                             [&](std::size_t i) { return &m_agents[i].prepared; });
        }
        for (std::size_t i = 0; i < m_agents.size(); ++i) {
            if (m_settings.count_overlaps && m_overlapping[i]) {
                ++m_agents[i].stats.overlap_ticks;
                ++m_profile.overlap_ticks;
            }
        }
    }
    for (world::WorldEvent& e : m_world.drainEvents()) {
        events.push_back(std::move(e));
    }
    m_pending = std::move(events);
}

planner::Threats Simulation::threatsNow() {
    static std::atomic<std::uint64_t> next_serial{1};
    planner::Threats threats;
    threats.serial = next_serial.fetch_add(1, std::memory_order_relaxed);
    const std::vector<world::RocketHandle> live = m_world.rockets();
    threats.rockets.reserve(live.size());
    const std::size_t known = m_rocket_end_s.size();
    for (const world::RocketHandle h : live) {
        const world::Rocket* r = m_world.rocket(h);
        if (r == nullptr) {
            continue;
        }
        const auto end = m_rocket_end_s.begin() + static_cast<std::ptrdiff_t>(known);
        const auto it = rocketEndOf(m_rocket_end_s.begin(), end, r->id);
        double end_s = 0.0;
        if (it != end && it->first == r->id) {
            end_s = it->second;
        } else {
            // Predict where it ends: its first obstacle contact over its lifetime, else expiry.
            const glm::vec3 last = r->positionAt(r->expiryTime());
            const std::optional<world::SceneContact> contact =
                m_scene.firstContact(r->origin, last, r->launch_time_s);
            end_s =
                contact ? r->launch_time_s + contact->fraction * r->lifetime_s : r->expiryTime();
            m_rocket_end_s.emplace_back(r->id, end_s);
        }
        threats.rockets.push_back({r->id, r->origin, r->velocity, r->launch_time_s, end_s});
    }
    // The rockets seen first this tick were launched after all the others, so they sort after
    // them; among themselves they come in the world's slot order.
    const auto fresh = m_rocket_end_s.begin() + static_cast<std::ptrdiff_t>(known);
    std::sort(fresh, m_rocket_end_s.end());
    std::inplace_merge(m_rocket_end_s.begin(), fresh, m_rocket_end_s.end());
    threats.index = std::make_shared<const planner::RocketIndex>(threats.rockets);
    return threats;
}

std::optional<glm::vec2> Simulation::steering(const Agent& a) {
    return a.giving_way ? a.giving_way : a.command;
}

void Simulation::giveWay() {
    const world::AvatarGrid& grid = m_overlaps.grid();
    if (!m_settings.give_way || !m_settings.planner.avoid_avatars ||
        grid.size() != m_agents.size()) {
        return;
    }
    const double now = m_world.time();
    for (std::size_t i = 0; i < m_agents.size(); ++i) {
        Agent& a = m_agents[i];
        if (a.giving_way && now >= a.give_way_until_s) {
            a.giving_way.reset();
            a.command_dirty = true;
            a.progress.reset();
        }
        if (a.giving_way) {
            continue;
        }
        if (!a.command || a.down || a.tree->dodging()) {
            a.progress.reset();  // not steered by its command alone: nothing holds it up
            continue;
        }
        a.progress.observe(now, grid.position(i), *a.command);
    }
    for (std::size_t i = 0; i < m_agents.size(); ++i) {
        Agent& a = m_agents[i];
        if (a.giving_way || !a.command || a.down || !a.progress.held()) {
            continue;
        }
        const glm::vec2 at = grid.position(i);
        std::optional<std::size_t> yields_to;
        bool way_back_free = true;  // no one near behind it: it has the room to give way
        grid.forEachNear(at, kGiveWayNearM, [&](std::size_t j) {
            const Agent& b = m_agents[j];
            if (j == i) {
                return;
            }
            if (glm::dot(grid.position(j) - at, *a.command) <= 0.0f) {
                way_back_free = false;
                return;
            }
            if (yields_to || b.handle.index >= a.handle.index || !b.command || b.down ||
                b.giving_way || !b.progress.held() || glm::dot(*a.command, *b.command) > -0.5f) {
                return;
            }
            yields_to = j;
        });
        if (!yields_to || !way_back_free) {
            continue;
        }
        a.giving_way = m_agents[*yields_to].command;  // ahead of it, out of its way
        a.give_way_until_s = now + kGiveWayS;
        a.command_dirty = true;
        ++a.stats.give_ways;
        ++m_give_ways;
    }
}

void Simulation::planPhase() {
    giveWay();
    const planner::Threats threats = threatsNow();
    // The avatars that committed new motion in each of the last avatar_recheck_ticks world
    // phases, and (with avoid_avatars) their union: what a tree whose turn it is to check its
    // nodes against its neighbours again takes.
    const std::size_t recheck_ticks =
        static_cast<std::size_t>(std::max(1, m_settings.budget.avatar_recheck_ticks));
    m_moved_recent.push_back(std::move(m_moved));
    m_moved.clear();
    while (m_moved_recent.size() > recheck_ticks) {
        m_moved_recent.pop_front();
    }
    m_moved_window.clear();
    if (m_settings.planner.avoid_avatars) {
        for (const std::vector<world::AvatarHandle>& moved : m_moved_recent) {
            m_moved_window.insert(m_moved_window.end(), moved.begin(), moved.end());
        }
        std::sort(m_moved_window.begin(), m_moved_window.end());
        m_moved_window.erase(std::unique(m_moved_window.begin(), m_moved_window.end()),
                             m_moved_window.end());
    }
    // Who chooses this tick: everyone whose clip the next world phase must append (due before
    // its step's end), and early, some of those due soon when many fall due together.
    const double dt = 1.0 / m_settings.tick_hz;
    const double must_by = m_world.time() + 2.0 * dt;
    std::vector<CommitCandidate> candidates;
    candidates.reserve(m_agents.size());
    // Each avatar's due time, on the worker pool (a walk to its last segment each, which
    // missed the cache for a crowd); NaN for an avatar that has none.
    std::vector<double> due_by_agent(m_agents.size(), 0.0);
    forEachIndex(m_agents.size(), [&](std::size_t i) {
        due_by_agent[i] =
            nextChoiceDue(m_agents[i]).value_or(std::numeric_limits<double>::quiet_NaN());
    });
    for (std::size_t i = 0; i < m_agents.size(); ++i) {
        if (!std::isnan(due_by_agent[i]) && !m_agents[i].down) {
            candidates.push_back({i, due_by_agent[i]});
        }
    }
    for (const std::size_t i : m_schedule.chooseNow(std::move(candidates), must_by, dt)) {
        m_agents[i].prepare_by = std::max(must_by, due_by_agent[i]);
        ++m_profile.prepared_commits;
        // A commit visits every node once to analyse, and once more to free it or, kept, to
        // re-score it.
        m_profile.commit_visits_expected +=
            2 * static_cast<std::int64_t>(m_agents[i].tree->nodeCount());
    }
    const PlanBudgetSettings& b = m_settings.budget;
    const double avatars = static_cast<double>(m_agents.size());
    // The budget: each avatar's share of expansions this tick, before the adaptive scale (a
    // fraction accrues from tick to tick).
    double share = static_cast<double>(b.nodes_per_tick);
    if (b.nodes_per_second > 0.0) {
        share = b.nodes_per_second / m_settings.tick_hz;
    } else if (b.total_nodes_per_tick > 0 && !m_agents.empty()) {
        share = static_cast<double>(b.total_nodes_per_tick) / avatars;
    }
    if (b.adaptive) {
        const double last_scale = m_budget_scale;
        m_budget_scale =
            m_adaptive.scale(static_cast<std::int64_t>(std::ceil(share * std::max(1.0, avatars))),
                             static_cast<double>(m_profile.commit_visits_expected));
        // It rises by at most a tenth a tick (a model still learning would overshoot, and trees
        // grown past what the budget keeps would hold their memory), and falls at once.
        m_budget_scale = std::min(m_budget_scale, last_scale * 1.1 + 1e-4);
        if (share > 0.0) {
            m_budget_scale =
                std::min(1.0, std::max(m_budget_scale, b.adaptive_min_nodes_per_second /
                                                           (share * m_settings.tick_hz)));
        }
    }
    share *= m_budget_scale;
    m_profile.nodes_per_avatar = b.nodes_per_second > 0.0 ? 0 : static_cast<std::int64_t>(share);
    m_profile.budget_scale = m_budget_scale;
    // Memory follows the budget: a tree holds what tree_seconds of its expansions create, at
    // the share an avatar gets on average (over about two seconds).
    m_mean_share = m_ticks == 0 ? share : m_mean_share + (share - m_mean_share) / 120.0;
    std::size_t node_limit = static_cast<std::size_t>(m_settings.planner.node_capacity);
    if (b.tree_nodes_total > 0 && !m_agents.empty()) {
        const std::size_t share_of_total =
            static_cast<std::size_t>(b.tree_nodes_total) / m_agents.size();
        node_limit = std::min(node_limit,
                              std::max(share_of_total, static_cast<std::size_t>(b.min_tree_nodes)));
    }
    if (b.tree_seconds > 0.0 && b.wall_clock_s <= 0.0) {
        const double wanted = m_mean_share * m_settings.tick_hz * b.tree_seconds *
                              m_mean_successors * m_nodes_per_clip;
        node_limit = static_cast<std::size_t>(
            std::clamp(wanted,
                       static_cast<double>(std::min<std::size_t>(
                           node_limit, static_cast<std::size_t>(b.min_tree_nodes))),
                       static_cast<double>(node_limit)));
    }
    // Warps multiply the children of the nodes near the root: only a tree with budget for them
    // tries them.
    const bool warps_affordable =
        b.wall_clock_s > 0.0 ||
        m_mean_share * m_settings.tick_hz >=
            static_cast<double>(m_settings.planner.warp_min_expansions_per_s);
    // Each tree grows on its own against the read-only world: any thread may take any avatar,
    // and the result does not depend on which (node budgets). First every tree takes its
    // command and health and tells what taking the threats would cost it.
    const auto run = [&](const std::function<void(std::size_t)>& body) {
        forEachIndex(m_agents.size(), body);
    };
    run([&](std::size_t i) {
        Agent& a = m_agents[i];
        if (a.down) {
            a.threat_work = 0;  // knocked out: its tree waits for the respawn
            return;
        }
        a.tree->setNodeLimit(node_limit);
        updateTree(a);
        a.threat_work = a.tree->threatWork(threats);
    });
    // Then the threats' work is bounded (adaptive budgets): a tick takes the trees whose clip
    // it chooses and those with nothing to redo, then the others, those that waited longest
    // first, while the allowance lasts. A tree left out neither takes the threats nor grows
    // this tick: nothing is planned on a stale score, and it is first in line the next tick.
    double allowance = std::numeric_limits<double>::infinity();
    if (b.threat_nodes_per_tick > 0) {
        allowance = static_cast<double>(b.threat_nodes_per_tick);
    } else if (b.adaptive) {
        allowance =
            m_adaptive.threatAllowance(static_cast<double>(m_profile.commit_visits_expected));
    }
    std::vector<std::size_t> waiting;
    for (std::size_t i = 0; i < m_agents.size(); ++i) {
        Agent& a = m_agents[i];
        a.threats_now = a.threat_work == 0 || a.prepare_by > -1e300;
        if (!a.threats_now) {
            waiting.push_back(i);
        }
    }
    std::stable_sort(waiting.begin(), waiting.end(), [&](std::size_t x, std::size_t y) {
        return m_agents[x].waited_ticks > m_agents[y].waited_ticks;
    });
    // Whatever the allowance, a share of the waiting trees goes each tick, those that waited
    // longest first, so that none waits much longer than threat_max_wait_ticks and those left
    // out together do not all go together.
    const std::size_t min_served =
        b.threat_max_wait_ticks > 0
            ? (waiting.size() + static_cast<std::size_t>(b.threat_max_wait_ticks) - 1) /
                  static_cast<std::size_t>(b.threat_max_wait_ticks)
            : 0;
    std::size_t served = 0;
    double spent = 0.0;
    for (const std::size_t i : waiting) {
        Agent& a = m_agents[i];
        if (spent + static_cast<double>(a.threat_work) <= allowance || spent == 0.0 ||
            served < min_served) {
            ++served;
            spent += static_cast<double>(a.threat_work);
            a.threats_now = true;
            ++m_profile.threat_trees;
        } else {
            ++a.waited_ticks;
            ++m_profile.threats_deferred;
        }
    }
    m_profile.threat_nodes = spent;
    for (Agent& a : m_agents) {
        a.prepared_before = a.prepared.size();
    }
    run([&](std::size_t i) {
        Agent& a = m_agents[i];
        a.last_expansions = 0;
        if (a.down) {
            a.rechecked = false;
            a.work_since = {};
            return;
        }
        // Trees in turn: each takes the commits of the last recheck_ticks plan phases, so every
        // commit reaches every tree once, at most recheck_ticks - 1 ticks late.
        a.rechecked = !m_moved_window.empty() && (m_ticks + static_cast<std::int64_t>(i)) %
                                                         static_cast<std::int64_t>(recheck_ticks) ==
                                                     0;
        if (a.rechecked) {
            a.tree->recheckAvatars(m_moved_window);
        }
        // Whole expansions as they accrue; the tolerance keeps rounding from deferring one (six
        // ticks of 1/6 sum to just under 1). A whole share per tick leaves nothing over. A tree
        // whose threats wait accrues too (a few ticks' worth at most), and spends it when they
        // go: waiting delays its growth, it does not take it away.
        a.accrued_nodes += share;
        if (!a.threats_now) {
            const double most =
                share * static_cast<double>(std::max(1, b.threat_max_wait_ticks)) + 1.0;
            a.accrued_nodes = std::min(a.accrued_nodes, most);
        }
        a.tree->allowWarps(warps_affordable);
        if (a.threats_now) {
            a.waited_ticks = 0;
            a.tree->setThreats(threats);
            const auto own = static_cast<std::int64_t>(a.accrued_nodes + 1e-9);
            a.accrued_nodes -= static_cast<double>(own);
            planner::PlanBudget budget = b.wall_clock_s > 0.0
                                             ? planner::PlanBudget::wallClock(b.wall_clock_s)
                                             : planner::PlanBudget::nodes(own);
            a.last_expansions = a.tree->grow(budget);
        }
        prepareCommits(a);
        // The tree's work since the last plan phase (late commits on the tick thread
        // included), taken here while the tree is in this thread's cache.
        const planner::TreeCounters& c = a.tree->counters();
        const std::array<std::int64_t, 3> now{c.rescored_nodes, c.analysed_nodes, c.freed_nodes};
        for (std::size_t k = 0; k < now.size(); ++k) {
            a.work_since[k] = now[k] - a.work_seen[k];
        }
        a.work_seen = now;
        a.nodes_held = static_cast<std::int64_t>(a.tree->pool().highWater());
    });
    // The trees chose each on its own, blind to what the others chose in the same tick.
    keepReservationsApart();
    m_profile.rescored_nodes = 0;
    m_profile.analysed_nodes = 0;
    m_profile.freed_nodes = 0;
    m_profile.recheck_trees = 0;
    m_profile.tree_nodes_held = 0;
    for (const Agent& a : m_agents) {
        m_profile.tree_nodes_held += a.nodes_held;
        m_profile.recheck_trees += a.rechecked ? 1 : 0;
        m_profile.expansions += a.last_expansions;
        m_expansions += a.last_expansions;
        m_profile.rescored_nodes += a.work_since[0];
        m_profile.analysed_nodes += a.work_since[1];
        m_profile.freed_nodes += a.work_since[2];
    }
}

void Simulation::publishPhase() {
    // The tick's events become visible to the caller at once, after the plan phase: in-process
    // runs read them from events(); the server's room encodes them for its clients.
    m_events = std::move(m_pending);
    m_pending.clear();
}

}  // namespace feint::sim
