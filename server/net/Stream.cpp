#include "net/Stream.h"

#include "protocol/JsonCodec.h"

#include <algorithm>
#include <map>
#include <set>

namespace feint::net {
namespace {

bool emptyEvents(const protocol::Events& e) {
    return e.joined.empty() && e.spawned.empty() && e.segments.empty() && e.launched.empty() &&
           e.ended.empty() && e.health.empty() && e.removed.empty() && e.left.empty();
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

bool predictable(const motion::MotionLibrary& library, const motion::MotionSegment& previous,
                 const motion::MotionSegment& segment) {
    if (!library.hasClip(previous.clip)) {
        return false;
    }
    const int goes_on = library.clip(previous.clip).goes_on;
    return goes_on != 0 && goes_on == segment.clip;
}

VersionedTick forVersion(const protocol::Events& events, const std::vector<TickSegment>& segments,
                         int version) {
    VersionedTick out;
    out.events = events;
    out.events.segments.clear();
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

std::vector<RoomOutput> tickBroadcasts(const protocol::Events& events,
                                       const std::vector<TickSegment>& segments,
                                       const std::set<int>& versions) {
    std::vector<RoomOutput> outs;
    const auto broadcast = [&](std::string payload, bool binary, int version) {
        RoomOutput out;
        out.session = 0;
        out.payload = std::make_shared<const std::string>(std::move(payload));
        out.binary = binary;
        out.droppable = true;
        out.version = version;
        outs.push_back(std::move(out));
    };
    for (const int version : versions) {
        VersionedTick tick = forVersion(events, segments, version);
        if (tick.continuations) {
            broadcast(protocol::encodeContinuations(*tick.continuations), true, version);
        }
        for (protocol::Events& part : splitEvents(tick.events)) {
            broadcast(protocol::encode(protocol::ServerMessage(std::move(part))), false, version);
        }
    }
    return outs;
}

std::vector<std::shared_ptr<const std::string>> keyframeFrames(const protocol::Keyframe& keyframe,
                                                               int version) {
    std::vector<std::shared_ptr<const std::string>> frames;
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
    take(out, events.removed, &Events::removed, protocol::kMaxEventList);
    take(out, events.left, &Events::left, protocol::kMaxEventPlayers);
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
    std::size_t at = 0;
    for (const protocol::RocketLaunched& r : keyframe.rockets) {
        while (parts[at].rockets.size() >= protocol::kMaxKeyframeRockets) {
            if (++at == parts.size()) {
                open();
            }
        }
        parts[at].rockets.push_back(r);
    }
    at = 0;
    for (const protocol::PlayerJoined& p : keyframe.players) {
        while (parts[at].players.size() >= protocol::kMaxKeyframePlayers) {
            if (++at == parts.size()) {
                open();
            }
        }
        parts[at].players.push_back(p);
    }
    if (parts.size() > 1) {
        for (std::size_t i = 0; i < parts.size(); ++i) {
            parts[i].part = static_cast<int>(i);
            parts[i].parts = static_cast<int>(parts.size());
        }
    }
    return parts;
}

}  // namespace feint::net
