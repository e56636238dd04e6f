#pragma once

#include "bot/SampleSet.h"

#include <map>
#include <string>
#include <vector>

namespace feint::bot {

/// What one connection counted and measured; merged over connections for the report.
struct ConnectionStats {
    // fire / aim
    long long requested = 0;                    ///< fire messages sent
    long long accepted = 0;                     ///< fire_ack ok
    std::map<std::string, long long> rejected;  ///< fire_ack refused, by reason
    long long hit = 0;                          ///< own rockets that hit an avatar
    long long obstacle = 0;                     ///< own rockets that hit an obstacle
    long long expired = 0;                      ///< own rockets that outlived their lifetime
    long long knockouts = 0;       ///< own rockets' hits that knocked an avatar out (protocol 4)
    long long knockouts_seen = 0;  ///< every knockout the room's stream told of (protocol 4)
    long long respawns_seen = 0;   ///< spawns of avatars already held: respawns (protocol 4)
    long long lost = 0;            ///< accepted, and no outcome by the end (a failure)
    long long unseen = 0;          ///< ended while disconnected or skipped (not in the keyframe)
    long long unacked = 0;         ///< fire requests without an answer when the connection dropped
    double speed_used_mps = 0.0;   ///< the speed the last prediction used
    double speed_observed_mps = 0.0;  ///< measured on own launch events
    SampleSet miss_m{20000};  ///< fire: distance of the predicted aim point from the aim at launch
    /// From sending a fire to receiving its rocket's launch event (this bot's clock).
    SampleSet fire_to_launch_ms;

    // every mode
    SampleSet rtt_ms;               ///< ping/pong round trips
    SampleSet event_latency_ms;     ///< receipt minus the events' server time (clock-corrected)
    double max_event_gap_ms = 0.0;  ///< longest wait between two events messages
    /// Longest wait between two frames of the room's stream (events or continuations).
    double max_stream_gap_ms = 0.0;
    /// The most a stream frame came later than the one before it by more than the server's
    /// clock moved between them (wall gap minus the gap of their `t`): a stall on the way,
    /// where a gap of quiet time (nothing to say) scores about 0.
    double max_stream_delay_ms = 0.0;
    long long bytes_received = 0;
    long long messages_received = 0;
    long long events_messages = 0;
    double connected_s = 0.0;   ///< time spent connected (for per-second rates)
    long long connects = 0;     ///< successful joins (welcome)
    long long disconnects = 0;  ///< closes the bot did not ask for
    long long reconnects = 0;
    std::map<int, long long> close_codes;  ///< close codes of unrequested closes
    long long protocol_errors = 0;         ///< undecodable frames, server errors, breaches
    std::map<std::string, long long> server_errors;  ///< `error` messages by code
    std::vector<std::string> error_samples;          ///< the first few, for humans
    long long continuation_frames = 0;               ///< binary continuations (protocol 3)
    long long rocket_frames = 0;  ///< binary rocket events (protocol 5), also in events_messages

    // watch
    long long pose_frames = 0;
    long long pose_bytes = 0;     ///< of the pose frames
    long long pose_avatars = 0;   ///< avatar records in them
    long long pose_breaks = 0;    ///< predicted frames (protocol 7) that did not follow: a skip
    long long pose_checks = 0;    ///< avatar poses compared
    long long pose_failures = 0;  ///< over the tolerance, or not evaluable locally
    double pose_max_error_m = 0.0;

    // pilot
    long long commands_sent = 0;
    long long collisions = 0;         ///< entries into an obstacle (rising edges)
    long long collision_samples = 0;  ///< poses checked

    /// Adds another connection's counts and samples to these.
    void merge(const ConnectionStats& other);
    /// Records a protocol error with a description (kept for the first few).
    void protocolError(const std::string& what);
};

}  // namespace feint::bot
