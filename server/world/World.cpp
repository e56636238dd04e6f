#include "world/World.h"

#include "motion/SegmentPlayback.h"

#include "world/SegmentHitsBox.h"

#include <algorithm>
#include <cmath>

namespace feint::world {
namespace {

// A 64-bit hash taken a word at a time: each value is mixed in with one multiply (byte-wise
// FNV-1a took 0.3 ms at 1000 avatars, on the tick thread once a second). Values enter as
// integers, so the hash does not depend on the host's byte order.
class WordHash {
  public:
    void integer(std::int64_t v) {
        m_h = (rotl(m_h, 23) ^ static_cast<std::uint64_t>(v)) * 0x9E3779B97F4A7C15ull;
        m_h ^= m_h >> 29;
    }
    // Quantized to 1e-4 units: the last float bits may differ between builds, these do not.
    void real(double v) { integer(static_cast<std::int64_t>(std::llround(v * 1e4))); }
    void vec(const glm::vec3& v) {
        real(v.x);
        real(v.y);
        real(v.z);
    }
    std::uint64_t value() const { return m_h; }

  private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t m_h = 14695981039346656037ull;
};

}  // namespace

int segmentFrameAt(const motion::MotionLibrary& library, const motion::MotionSegment& s,
                   double t_s) {
    const double f = std::floor((t_s - s.start_time_s) * library.fps() + 1e-6);
    const int last = library.clip(s.clip).frameCount() - 1;
    if (!(f > 0.0)) {
        return 0;
    }
    return f >= last ? last : static_cast<int>(f);
}

World::World(const Scene& scene, const motion::MotionLibrary& library, const ClipVolumes& volumes,
             WorldSettings settings)
    : m_scene(scene),
      m_library(library),
      m_volumes(volumes),
      m_settings(settings),
      m_avatars(settings.max_avatars),
      m_rockets(settings.max_rockets) {}

std::optional<AvatarHandle> World::spawnAvatar(const motion::Placement& placement, int clip) {
    if (!m_library.hasClip(clip)) {
        return std::nullopt;
    }
    Avatar a;
    a.health = m_settings.initial_health;
    a.segments.push_back({clip, m_time, placement});
    a.segments_committed = 1;
    const std::optional<AvatarHandle> h = m_avatars.insert(std::move(a));
    if (h) {
        WorldEvent e;
        e.kind = WorldEventKind::SegmentAppended;
        e.time_s = m_time;
        e.avatar = *h;
        e.clip = clip;
        e.position = {placement.position.x, 0.0f, placement.position.y};
        m_events.push_back(e);
    }
    return h;
}

bool World::removeAvatar(AvatarHandle avatar) {
    return m_avatars.erase(avatar);
}

std::optional<double> World::nextSegmentTime(AvatarHandle handle) const {
    const Avatar* a = m_avatars.get(handle);
    if (a == nullptr) {
        return std::nullopt;
    }
    const motion::MotionSegment& last = a->segments.back();
    return last.start_time_s + m_library.advanceSeconds(last.clip);
}

std::vector<AvatarHandle> World::avatarsNeedingSegment(double horizon_s) const {
    std::vector<AvatarHandle> out;
    for (const AvatarHandle h : m_avatars.handles()) {
        if (*nextSegmentTime(h) <= m_time + horizon_s) {
            out.push_back(h);
        }
    }
    return out;
}

AppendResult World::appendSegment(AvatarHandle handle, int clip) {
    Avatar* a = m_avatars.get(handle);
    if (a == nullptr) {
        return AppendResult::StaleHandle;
    }
    if (!m_library.hasClip(clip)) {
        return AppendResult::UnknownClip;
    }
    const motion::MotionSegment last = a->segments.back();
    const std::vector<int>& next = m_library.clip(last.clip).next;
    if (std::find(next.begin(), next.end(), clip) == next.end()) {
        return AppendResult::NotASuccessor;
    }
    const motion::MotionSegment s = motion::followingSegment(m_library, last, clip);
    a->segments.push_back(s);
    ++a->segments_committed;
    WorldEvent e;
    e.kind = WorldEventKind::SegmentAppended;
    e.time_s = s.start_time_s;
    e.avatar = handle;
    e.clip = clip;
    e.position = {s.placement.position.x, 0.0f, s.placement.position.y};
    m_events.push_back(e);
    return AppendResult::Appended;
}

bool World::restartMotion(AvatarHandle handle, const motion::Placement& placement, int clip) {
    Avatar* a = m_avatars.get(handle);
    if (a == nullptr || !m_library.hasClip(clip)) {
        return false;
    }
    while (a->segments.size() > 1 && a->segments.back().start_time_s >= m_time) {
        a->segments.pop_back();
    }
    if (a->segments.back().start_time_s >= m_time) {
        a->segments.clear();  // the only one starts now or later: nothing plays before
    }
    a->segments.push_back({clip, m_time, placement});
    ++a->segments_committed;
    ++a->motion_restarts;
    restarted(handle, a->segments.back());
    return true;
}

bool World::respawnAvatar(AvatarHandle handle, const motion::Placement& placement, int clip) {
    Avatar* a = m_avatars.get(handle);
    if (a == nullptr || !m_library.hasClip(clip)) {
        return false;
    }
    a->segments.clear();
    a->segments.push_back({clip, m_time, placement});
    ++a->segments_committed;
    ++a->motion_restarts;
    a->health = m_settings.initial_health;
    restarted(handle, a->segments.back());
    return true;
}

void World::restarted(AvatarHandle handle, const motion::MotionSegment& s) {
    WorldEvent e;
    e.kind = WorldEventKind::MotionRestarted;
    e.time_s = s.start_time_s;
    e.avatar = handle;
    e.clip = s.clip;
    e.position = {s.placement.position.x, 0.0f, s.placement.position.y};
    m_events.push_back(e);
}

std::optional<MotionSample> World::sampleMotion(AvatarHandle handle, double t_s) const {
    std::optional<MotionSample> out;
    forEachSegmentDuring(handle, t_s, t_s, [&](const motion::MotionSegment& s, bool extrapolated) {
        out = MotionSample{s, 0, extrapolated};
    });
    if (out) {
        out->frame = segmentFrameAt(m_library, out->segment, t_s);
    }
    return out;
}

std::optional<motion::Placement> World::groundAt(AvatarHandle handle, double t_s) const {
    const std::optional<MotionSample> sample = sampleMotion(handle, t_s);
    if (!sample) {
        return std::nullopt;
    }
    const motion::Clip& clip = m_library.clip(sample->segment.clip);
    return sample->segment.placement.compose(clip.ground[static_cast<std::size_t>(sample->frame)]);
}

bool World::motionDuring(AvatarHandle handle, double t0_s, double t1_s,
                         std::vector<motion::MotionSegment>& out) const {
    return forEachSegmentDuring(handle, t0_s, t1_s,
                                [&](const motion::MotionSegment& s, bool) { out.push_back(s); });
}

bool World::partBoxesAt(AvatarHandle handle, double t_s, motion::PartBoxes& out) const {
    const std::optional<MotionSample> s = sampleMotion(handle, t_s);
    if (!s) {
        return false;
    }
    m_volumes.partBoxes(s->segment.clip, s->frame, s->segment.placement, out);
    return true;
}

std::optional<glm::vec3> World::partCenterAt(AvatarHandle handle, motion::BodyPart part,
                                             double t_s) const {
    const std::optional<MotionSample> s = sampleMotion(handle, t_s);
    if (!s) {
        return std::nullopt;
    }
    return s->segment.placement.apply(
        m_volumes.orientedBox(s->segment.clip, s->frame, part).center);
}

std::optional<RocketHandle> World::launchRocket(const glm::vec3& origin, const glm::vec3& velocity,
                                                double lifetime_s, int shooter,
                                                std::optional<AvatarHandle> target) {
    const bool finite = std::isfinite(origin.x) && std::isfinite(origin.y) &&
                        std::isfinite(origin.z) && std::isfinite(velocity.x) &&
                        std::isfinite(velocity.y) && std::isfinite(velocity.z) &&
                        std::isfinite(lifetime_s);
    if (!finite || !(lifetime_s > 0.0)) {
        return std::nullopt;
    }
    Rocket r;
    r.id = m_next_rocket_id;
    r.origin = origin;
    r.velocity = velocity;
    r.launch_time_s = m_time;
    r.lifetime_s = lifetime_s;
    r.shooter = shooter;
    r.target = target;
    const std::optional<RocketHandle> h = m_rockets.insert(r);
    if (h) {
        ++m_next_rocket_id;
        ++m_alive_by_shooter[shooter];
        WorldEvent e;
        e.kind = WorldEventKind::RocketLaunched;
        e.time_s = m_time;
        e.rocket_id = r.id;
        e.rocket = *h;
        e.position = origin;
        e.shooter = shooter;
        m_events.push_back(e);
    }
    return h;
}

int World::rocketsAlive(int shooter) const {
    const auto it = m_alive_by_shooter.find(shooter);
    return it == m_alive_by_shooter.end() ? 0 : it->second;
}

void World::endRocket(RocketHandle handle) {
    const auto it = m_alive_by_shooter.find(m_rockets.get(handle)->shooter);
    if (--it->second == 0) {
        m_alive_by_shooter.erase(it);
    }
    m_rockets.erase(handle);
}

void World::step(double dt_s, const ParallelFor& each) {
    if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
        return;
    }
    const double t0 = m_time;
    const double t1 = t0 + dt_s;
    const std::vector<RocketHandle> rockets = m_rockets.handles();
    if (!rockets.empty()) {
        boundAvatarsDuring(t0, t1, each);
    }
    for (const RocketHandle h : rockets) {
        sweepRocket(h, t0, t1);
    }
    m_time = t1;
    dropFinishedSegments();
}

void World::boundAvatarsDuring(double t0, double t1, const ParallelFor& each) {
    m_step_avatars = m_avatars.handles();
    m_step_bounds.resize(m_step_avatars.size());
    forEachIndex(each, m_step_avatars.size(), [&](std::size_t k) {
        const Avatar& av = *m_avatars.get(m_step_avatars[k]);
        // A sweep at time tm plays segment i, the last that started by tm (the first before
        // any), at segmentFrameAt(tm), which never falls as tm grows: over [t0, t1] the frames
        // of segment i lie between those at the ends of the time it is the one played.
        std::size_t i = 0;
        while (i + 1 < av.segments.size() && av.segments[i + 1].start_time_s <= t0) {
            ++i;
        }
        motion::Aabb bound = motion::Aabb::empty();
        for (; i < av.segments.size(); ++i) {
            const motion::MotionSegment& s = av.segments[i];
            const bool last = i + 1 == av.segments.size();
            const double from = std::max(t0, s.start_time_s);
            const double until = last ? t1 : std::min(t1, av.segments[i + 1].start_time_s);
            const int f0 = segmentFrameAt(m_library, s, std::min(from, until));
            const int f1 = segmentFrameAt(m_library, s, until);
            bound.merge(m_volumes.clipBound(s.clip, s.placement, f0, f1 + 1));
            if (last || av.segments[i + 1].start_time_s > t1) {
                break;
            }
        }
        m_step_bounds[k] = bound;
    });
    m_step_grid = BoxGrid(m_step_bounds);
}

void World::sweepRocket(RocketHandle handle, double t0, double t1) {
    const Rocket r = *m_rockets.get(handle);
    const double a = std::max(t0, r.launch_time_s);
    const double b = std::min(t1, r.expiryTime());
    if (a < b) {
        // Sub-steps no longer than one frame, so each sees the frame playing at its time.
        const double frame_s = 1.0 / m_library.fps();
        const int n = std::max(1, static_cast<int>(std::ceil((b - a) / frame_s - 1e-9)));
        const std::vector<AvatarHandle>& avatars = m_step_avatars;
        motion::PartBoxes parts{};
        for (int k = 0; k < n; ++k) {
            const double sa = a + (b - a) * k / n;
            const double sb = k + 1 == n ? b : a + (b - a) * (k + 1) / n;
            const double tm = 0.5 * (sa + sb);
            const glm::vec3 p0 = r.positionAt(sa);
            const glm::vec3 p1 = r.positionAt(sb);
            RocketHit best;
            if (const std::optional<SceneContact> c = m_scene.firstContact(p0, p1, tm)) {
                best.fraction = c->fraction;
                best.contact = *c;
            }
            const motion::Aabb sweep{glm::min(p0, p1), glm::max(p0, p1)};
            // The avatars whose boxes the sweep's box overlaps, in handle order as a scan of
            // them all would meet them (ties between avatars go the same way).
            m_step_near.clear();
            m_step_grid.query(sweep, m_step_near);
            for (const int near_index : m_step_near) {
                const std::size_t j = static_cast<std::size_t>(near_index);
                const AvatarHandle ah = avatars[j];
                if (m_settings.rockets_hit_only_their_target && r.target && *r.target != ah) {
                    continue;
                }
                if (!segmentHitsBox(p0, p1, m_step_bounds[j])) {
                    continue;  // misses every frame it may show over the step
                }
                // Frames only: the world plays each segment unblended, clamped at its end.
                const Avatar& av = *m_avatars.get(ah);
                std::size_t i = 0;
                while (i + 1 < av.segments.size() && av.segments[i + 1].start_time_s <= tm) {
                    ++i;
                }
                const motion::MotionSegment& s = av.segments[i];
                const int frame = segmentFrameAt(m_library, s, tm);
                ++m_swept_frames;
                const std::optional<float> near =
                    segmentHitsBox(p0, p1, m_volumes.frameBound(s.clip, frame, s.placement));
                if (!near || *near >= best.fraction) {
                    continue;
                }
                m_volumes.partBoxes(s.clip, frame, s.placement, parts);
                for (std::size_t p = 0; p < motion::kBodyPartCount; ++p) {
                    const std::optional<float> f = segmentHitsBox(p0, p1, parts[p]);
                    if (f && *f < best.fraction) {
                        best.fraction = *f;
                        best.avatar = true;
                        best.who = ah;
                        best.part = motion::kAllBodyParts[p];
                    }
                }
            }
            if (best.fraction <= 1.0f) {
                WorldEvent e;
                e.time_s = sa + (sb - sa) * best.fraction;
                e.rocket_id = r.id;
                e.rocket = handle;
                e.position = p0 + (p1 - p0) * best.fraction;
                e.shooter = r.shooter;
                if (best.avatar) {
                    Avatar& hit = *m_avatars.get(best.who);
                    const double damage = std::min(hit.health, m_settings.damage_per_hit);
                    hit.health -= damage;
                    ++hit.hits_taken;
                    e.kind = WorldEventKind::RocketHit;
                    e.avatar = best.who;
                    e.part = best.part;
                    e.damage = damage;
                    e.health_after = hit.health;
                } else {
                    e.kind = WorldEventKind::RocketExploded;
                    e.object = std::string(best.contact.object);
                    e.object_part = std::string(best.contact.part);
                }
                m_events.push_back(std::move(e));
                endRocket(handle);
                return;
            }
        }
    }
    if (t1 >= r.expiryTime()) {
        WorldEvent e;
        e.kind = WorldEventKind::RocketExpired;
        e.time_s = r.expiryTime();
        e.rocket_id = r.id;
        e.rocket = handle;
        e.position = r.positionAt(r.expiryTime());
        e.shooter = r.shooter;
        m_events.push_back(e);
        endRocket(handle);
    }
}

void World::dropFinishedSegments() {
    for (const AvatarHandle h : m_avatars.handles()) {
        Avatar& a = *m_avatars.get(h);
        // The one before the segment playing stays while the two blend: poses sampled from the
        // world (and keyframes) blend as every client does.
        const double blend_s = m_library.blendFrames() / static_cast<double>(m_library.fps());
        while (a.segments.size() > 1 && a.segments[1].start_time_s + blend_s <= m_time) {
            a.segments.pop_front();
        }
    }
}

std::vector<WorldEvent> World::drainEvents() {
    std::vector<WorldEvent> out;
    out.swap(m_events);
    return out;
}

namespace {

// One past the last slot of a pool that is alive or was ever used (its generation moved on).
template <typename Pool>
std::size_t usedSlots(const Pool& pool) {
    std::size_t used = 0;
    for (std::size_t i = 0; i < pool.capacity(); ++i) {
        if (pool.aliveAt(i) || pool.generationAt(i) != 0) {
            used = i + 1;
        }
    }
    return used;
}

}  // namespace

std::uint64_t World::hash() const {
    WordHash h;
    h.real(m_time);
    h.integer(m_next_rocket_id);
    // Slots never used are left out, so that the hash does not depend on the pools' capacities
    // (slots are taken lowest first): a room and the lab agree on a run whatever their sizes.
    // Taken once: the loop's condition would walk the pool again at every slot.
    const std::size_t avatar_slots = usedSlots(m_avatars);
    for (std::size_t i = 0; i < avatar_slots; ++i) {
        h.integer(m_avatars.aliveAt(i) ? 1 : 0);
        h.integer(m_avatars.generationAt(i));
        if (!m_avatars.aliveAt(i)) {
            continue;
        }
        const Avatar& a = m_avatars.valueAt(i);
        h.real(a.health);
        h.integer(a.hits_taken);
        h.integer(static_cast<std::int64_t>(a.segments_committed));
        h.integer(static_cast<std::int64_t>(a.segments.size()));
        for (const motion::MotionSegment& s : a.segments) {
            h.integer(s.clip);
            h.real(s.start_time_s);
            h.real(s.placement.position.x);
            h.real(s.placement.position.y);
            h.real(s.placement.yaw);
        }
    }
    const std::size_t rocket_slots = usedSlots(m_rockets);
    for (std::size_t i = 0; i < rocket_slots; ++i) {
        h.integer(m_rockets.aliveAt(i) ? 1 : 0);
        h.integer(m_rockets.generationAt(i));
        if (!m_rockets.aliveAt(i)) {
            continue;
        }
        const Rocket& r = m_rockets.valueAt(i);
        h.integer(r.id);
        h.vec(r.origin);
        h.vec(r.velocity);
        h.real(r.launch_time_s);
        h.real(r.lifetime_s);
        h.integer(r.shooter);
    }
    return h.value();
}

}  // namespace feint::world
