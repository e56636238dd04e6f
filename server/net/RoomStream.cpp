#include "net/RoomStream.h"

#include "net/SampledPoses.h"
#include "net/TreeMessage.h"
#include "protocol/JsonCodec.h"
#include "sim/Simulation.h"

#include <memory>
#include <utility>

namespace feint::net {

RoomStream::RoomStream(const motion::MotionLibrary& library, const world::FieldBounds& bounds,
                       const sim::StreamRules& rules)
    : m_library(library),
      m_bounds(bounds),
      m_rules{rules.interest_m, rules.interest_m + 5.0,
              static_cast<std::size_t>(rules.interest_avatars), rules.interest_bytes_per_s} {}

StreamSession& RoomStream::open(std::uint64_t session, protocol::PlayerId player, int version,
                                bool has_interest) {
    StreamSession& s = m_sessions[session];
    s = StreamSession{};
    s.player = player;
    s.version = version;
    s.has_interest = has_interest;
    return s;
}

void RoomStream::close(std::uint64_t session) {
    m_sessions.erase(session);
}

StreamSession* RoomStream::find(std::uint64_t session) {
    auto it = m_sessions.find(session);
    return it == m_sessions.end() ? nullptr : &it->second;
}

void RoomStream::toSession(std::uint64_t session, std::string payload, bool binary) {
    RoomOutput out;
    out.session = session;
    out.payload = std::make_shared<const std::string>(std::move(payload));
    out.binary = binary;
    m_out.push_back(std::move(out));
}

std::vector<RoomOutput> RoomStream::take() {
    std::vector<RoomOutput> out;
    out.swap(m_out);
    return out;
}

void RoomStream::keyframeDue(std::uint64_t session, bool joined) {
    m_keyframes_due.push_back({session, joined});
}

void RoomStream::keyframeAll() {
    for (const auto& [session, s] : m_sessions) {
        m_keyframes_due.push_back({session, false});
    }
}

std::vector<std::optional<glm::vec2>> RoomStream::avatarPositions(const world::World& world,
                                                                  const StreamIds& ids) const {
    std::vector<std::optional<glm::vec2>> positions(ids.by_id.size());
    for (std::size_t id = 0; id < ids.by_id.size(); ++id) {
        if (const std::optional<motion::Placement> p =
                world.groundAt(ids.by_id[id], world.time())) {
            positions[id] = p->position;
        }
    }
    return positions;
}

void RoomStream::flushKeyframes(const world::World& world, const StreamIds& ids,
                                const std::function<protocol::Keyframe()>& keyframe) {
    std::map<int, std::vector<std::shared_ptr<const std::string>>> frames;  // by version
    std::optional<std::vector<std::optional<glm::vec2>>> positions;         // taken once, if needed
    std::vector<protocol::RocketId> rockets;
    for (const KeyframeDue& due : m_keyframes_due) {
        StreamSession* s = find(due.session);
        if (s == nullptr) {
            continue;  // left in the same tick
        }
        auto it = frames.find(s->version);
        if (it == frames.end()) {
            it = frames.emplace(s->version, keyframeFrames(keyframe(), s->version)).first;
        }
        // A session that skipped frames gets this keyframe: its next pose frame is a key frame.
        s->subscriptions.restartPoses();
        if (s->has_interest) {
            // The keyframe holds the whole room: the next publish drops what is far.
            if (!positions) {
                positions = avatarPositions(world, ids);
                for (const world::RocketHandle h : world.rockets()) {
                    rockets.push_back(world.rocket(h)->id);
                }
            }
            s->interest.holdAll(*positions);
            s->interest.holdRockets(rockets);
            s->next_interest_s = 0.0;
        }
        bool first = true;
        for (const std::shared_ptr<const std::string>& frame : it->second) {
            RoomOutput out;
            out.session = due.session;
            out.payload = frame;
            out.joined = due.joined && first;
            out.own_stream = out.joined && s->has_interest;
            out.keyframe = true;
            out.version = s->version;
            m_out.push_back(std::move(out));
            first = false;
        }
    }
    m_keyframes_due.clear();
}

void RoomStream::publishTick(const world::World& world, protocol::Events events,
                             const std::vector<world::WorldEvent>& world_events,
                             const std::vector<protocol::AvatarId>& spawned,
                             const std::set<protocol::AvatarId>& respawned, const StreamIds& ids,
                             const PilotOf& pilot_of, const CentreOf& centre_of,
                             std::int64_t now_ms) {
    events.time_ms = now_ms;
    const std::vector<TickSegment> segments =
        tickSegments(world, m_library, world_events, spawned, ids, now_ms);
    addRocketEvents(events, world, world_events, ids);
    // Each version its stream (Stream.h, forVersion): 1 every segment, 2 all but the
    // predictable ones, 3 the continuing ones in a binary frame before the events, 5 the
    // rockets in one too; 6 gives a pilot or shooter its interest only (publishInterest).
    std::set<int> versions;
    std::vector<std::pair<std::uint64_t, StreamSession*>> own;
    for (auto& [session, s] : m_sessions) {
        if (s.has_interest) {
            own.emplace_back(session, &s);
        } else {
            versions.insert(s.version);
        }
    }
    for (RoomOutput& out : tickBroadcasts(events, segments, versions, respawned)) {
        m_out.push_back(std::move(out));
    }
    if (!own.empty()) {
        publishInterest(world, forVersion(events, segments, 6, respawned), own, ids, pilot_of,
                        centre_of, now_ms);
    }
}

void RoomStream::publishInterest(const world::World& world, const VersionedTick& tick,
                                 const std::vector<std::pair<std::uint64_t, StreamSession*>>& own,
                                 const StreamIds& ids, const PilotOf& pilot_of,
                                 const CentreOf& centre_of, std::int64_t now_ms) {
    constexpr double kInterestPeriodS = 0.25;
    const double now = world.time();
    std::optional<std::vector<std::optional<glm::vec2>>> positions;  // taken once, if due
    for (const auto& [session, s] : own) {
        InterestChange change;
        if (now + 1e-9 >= s->next_interest_s) {
            // Staggered by session, so that a crowd of clients spreads over the period.
            s->next_interest_s =
                now + kInterestPeriodS * (1.0 + static_cast<double>(session % 8) / 64.0);
            if (!positions) {
                positions = avatarPositions(world, ids);
            }
            change = s->interest.update(*positions, centre_of(session), m_rules, now);
        }
        std::vector<protocol::AvatarSpawned> entered_spawns;
        std::vector<protocol::SegmentEvent> entered_segments;
        for (const protocol::AvatarId id : change.entered) {
            const world::AvatarHandle h = ids.by_id[id];
            addAvatarState(world, h, id, pilot_of(h), now_ms, entered_spawns, entered_segments);
        }
        const VersionedTick mine =
            forInterest(tick, s->interest, change, entered_spawns, entered_segments, s->player);
        for (RoomOutput& out : tickFrames(mine, session, s->version)) {
            s->interest.sent(out.payload->size());
            m_out.push_back(std::move(out));
        }
    }
}

void RoomStream::sendPoses(const world::World& world, const StreamIds& ids, std::int64_t now_ms) {
    std::optional<SampledPoses> sampled;  // each avatar sampled once, for every session due
    for (auto& [session, s] : m_sessions) {
        Subscriptions& sub = s.subscriptions;
        if (!sub.posesDue(world.time())) {
            continue;
        }
        if (!sampled) {
            sampled.emplace(m_library, world, ids.by_id, m_bounds,
                            static_cast<std::uint32_t>(now_ms));
        }
        RoomOutput out;
        out.session = session;
        out.payload = std::make_shared<const std::string>(
            sub.encodePoses(sampled->snapshot(sub.poseAvatars()), s.version));
        out.binary = true;
        out.droppable = true;
        m_out.push_back(std::move(out));
    }
}

void RoomStream::sendTrees(const sim::Simulation& sim, const StreamIds& ids, std::int64_t now_ms) {
    const double now = sim.world().time();
    for (auto& [session, s] : m_sessions) {
        Subscriptions& sub = s.subscriptions;
        if (!sub.treeDue(now)) {
            continue;
        }
        if (sub.treeAvatar() >= ids.by_id.size()) {
            sub.endTree();  // the avatar is gone with a reset: the subscription ends
            continue;
        }
        if (const planner::MotionTree* tree = sim.tree(ids.by_id[sub.treeAvatar()])) {
            toSession(session, protocol::encode(protocol::ServerMessage(
                                   treeMessage(*tree, sub.treeAvatar(), sub.treeMaxNodes(), now_ms,
                                               sim.lastProfile().nodes_per_avatar))));
        }
    }
}

}  // namespace feint::net
