#include "bot/BotReport.h"

#include "bot/WilsonInterval.h"

#include <algorithm>
#include <numeric>

namespace feint::bot {
namespace {

nlohmann::json spread(const std::vector<double>& v) {
    if (v.empty()) {
        return {{"mean", 0.0}, {"min", 0.0}, {"max", 0.0}};
    }
    const double sum = std::accumulate(v.begin(), v.end(), 0.0);
    return {{"mean", sum / static_cast<double>(v.size())},
            {"min", *std::min_element(v.begin(), v.end())},
            {"max", *std::max_element(v.begin(), v.end())}};
}

nlohmann::json quantiles(const SampleSet& s) {
    return {{"p50", s.percentile(0.50)},
            {"p99", s.percentile(0.99)},
            {"max", s.max()},
            {"n", s.count()}};
}

}  // namespace

nlohmann::json makeReport(const BotSettings& settings, const ConnectionStats& t,
                          const RunFacts& facts, std::vector<std::string>& failures) {
    const long long outcomes = t.hit + t.obstacle + t.expired;
    const ProportionInterval ci = wilsonInterval(t.hit, outcomes);
    nlohmann::json close_codes = nlohmann::json::object();
    for (const auto& [code, n] : t.close_codes) {
        close_codes[std::to_string(code)] = n;
    }
    failures.clear();
    if (t.protocol_errors > 0) {
        failures.push_back(std::to_string(t.protocol_errors) + " protocol errors");
    }
    if (t.lost > 0) {
        failures.push_back(std::to_string(t.lost) + " accepted rockets without an outcome");
    }
    if (t.pose_failures > 0) {
        failures.push_back(std::to_string(t.pose_failures) + " pose checks failed");
    }
    for (const std::string& f : facts.fatal) {
        failures.push_back(f);
    }
    nlohmann::json r = {
        {"format", "feint-bot-report"},
        {"version", 1},
        {"mode", settings.load ? std::string("load") : std::string(modeName(settings.mode))},
        {"url", settings.url},
        {"room", settings.room},
        {"seed", settings.seed},
        {"duration_s", settings.duration_s},
        {"wall_s", facts.wall_s},
        {"interrupted", facts.interrupted},
        {"connections", facts.connections},
        {"connections_by_mode", facts.by_mode},
        {"requested", t.requested},
        {"accepted", t.accepted},
        {"rejected", t.rejected},
        {"hit", t.hit},
        {"obstacle", t.obstacle},
        {"expired", t.expired},
        {"knockouts", t.knockouts},
        {"knockouts_seen", t.knockouts_seen},
        {"respawns_seen", t.respawns_seen},
        {"lost", t.lost},
        {"unseen", t.unseen},
        {"unacked", t.unacked},
        {"hit_rate",
         outcomes > 0 ? static_cast<double>(t.hit) / static_cast<double>(outcomes) : 0.0},
        {"hit_rate_ci95", {{"method", "wilson"}, {"low", ci.low}, {"high", ci.high}}},
        {"rocket",
         {{"speed_mps_used", t.speed_used_mps},
          {"speed_mps_observed", t.speed_observed_mps},
          {"dist_m", settings.dist_m},
          {"pitch_deg",
           settings.pitch_deg ? nlohmann::json(*settings.pitch_deg) : nlohmann::json("random")},
          {"max_alive", std::clamp(settings.max_alive, 1, 5)},
          {"interval_s", std::max(settings.interval_s, 0.1)},
          {"aim_part", settings.aim_part},
          {"lead", settings.lead}}},
        {"rtt_ms", quantiles(t.rtt_ms)},
        {"event_latency_ms", quantiles(t.event_latency_ms)},
        {"fire_to_launch_ms", quantiles(t.fire_to_launch_ms)},
        {"max_event_gap_ms", t.max_event_gap_ms},
        {"max_stream_gap_ms", t.max_stream_gap_ms},
        {"max_stream_delay_ms", t.max_stream_delay_ms},
        {"per_connection",
         {{"bytes_per_s", spread(facts.bytes_per_s)},
          {"messages_per_s", spread(facts.messages_per_s)}}},
        {"bytes_received", t.bytes_received},
        {"messages_received", t.messages_received},
        {"events_messages", t.events_messages},
        {"connects", t.connects},
        {"disconnects", t.disconnects},
        {"reconnects", t.reconnects},
        {"close_codes", close_codes},
        {"protocol_errors", t.protocol_errors},
        {"server_errors", t.server_errors},
        {"error_samples", t.error_samples},
        {"continuation_frames", t.continuation_frames},
        {"rocket_frames", t.rocket_frames},
        {"pose_check",
         {{"frames", t.pose_frames},
          {"bytes", t.pose_bytes},
          {"bytes_per_avatar",
           t.pose_avatars > 0 ? static_cast<double>(t.pose_bytes) / t.pose_avatars : 0.0},
          {"breaks", t.pose_breaks},
          {"checks", t.pose_checks},
          {"failures", t.pose_failures},
          {"max_error_m", t.pose_max_error_m},
          {"tolerance_m", settings.pose_tolerance_m},
          {"method",
           "part joint positions after forward kinematics over the standard skeleton, local "
           "segment playback vs the server's sampled poses (codec: ~1.5 mm and ~0.22 deg up to "
           "protocol 6, 0.5 mm and 0.11 deg in protocol 7's predicted frames)"}}},
        {"pilot",
         {{"commands_sent", t.commands_sent},
          {"collisions", t.collisions},
          {"collision_samples", t.collision_samples},
          {"collision_method",
           "local: the avatar's part boxes from its locally evaluated pose (50 Hz, 50 ms in "
           "the past) against the scene's static boxes, overlap > 1 cm on every axis; moving "
           "objects are not checked"}}},
        {"server", facts.server},
        {"ok", failures.empty()},
        {"failures", failures},
    };
    return r;
}

}  // namespace feint::bot
