#include "bot/ConnectionStats.h"

#include <algorithm>

namespace feint::bot {

void ConnectionStats::merge(const ConnectionStats& o) {
    requested += o.requested;
    accepted += o.accepted;
    for (const auto& [k, v] : o.rejected) {
        rejected[k] += v;
    }
    hit += o.hit;
    obstacle += o.obstacle;
    expired += o.expired;
    knockouts += o.knockouts;
    knockouts_seen += o.knockouts_seen;
    respawns_seen += o.respawns_seen;
    lost += o.lost;
    unseen += o.unseen;
    unacked += o.unacked;
    speed_used_mps = std::max(speed_used_mps, o.speed_used_mps);
    speed_observed_mps = std::max(speed_observed_mps, o.speed_observed_mps);
    miss_m.merge(o.miss_m);
    fire_to_launch_ms.merge(o.fire_to_launch_ms);
    rtt_ms.merge(o.rtt_ms);
    event_latency_ms.merge(o.event_latency_ms);
    max_event_gap_ms = std::max(max_event_gap_ms, o.max_event_gap_ms);
    max_stream_gap_ms = std::max(max_stream_gap_ms, o.max_stream_gap_ms);
    max_stream_delay_ms = std::max(max_stream_delay_ms, o.max_stream_delay_ms);
    bytes_received += o.bytes_received;
    messages_received += o.messages_received;
    events_messages += o.events_messages;
    connected_s += o.connected_s;
    connects += o.connects;
    disconnects += o.disconnects;
    reconnects += o.reconnects;
    for (const auto& [k, v] : o.close_codes) {
        close_codes[k] += v;
    }
    protocol_errors += o.protocol_errors;
    for (const auto& [k, v] : o.server_errors) {
        server_errors[k] += v;
    }
    for (const std::string& s : o.error_samples) {
        if (error_samples.size() < 10) {
            error_samples.push_back(s);
        }
    }
    pose_frames += o.pose_frames;
    pose_bytes += o.pose_bytes;
    pose_avatars += o.pose_avatars;
    pose_breaks += o.pose_breaks;
    continuation_frames += o.continuation_frames;
    rocket_frames += o.rocket_frames;
    pose_checks += o.pose_checks;
    pose_failures += o.pose_failures;
    pose_max_error_m = std::max(pose_max_error_m, o.pose_max_error_m);
    commands_sent += o.commands_sent;
    collisions += o.collisions;
    collision_samples += o.collision_samples;
}

void ConnectionStats::protocolError(const std::string& what) {
    ++protocol_errors;
    if (error_samples.size() < 10) {
        error_samples.push_back(what);
    }
}

}  // namespace feint::bot
