#include "sim/Simulation.h"

#include "sim/CommandDirection.h"
#include "world/Scene.h"

#include <algorithm>
#include <chrono>

namespace feint::sim {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

Simulation::Simulation(const world::Scene& scene, const motion::MotionLibrary& library,
                       const world::ClipVolumes& volumes, SimulationSettings settings)
    : m_scene(scene),
      m_library(library),
      m_volumes(volumes),
      m_settings(settings),
      m_world(scene, library, volumes, settings.world),
      m_context{&library, &volumes, &scene} {
    m_agents.reserve(settings.world.max_avatars);
    if (settings.planner_threads > 0) {
        m_pool = std::make_unique<WorkerPool>(settings.planner_threads);
    }
}

std::optional<world::AvatarHandle> Simulation::addAvatar(const motion::Placement& placement,
                                                         int clip) {
    const std::optional<world::AvatarHandle> handle = m_world.spawnAvatar(placement, clip);
    if (!handle) {
        return std::nullopt;
    }
    Agent a;
    a.handle = *handle;
    a.tree = std::make_unique<planner::MotionTree>(m_context, m_settings.planner);
    const world::Avatar* avatar = m_world.avatar(*handle);
    a.tree->reset(avatar->segments.back(), static_cast<float>(avatar->health));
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
        a->command = direction;
        a->command_dirty = true;
    }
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
    const std::optional<world::MotionSample> sample = m_world.sampleMotion(avatar, m_world.time());
    if (!sample) {
        return std::nullopt;
    }
    const motion::Clip& clip = m_library.clip(sample->segment.clip);
    return sample->segment.placement.compose(clip.ground[static_cast<std::size_t>(sample->frame)]);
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
    inputPhase();
    m_profile.inputs_s = secondsSince(start);
    start = Clock::now();
    worldPhase();
    m_profile.world_s = secondsSince(start);
    start = Clock::now();
    planPhase();
    m_profile.plan_s = secondsSince(start);
    start = Clock::now();
    publishPhase();
    m_profile.publish_s = secondsSince(start);
    ++m_ticks;
    if (m_settings.budget.adaptive) {
        const double period = 1.0 / m_settings.tick_hz;
        if (m_profile.total_s() > 0.8 * period) {
            m_budget_scale = std::max(0.02, m_budget_scale * 0.8);
        } else if (m_profile.total_s() < 0.5 * period) {
            m_budget_scale = std::min(1.0, m_budget_scale * 1.05);
        }
    }
}

void Simulation::runUntil(double t_s) {
    const double dt = 1.0 / m_settings.tick_hz;
    while (m_world.time() + 0.5 * dt < t_s) {
        tick();
    }
}

void Simulation::inputPhase() {
    for (Agent& a : m_agents) {
        if (a.command_dirty) {
            a.tree->setCommand(a.command);
            a.command_dirty = false;
        }
    }
}

void Simulation::worldPhase() {
    const double dt = 1.0 / m_settings.tick_hz;
    for (Launcher& l : m_launchers) {
        l.launcher.update(m_world, l.target);
    }
    m_world.step(dt);
    std::vector<world::WorldEvent> events = m_world.drainEvents();
    for (const world::WorldEvent& e : events) {
        if (e.kind == world::WorldEventKind::RocketHit) {
            if (Agent* a = agent(e.avatar)) {
                a->tree->setHealth(static_cast<float>(e.health_after));
            }
        }
        if (e.kind == world::WorldEventKind::RocketHit ||
            e.kind == world::WorldEventKind::RocketExploded ||
            e.kind == world::WorldEventKind::RocketExpired) {
            m_rocket_end_s.erase(e.rocket_id);
        }
    }
    // Commit for every avatar whose clip reaches its blend window before the next tick ends.
    for (Agent& a : m_agents) {
        for (;;) {
            const std::optional<double> due = m_world.nextSegmentTime(a.handle);
            if (!due || *due > m_world.time() + dt) {
                break;
            }
            const motion::MotionSegment next = a.tree->commit();
            const world::AppendResult result = m_world.appendSegment(a.handle, next.clip);
            if (result != world::AppendResult::Appended) {
                break;  // cannot happen: the tree only holds successors of its root
            }
            ++a.stats.commits;
            ++a.stats.clips_used[next.clip];
            a.stats.clip_sequence.push_back(next.clip);
            ++m_profile.commits;
        }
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
    for (world::WorldEvent& e : m_world.drainEvents()) {
        events.push_back(std::move(e));
    }
    m_pending = std::move(events);
}

planner::Threats Simulation::threatsNow() {
    planner::Threats threats;
    for (const world::RocketHandle h : m_world.rockets()) {
        const world::Rocket* r = m_world.rocket(h);
        if (r == nullptr) {
            continue;
        }
        auto it = m_rocket_end_s.find(r->id);
        if (it == m_rocket_end_s.end()) {
            // Predict where it ends: its first obstacle contact over its lifetime, else expiry.
            const glm::vec3 end = r->positionAt(r->expiryTime());
            const std::optional<world::SceneContact> contact =
                m_scene.firstContact(r->origin, end, r->launch_time_s);
            const double end_s =
                contact ? r->launch_time_s + contact->fraction * r->lifetime_s : r->expiryTime();
            it = m_rocket_end_s.emplace(r->id, end_s).first;
        }
        threats.rockets.push_back({r->id, r->origin, r->velocity, r->launch_time_s, it->second});
    }
    return threats;
}

void Simulation::planPhase() {
    const planner::Threats threats = threatsNow();
    const PlanBudgetSettings& b = m_settings.budget;
    std::int64_t nodes = b.nodes_per_tick;
    if (b.total_nodes_per_tick > 0 && !m_agents.empty()) {
        nodes = b.total_nodes_per_tick / static_cast<std::int64_t>(m_agents.size());
    }
    nodes = std::max<std::int64_t>(1, static_cast<std::int64_t>(nodes * m_budget_scale));
    m_profile.nodes_per_avatar = b.nodes_per_second > 0.0 ? 0 : nodes;
    m_profile.budget_scale = m_budget_scale;
    // Each tree grows on its own against the read-only world: any thread may take any avatar,
    // and the result does not depend on which (node budgets).
    const auto plan = [&](std::size_t i) {
        Agent& a = m_agents[i];
        a.tree->setThreats(threats);
        std::int64_t own = nodes;
        if (b.nodes_per_second > 0.0) {
            // Whole expansions as they accrue; the tolerance keeps rounding from deferring one
            // (six ticks of 1/6 sum to just under 1).
            a.accrued_nodes += b.nodes_per_second * m_budget_scale / m_settings.tick_hz;
            own = static_cast<std::int64_t>(a.accrued_nodes + 1e-9);
            a.accrued_nodes -= static_cast<double>(own);
        }
        planner::PlanBudget budget = b.wall_clock_s > 0.0
                                         ? planner::PlanBudget::wallClock(b.wall_clock_s)
                                         : planner::PlanBudget::nodes(own);
        a.last_expansions = a.tree->grow(budget);
    };
    if (m_pool) {
        m_pool->run(m_agents.size(), plan);
    } else {
        for (std::size_t i = 0; i < m_agents.size(); ++i) {
            plan(i);
        }
    }
    for (const Agent& a : m_agents) {
        m_profile.expansions += a.last_expansions;
        m_expansions += a.last_expansions;
    }
}

void Simulation::publishPhase() {
    // The tick's events become visible to the caller at once, after the plan phase: in-process
    // runs read them from events(); the server's room encodes them for its clients.
    m_events = std::move(m_pending);
    m_pending.clear();
}

}  // namespace feint::sim
