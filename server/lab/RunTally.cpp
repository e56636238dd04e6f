#include "lab/RunTally.h"

namespace feint::lab {

void RunTally::merge(const RunTally& o) {
    launched += o.launched;
    hits += o.hits;
    exploded += o.exploded;
    expired += o.expired;
    blocked_shots += o.blocked_shots;
    remaining.merge(o.remaining);
    commits += o.commits;
    expansions += o.expansions;
    plan_s += o.plan_s;
    sim_s += o.sim_s;
    runs += o.runs;
    passed += o.passed;
    collision_ticks += o.collision_ticks;
    beyond_m.merge(o.beyond_m);
    time_to_pass_s.merge(o.time_to_pass_s);
    warped_clips += o.warped_clips;
    for (const auto& [clip, n] : o.clips_used) {
        clips_used[clip] += n;
    }
    reversal_s.insert(reversal_s.end(), o.reversal_s.begin(), o.reversal_s.end());
    turn_s.insert(turn_s.end(), o.turn_s.begin(), o.turn_s.end());
    overlap_ticks += o.overlap_ticks;
    avatar_s += o.avatar_s;
    crossings += o.crossings;
}

}  // namespace feint::lab
