#include "net/Metrics.h"

#include "planner/TreeNode.h"

#include <prometheus/counter.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>
#include <prometheus/text_serializer.h>

namespace feint::net {
namespace {

const prometheus::Histogram::BucketBoundaries& secondsBuckets() {
    static const prometheus::Histogram::BucketBoundaries b = {
        0.0001, 0.00025, 0.0005, 0.001, 0.002, 0.004, 0.008, 0.0167,
        0.033,  0.066,   0.1,    0.25,  0.5,   1.0,   2.5};  // up to seconds: a starved tick shows
    return b;
}

}  // namespace

Metrics::Metrics() : m_registry(std::make_shared<prometheus::Registry>()) {
    using namespace prometheus;
    m_phase = &BuildHistogram()
                   .Name("feint_tick_phase_seconds")
                   .Help("Wall time of each tick phase (inputs, world, plan, publish)")
                   .Register(*m_registry);
    m_tick = &BuildHistogram()
                  .Name("feint_tick_seconds")
                  .Help("Wall time of a whole tick")
                  .Register(*m_registry);
    m_expansions = &BuildCounter()
                        .Name("feint_planner_expansions_total")
                        .Help("Motion tree node expansions")
                        .Register(*m_registry);
    m_commits = &BuildCounter()
                     .Name("feint_planner_commits_total")
                     .Help("Motion segments committed")
                     .Register(*m_registry);
    m_overlaps = &BuildCounter()
                      .Name("feint_avatar_overlap_ticks_total")
                      .Help(
                          "Avatar-ticks in which a part box of one avatar overlapped another's "
                          "(interpenetration)")
                      .Register(*m_registry);
    m_knockouts = &BuildCounter()
                       .Name("feint_knockouts_total")
                       .Help("Avatars knocked out: their health reached 0")
                       .Register(*m_registry);
    m_respawns = &BuildCounter()
                      .Name("feint_respawns_total")
                      .Help("Knocked-out avatars that stood again at their spawn")
                      .Register(*m_registry);
    m_loops = &BuildCounter()
                   .Name("feint_planner_loops_total")
                   .Help(
                       "Avatars caught alternating between two opposite clips under one "
                       "command for 3 s or more (each loop once; the tree then breaks it)")
                   .Register(*m_registry);
    m_warped_clips = &BuildCounter()
                          .Name("feint_warped_clips_total")
                          .Help("Clips started as a warped variant (the warps motion graph)")
                          .Register(*m_registry);
    m_ticks = &BuildCounter().Name("feint_ticks_total").Help("Ticks run").Register(*m_registry);
    m_budget_scale = &BuildGauge()
                          .Name("feint_planner_budget_scale")
                          .Help("Adaptive planning budget factor (1 = full budget)")
                          .Register(*m_registry);
    m_tree_bytes = &BuildGauge()
                        .Name("feint_planner_tree_bytes")
                        .Help("Bytes the planning trees' node pools hold (their high-water marks)")
                        .Register(*m_registry);
    m_avatars = &BuildGauge().Name("feint_avatars").Help("Avatars per room").Register(*m_registry);
    m_rockets_live =
        &BuildGauge().Name("feint_rockets_live").Help("Rockets in flight").Register(*m_registry);
    m_rockets = &BuildCounter()
                     .Name("feint_rockets_ended_total")
                     .Help("Rockets ended, by outcome (hit, obstacle, expired)")
                     .Register(*m_registry);
    m_launched = &BuildCounter()
                      .Name("feint_rockets_launched_total")
                      .Help("Rockets launched, by source (launcher, player)")
                      .Register(*m_registry);
    m_errors = &BuildCounter()
                    .Name("feint_errors_total")
                    .Help("Refused client messages and faults, by kind")
                    .Register(*m_registry);
    m_stale = &BuildCounter()
                   .Name("feint_stale_inputs_total")
                   .Help("Inputs ignored for a seq not above the last accepted, by type")
                   .Register(*m_registry);
    for (const char* type : {"cmd", "cam"}) {
        m_stale->Add({{"type", type}});
    }
    m_slow = &BuildCounter()
                  .Name("feint_slow_client_total")
                  .Help("Slow-consumer actions (skipped, closed)")
                  .Register(*m_registry);
    m_faults = &BuildCounter()
                    .Name("feint_faults_total")
                    .Help("Client faults, by kind (malformed, flood, slow, abrupt)")
                    .Register(*m_registry);
    for (const char* kind :
         {"malformed", "flood_closed", "slow_client_closed", "abrupt_disconnect"}) {
        m_faults->Add({{"kind", kind}});  // every kind listed from the start, at 0
    }
    m_connections_opened = &BuildCounter()
                                .Name("feint_connections_opened_total")
                                .Help("WebSocket sessions opened")
                                .Register(*m_registry)
                                .Add({});
    m_clients =
        &BuildGauge().Name("feint_clients").Help("Connected clients").Register(*m_registry).Add({});
    auto& bytes = BuildCounter()
                      .Name("feint_network_bytes_total")
                      .Help("WebSocket payload bytes, by direction")
                      .Register(*m_registry);
    m_bytes_in = &bytes.Add({{"direction", "in"}});
    m_bytes_out = &bytes.Add({{"direction", "out"}});
    auto& messages = BuildCounter()
                         .Name("feint_network_messages_total")
                         .Help("WebSocket messages, by direction")
                         .Register(*m_registry);
    m_messages_in = &messages.Add({{"direction", "in"}});
    m_messages_out = &messages.Add({{"direction", "out"}});
}

Metrics::~Metrics() = default;

void Metrics::recordTick(const std::string& room, const sim::TickProfile& p) {
    m_phase->Add({{"room", room}, {"phase", "inputs"}}, secondsBuckets()).Observe(p.inputs_s);
    m_phase->Add({{"room", room}, {"phase", "world"}}, secondsBuckets()).Observe(p.world_s);
    m_phase->Add({{"room", room}, {"phase", "plan"}}, secondsBuckets()).Observe(p.plan_s);
    m_phase->Add({{"room", room}, {"phase", "publish"}}, secondsBuckets()).Observe(p.publish_s);
    m_tick->Add({{"room", room}}, secondsBuckets()).Observe(p.total_s());
    m_expansions->Add({{"room", room}}).Increment(static_cast<double>(p.expansions));
    m_commits->Add({{"room", room}}).Increment(static_cast<double>(p.commits));
    m_loops->Add({{"room", room}}).Increment(static_cast<double>(p.loops));
    m_warped_clips->Add({{"room", room}}).Increment(static_cast<double>(p.warped_clips));
    m_overlaps->Add({{"room", room}}).Increment(static_cast<double>(p.overlap_ticks));
    m_ticks->Add({{"room", room}}).Increment();
    m_budget_scale->Add({{"room", room}}).Set(p.budget_scale);
    m_tree_bytes->Add({{"room", room}})
        .Set(static_cast<double>(p.tree_nodes_held) *
             static_cast<double>(sizeof(planner::TreeNode)));
}

void Metrics::setAvatars(const std::string& room, double count) {
    m_avatars->Add({{"room", room}}).Set(count);
}
void Metrics::setRockets(const std::string& room, double count) {
    m_rockets_live->Add({{"room", room}}).Set(count);
}
void Metrics::setClients(double count) {
    m_clients->Set(count);
}
void Metrics::addBytesIn(double bytes) {
    m_bytes_in->Increment(bytes);
}
void Metrics::addBytesOut(double bytes) {
    m_bytes_out->Increment(bytes);
}
void Metrics::addMessageIn() {
    m_messages_in->Increment();
}
void Metrics::addMessageOut(double count) {
    m_messages_out->Increment(count);
}
void Metrics::addRocketOutcome(const std::string& outcome) {
    m_rockets->Add({{"outcome", outcome}}).Increment();
}
void Metrics::addRocketLaunched(const std::string& source) {
    m_launched->Add({{"source", source}}).Increment();
}
void Metrics::addKnockouts(const std::string& room, double knockouts, double respawns) {
    m_knockouts->Add({{"room", room}}).Increment(knockouts);
    m_respawns->Add({{"room", room}}).Increment(respawns);
}
void Metrics::addError(const std::string& kind) {
    m_errors->Add({{"kind", kind}}).Increment();
}
void Metrics::addStaleInput(const std::string& type) {
    m_stale->Add({{"type", type}}).Increment();
}
void Metrics::addSlowClient(const std::string& action) {
    m_slow->Add({{"action", action}}).Increment();
}
void Metrics::addFault(const std::string& kind) {
    m_faults->Add({{"kind", kind}}).Increment();
}
void Metrics::addConnectionOpened() {
    m_connections_opened->Increment();
}

std::string Metrics::serialize() const {
    prometheus::TextSerializer serializer;
    return serializer.Serialize(m_registry->Collect());
}

}  // namespace feint::net
