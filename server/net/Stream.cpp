#include "net/Stream.h"

#include "protocol/JsonCodec.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace feint::net {
namespace {

bool emptyEvents(const protocol::Events& e) {
    return e.joined.empty() && e.spawned.empty() && e.segments.empty() && e.launched.empty() &&
           e.ended.empty() && e.health.empty() && e.knockouts.empty() && e.scores.empty() &&
           e.removed.empty() && e.far.empty() && e.left.empty() && !e.round;
}

/// Moves the items of one list into the messages, starting a new message when the last one's
/// list is full.
template <class T>
void take(std::vector<protocol::Events>& out, const std::vector<T>& items,
          std::vector<T> protocol::Events::*list, std::size_t limit) {
    for (const T& item : items) {
        if ((out.back().*list).size() >= limit) {
            protocol::Events next;
            next.time_ms = out.back().time_ms;
            out.push_back(std::move(next));
        }
        (out.back().*list).push_back(item);
    }
}

}  // namespace

std::optional<protocol::AvatarId> StreamIds::of(world::AvatarHandle h) const {
    if (h.index >= by_slot.size() || by_slot[h.index] < 0 ||
        !(by_id[static_cast<std::size_t>(by_slot[h.index])] == h)) {
        return std::nullopt;
    }
    return static_cast<protocol::AvatarId>(by_slot[h.index]);
}

protocol::SegmentEvent segmentEvent(protocol::AvatarId id, const motion::MotionSegment& s,
                                    std::int64_t now_ms) {
    protocol::SegmentEvent e;
    e.avatar = id;
    e.clip = s.clip;
    e.start_offset_ms = static_cast<int>(std::llround(s.start_time_s * 1000.0) - now_ms);
    e.start = {s.placement.position, s.placement.yaw};
    return e;
}

protocol::RocketLaunched launchedMessage(const world::Rocket& r, double now_s) {
    protocol::RocketLaunched l;
    l.rocket = r.id;
    l.shooter = r.shooter > 0 ? static_cast<protocol::PlayerId>(r.shooter) : 0;
    l.position_m = r.positionAt(now_s);
    l.velocity_mps = r.velocity;
    l.life_ms = static_cast<int>(std::llround((r.expiryTime() - now_s) * 1000.0));
    return l;
}

const char* rocketOutcomeName(world::WorldEventKind kind) {
    switch (kind) {
        case world::WorldEventKind::RocketHit:
            return "hit";
        case world::WorldEventKind::RocketExploded:
            return "obstacle";
        default:
            return "expired";
    }
}

std::vector<TickSegment> tickSegments(const world::World& world,
                                      const motion::MotionLibrary& library,
                                      const std::vector<world::WorldEvent>& events,
                                      const std::vector<protocol::AvatarId>& spawned,
                                      const StreamIds& ids, std::int64_t now_ms) {
    std::vector<TickSegment> segments;
    // Which a client can tell from the one before (left out for versions 2 and 3), and which
    // continue a segment the clients hold (version 3).
    const auto add = [&](protocol::AvatarId id, const world::Avatar& a, std::size_t i,
                         bool continuation) {
        segments.push_back({segmentEvent(id, a.segments[i], now_ms),
                            i > 0 && predictable(library, a.segments[i - 1], a.segments[i]),
                            continuation && i > 0});
    };
    // Newly spawned avatars: every segment they have (their spawn's and any appended since).
    std::set<std::uint32_t> spawned_slots;
    for (const protocol::AvatarId id : spawned) {
        const world::Avatar* a = world.avatar(ids.by_id[id]);
        if (a != nullptr) {
            spawned_slots.insert(ids.by_id[id].index);
            for (std::size_t i = 0; i < a->segments.size(); ++i) {
                add(id, *a, i, false);
            }
        }
    }
    // Avatars whose motion started over (a knockout, a respawn): every segment from the one
    // that started it over, as tuples (it does not follow what the clients hold).
    for (const world::WorldEvent& e : events) {
        if (e.kind != world::WorldEventKind::MotionRestarted ||
            !spawned_slots.insert(e.avatar.index).second) {
            continue;
        }
        const world::Avatar* a = world.avatar(e.avatar);
        const auto id = ids.of(e.avatar);
        if (a == nullptr || !id) {
            continue;
        }
        std::size_t i = 0;
        while (i < a->segments.size() && a->segments[i].start_time_s < e.time_s - 1e-9) {
            ++i;
        }
        for (; i < a->segments.size(); ++i) {
            segments.push_back({segmentEvent(*id, a->segments[i], now_ms), false, false});
        }
    }
    // Several segments of one avatar in a tick: the k-th from the end of its queue.
    const std::size_t appended_from = segments.size();
    std::map<std::uint32_t, int> later;
    for (auto it = events.rbegin(); it != events.rend(); ++it) {
        if (it->kind != world::WorldEventKind::SegmentAppended ||
            spawned_slots.count(it->avatar.index) != 0) {
            continue;
        }
        const world::Avatar* a = world.avatar(it->avatar);
        const auto id = ids.of(it->avatar);
        if (a == nullptr || !id) {
            continue;
        }
        const int k = later[it->avatar.index]++;
        if (k < static_cast<int>(a->segments.size())) {
            add(*id, *a, a->segments.size() - 1 - static_cast<std::size_t>(k), true);
        }
    }
    std::reverse(segments.begin() + static_cast<std::ptrdiff_t>(appended_from), segments.end());
    return segments;
}

void addRocketEvents(protocol::Events& out, const world::World& world,
                     const std::vector<world::WorldEvent>& events, const StreamIds& ids) {
    for (const world::WorldEvent& e : events) {
        switch (e.kind) {
            case world::WorldEventKind::RocketLaunched: {
                protocol::RocketLaunched l;
                if (const world::Rocket* r = world.rocket(e.rocket)) {
                    l = launchedMessage(*r, world.time());
                } else {  // ended within its launch tick: where it started
                    l.rocket = e.rocket_id;
                    l.shooter = e.shooter > 0 ? static_cast<protocol::PlayerId>(e.shooter) : 0;
                    l.position_m = e.position;
                }
                out.launched.push_back(l);
                break;
            }
            case world::WorldEventKind::RocketHit:
            case world::WorldEventKind::RocketExploded:
            case world::WorldEventKind::RocketExpired: {
                protocol::RocketEnded r;
                r.rocket = e.rocket_id;
                r.position_m = e.position;
                r.outcome = e.kind == world::WorldEventKind::RocketHit
                                ? protocol::RocketOutcome::Hit
                                : (e.kind == world::WorldEventKind::RocketExploded
                                       ? protocol::RocketOutcome::Obstacle
                                       : protocol::RocketOutcome::Expired);
                if (e.kind == world::WorldEventKind::RocketHit) {
                    r.avatar = ids.of(e.avatar);
                    r.part = static_cast<int>(motion::index(e.part));
                    r.damage = static_cast<float>(e.damage);
                    if (r.avatar) {
                        out.health.push_back({*r.avatar, static_cast<float>(e.health_after)});
                    }
                }
                out.ended.push_back(r);
                break;
            }
            case world::WorldEventKind::SegmentAppended:
            case world::WorldEventKind::MotionRestarted:
                break;
        }
    }
}

void addAvatarState(const world::World& world, world::AvatarHandle h, protocol::AvatarId id,
                    std::optional<protocol::PlayerId> pilot, std::int64_t now_ms,
                    std::vector<protocol::AvatarSpawned>& avatars,
                    std::vector<protocol::SegmentEvent>& segments) {
    const world::Avatar* a = world.avatar(h);
    if (a == nullptr) {
        return;
    }
    avatars.push_back({id, static_cast<float>(a->health), pilot});
    for (const motion::MotionSegment& seg : a->segments) {
        segments.push_back(segmentEvent(id, seg, now_ms));
    }
}

protocol::Keyframe worldKeyframe(
    const world::World& world, const StreamIds& ids,
    const std::function<std::optional<protocol::PlayerId>(world::AvatarHandle)>& pilot_of,
    std::int64_t now_ms) {
    protocol::Keyframe k;
    k.time_ms = now_ms;
    for (std::size_t i = 0; i < ids.by_id.size(); ++i) {
        if (world.avatar(ids.by_id[i]) != nullptr) {
            addAvatarState(world, ids.by_id[i], static_cast<protocol::AvatarId>(i),
                           pilot_of(ids.by_id[i]), k.time_ms, k.avatars, k.segments);
        }
    }
    for (const world::RocketHandle h : world.rockets()) {
        k.rockets.push_back(launchedMessage(*world.rocket(h), world.time()));
    }
    return k;
}

bool predictable(const motion::MotionLibrary& library, const motion::MotionSegment& previous,
                 const motion::MotionSegment& segment) {
    if (!library.hasClip(previous.clip)) {
        return false;
    }
    const int goes_on = library.clip(previous.clip).goes_on;
    return goes_on != 0 && goes_on == segment.clip;
}

VersionedTick forVersion(const protocol::Events& events, const std::vector<TickSegment>& segments,
                         int version, const std::set<protocol::AvatarId>& respawned) {
    VersionedTick out;
    out.events = events;
    out.events.segments.clear();
    if (version < 4) {
        // No knockouts, scores or rounds before version 4, and a respawn is its new health (its
        // segment, a tuple, moves it).
        out.events.knockouts.clear();
        out.events.scores.clear();
        out.events.round.reset();
        out.events.round_end_ms.reset();
        std::vector<protocol::AvatarSpawned> spawned;
        for (const protocol::AvatarSpawned& a : events.spawned) {
            if (respawned.count(a.avatar) != 0) {
                out.events.health.push_back({a.avatar, a.health});
            } else {
                spawned.push_back(a);
            }
        }
        out.events.spawned = std::move(spawned);
    }
    // Starts a continuation frame cannot name apart (two of one avatar within a millisecond):
    // that avatar's segments of the tick go as tuples, which say where they stand.
    std::map<protocol::AvatarId, int> last_start;
    std::set<protocol::AvatarId> as_tuples;
    if (version >= 3) {
        for (const TickSegment& s : segments) {
            if (s.predictable || !s.continuation) {
                continue;
            }
            const auto [it, first] = last_start.emplace(s.event.avatar, s.event.start_offset_ms);
            if (!first) {
                if (s.event.start_offset_ms <= it->second) {
                    as_tuples.insert(s.event.avatar);
                }
                it->second = s.event.start_offset_ms;
            }
        }
    }
    std::vector<protocol::SegmentContinuation> continuations;
    for (const TickSegment& s : segments) {
        if (version >= 2 && s.predictable) {
            continue;
        }
        if (version >= 3 && s.continuation && as_tuples.count(s.event.avatar) == 0) {
            continuations.push_back({s.event.avatar, s.event.clip, s.event.start_offset_ms});
        } else {
            out.events.segments.push_back(s.event);
        }
    }
    if (version >= 5 &&
        (!out.events.launched.empty() || !out.events.ended.empty() || !out.events.health.empty())) {
        out.rockets = protocol::rocketFrame(static_cast<std::uint32_t>(events.time_ms),
                                            std::move(out.events.launched),
                                            std::move(out.events.ended), out.events.health);
        out.events.launched.clear();
        out.events.ended.clear();
        out.events.health.clear();
    }
    if (!continuations.empty()) {
        // By avatar; one avatar's in the order they came (their start order).
        std::stable_sort(
            continuations.begin(), continuations.end(),
            [](const protocol::SegmentContinuation& a, const protocol::SegmentContinuation& b) {
                return a.avatar < b.avatar;
            });
        protocol::ContinuationFrame frame;
        frame.time_ms = static_cast<std::uint32_t>(events.time_ms);
        frame.continuations = std::move(continuations);
        out.continuations = std::move(frame);
    }
    return out;
}

std::vector<RoomOutput> tickFrames(const VersionedTick& tick, std::uint64_t session, int version) {
    std::vector<RoomOutput> outs;
    const auto frame = [&](std::string payload, bool binary) {
        RoomOutput out;
        out.session = session;
        out.payload = std::make_shared<const std::string>(std::move(payload));
        out.binary = binary;
        out.droppable = true;
        out.version = version;
        outs.push_back(std::move(out));
    };
    if (tick.continuations) {
        frame(protocol::encodeContinuations(*tick.continuations), true);
    }
    if (tick.rockets) {
        frame(protocol::encodeRockets(*tick.rockets), true);
    }
    for (protocol::Events& part : splitEvents(tick.events)) {
        frame(protocol::encode(protocol::ServerMessage(std::move(part))), false);
    }
    return outs;
}

std::vector<RoomOutput> tickBroadcasts(const protocol::Events& events,
                                       const std::vector<TickSegment>& segments,
                                       const std::set<int>& versions,
                                       const std::set<protocol::AvatarId>& respawned) {
    std::vector<RoomOutput> outs;
    for (const int version : versions) {
        for (RoomOutput& out :
             tickFrames(forVersion(events, segments, version, respawned), 0, version)) {
            outs.push_back(std::move(out));
        }
    }
    return outs;
}

std::vector<std::shared_ptr<const std::string>> keyframeFrames(protocol::Keyframe keyframe,
                                                               int version) {
    std::vector<std::shared_ptr<const std::string>> frames;
    if (version < 4) {
        keyframe.scores.clear();
        keyframe.round.reset();
        keyframe.round_end_ms.reset();
    }
    if (version < 2) {
        frames.push_back(std::make_shared<const std::string>(
            protocol::encode(protocol::ServerMessage(keyframe))));
        return frames;
    }
    for (protocol::Keyframe& part : splitKeyframe(keyframe)) {
        frames.push_back(std::make_shared<const std::string>(
            protocol::encode(protocol::ServerMessage(std::move(part)))));
    }
    return frames;
}

std::vector<protocol::Events> splitEvents(const protocol::Events& events) {
    if (emptyEvents(events)) {
        return {};
    }
    std::vector<protocol::Events> out(1);
    out.back().time_ms = events.time_ms;
    using protocol::Events;
    take(out, events.joined, &Events::joined, protocol::kMaxEventPlayers);
    take(out, events.spawned, &Events::spawned, protocol::kMaxEventList);
    take(out, events.segments, &Events::segments, protocol::kMaxEventList);
    take(out, events.launched, &Events::launched, protocol::kMaxEventList);
    take(out, events.ended, &Events::ended, protocol::kMaxEventList);
    take(out, events.health, &Events::health, protocol::kMaxEventList);
    take(out, events.knockouts, &Events::knockouts, protocol::kMaxEventList);
    take(out, events.scores, &Events::scores, protocol::kMaxEventPlayers);
    take(out, events.removed, &Events::removed, protocol::kMaxEventList);
    take(out, events.far, &Events::far, protocol::kMaxEventList);
    take(out, events.left, &Events::left, protocol::kMaxEventPlayers);
    // A new round goes first: it resets the scores that the lists then set.
    out.front().round = events.round;
    out.front().round_end_ms = events.round_end_ms;
    return out;
}

std::vector<protocol::Keyframe> splitKeyframe(const protocol::Keyframe& keyframe) {
    std::map<protocol::AvatarId, std::vector<const protocol::SegmentEvent*>> segments_of;
    for (const protocol::SegmentEvent& s : keyframe.segments) {
        segments_of[s.avatar].push_back(&s);
    }
    std::vector<protocol::Keyframe> parts(1);
    parts.back().time_ms = keyframe.time_ms;
    auto open = [&] {
        protocol::Keyframe next;
        next.time_ms = keyframe.time_ms;
        parts.push_back(std::move(next));
    };
    for (const protocol::AvatarSpawned& a : keyframe.avatars) {
        auto it = segments_of.find(a.avatar);
        const std::size_t n = it == segments_of.end() ? 0 : it->second.size();
        protocol::Keyframe& last = parts.back();
        if (last.avatars.size() >= protocol::kMaxKeyframeAvatars ||
            (!last.avatars.empty() && last.segments.size() + n > protocol::kMaxKeyframeSegments)) {
            open();
        }
        parts.back().avatars.push_back(a);
        if (it != segments_of.end()) {
            for (const protocol::SegmentEvent* s : it->second) {
                parts.back().segments.push_back(*s);
            }
            segments_of.erase(it);
        }
    }
    // Segments of avatars the keyframe does not list (none from a server): kept, in the last part.
    for (const auto& [id, list] : segments_of) {
        for (const protocol::SegmentEvent* s : list) {
            if (parts.back().segments.size() >= protocol::kMaxKeyframeSegments) {
                open();
            }
            parts.back().segments.push_back(*s);
        }
    }
    // Rockets, players and scores fill the first parts, each list within its limit.
    const auto fill = [&](const auto& items, auto list, std::size_t limit) {
        std::size_t at = 0;
        for (const auto& item : items) {
            while ((parts[at].*list).size() >= limit) {
                if (++at == parts.size()) {
                    open();
                }
            }
            (parts[at].*list).push_back(item);
        }
    };
    fill(keyframe.rockets, &protocol::Keyframe::rockets, protocol::kMaxKeyframeRockets);
    fill(keyframe.players, &protocol::Keyframe::players, protocol::kMaxKeyframePlayers);
    fill(keyframe.scores, &protocol::Keyframe::scores, protocol::kMaxKeyframePlayers);
    // The round with part 0, which replaces the client's state.
    parts.front().round = keyframe.round;
    parts.front().round_end_ms = keyframe.round_end_ms;
    if (parts.size() > 1) {
        for (std::size_t i = 0; i < parts.size(); ++i) {
            parts[i].part = static_cast<int>(i);
            parts[i].parts = static_cast<int>(parts.size());
        }
    }
    return parts;
}

}  // namespace feint::net
