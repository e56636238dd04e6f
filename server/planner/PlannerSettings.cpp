#include "planner/PlannerSettings.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace feint::planner {
namespace {

constexpr std::array<std::pair<Strategy, const char*>, 5> kStrategies = {{
    {Strategy::GoalAging, "goal_aging"},
    {Strategy::GoalOnly, "goal_only"},
    {Strategy::BreadthFirst, "breadth_first"},
    {Strategy::GoalDepth, "goal_depth"},
    {Strategy::GoalDepthAging, "goal_depth_aging"},
}};

constexpr std::array<std::pair<Analysis, const char*>, 3> kAnalyses = {{
    {Analysis::BestPath, "best_path"},
    {Analysis::BestSubtree, "best_subtree"},
    {Analysis::RootChildren, "root_children"},
}};

float number(const nlohmann::json& v, const std::string& field, float lo, float hi) {
    if (!v.is_number()) {
        throw std::invalid_argument("planner field '" + field + "': expected a number");
    }
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < lo || d > hi) {
        throw std::invalid_argument("planner field '" + field + "': must lie in [" +
                                    std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return static_cast<float>(d);
}

int integer(const nlohmann::json& v, const std::string& field, int lo, int hi) {
    if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi) {
        throw std::invalid_argument("planner field '" + field + "': expected an integer in [" +
                                    std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return v.get<int>();
}

}  // namespace

std::optional<Strategy> strategyFromName(const std::string& name) {
    for (const auto& [s, n] : kStrategies) {
        if (name == n) {
            return s;
        }
    }
    return std::nullopt;
}

std::optional<Analysis> analysisFromName(const std::string& name) {
    for (const auto& [a, n] : kAnalyses) {
        if (name == n) {
            return a;
        }
    }
    return std::nullopt;
}

std::string strategyName(Strategy s) {
    for (const auto& [k, n] : kStrategies) {
        if (k == s) {
            return n;
        }
    }
    return "?";
}

std::string analysisName(Analysis a) {
    for (const auto& [k, n] : kAnalyses) {
        if (k == a) {
            return n;
        }
    }
    return "?";
}

PlannerSettings plannerSettingsFromJson(const nlohmann::json& object, PlannerSettings s) {
    if (!object.is_object()) {
        throw std::invalid_argument("planner settings: expected an object");
    }
    for (auto it = object.begin(); it != object.end(); ++it) {
        const std::string& key = it.key();
        const nlohmann::json& v = it.value();
        auto strategy = [&](Strategy& out) {
            const auto parsed =
                v.is_string() ? strategyFromName(v.get<std::string>()) : std::nullopt;
            if (!parsed) {
                throw std::invalid_argument("planner field '" + key + "': unknown strategy");
            }
            out = *parsed;
        };
        if (key == "command_strategy") {
            strategy(s.command_strategy);
        } else if (key == "dodge_strategy") {
            strategy(s.dodge_strategy);
        } else if (key == "analysis") {
            const auto parsed =
                v.is_string() ? analysisFromName(v.get<std::string>()) : std::nullopt;
            if (!parsed) {
                throw std::invalid_argument("planner field 'analysis': unknown analysis");
            }
            s.analysis = *parsed;
        } else if (key == "max_depth") {
            s.max_depth = integer(v, key, 0, 1000);
        } else if (key == "warp_depth") {
            s.warp_depth = integer(v, key, 0, 1000);
        } else if (key == "node_capacity") {
            s.node_capacity = integer(v, key, 16, 1 << 22);
        } else if (key == "idle_match") {
            s.idle_match = number(v, key, 0.0f, 1.0f);
        } else if (key == "horizon_s") {
            s.horizon_s = number(v, key, 0.0f, 1000.0f);
        } else if (key == "command_horizon_s") {
            s.command_horizon_s = number(v, key, 0.0f, 1000.0f);
        } else if (key == "mu_aging") {
            s.mu_aging = number(v, key, 0.0f, 100.0f);
        } else if (key == "command_mu_aging") {
            s.command_mu_aging = number(v, key, 0.0f, 100.0f);
        } else if (key == "mu_depth") {
            s.mu_depth = number(v, key, 0.0f, 100.0f);
        } else if (key == "mu_blood") {
            s.mu_blood = number(v, key, 0.0f, 1.0f);
        } else if (key == "alert_range_m") {
            s.alert_range_m = number(v, key, 0.01f, 100.0f);
        } else if (key == "warp_min_expansions_per_s") {
            s.warp_min_expansions_per_s = number(v, key, 0.0f, 1e9f);
        } else if (key == "exits_horizon_s") {
            s.exits_horizon_s = number(v, key, 0.0f, 60.0f);
        } else if (key == "found_transition_preference") {
            s.found_transition_preference = number(v, key, 0.0f, 1.0f);
        } else if (key == "loop_preference") {
            s.loop_preference = number(v, key, 0.0f, 1.0f);
        } else if (key == "avoid_avatars_horizon_s") {
            s.avoid_avatars_horizon_s = number(v, key, 0.0f, 60.0f);
        } else if (key == "damage_per_hit") {
            s.damage_per_hit = number(v, key, 0.0f, 1000.0f);
        } else if (key == "body_height_m") {
            s.body_height_m = number(v, key, 0.0f, 3.0f);
        } else if (key == "still_radius_m") {
            s.still_radius_m = number(v, key, 0.0f, 10.0f);
        } else if (key == "common_horizon" || key == "prefer_short_clips_when_dodging" ||
                   key == "filter_threats_by_reach" || key == "prune_when_full" ||
                   key == "avoid_avatars" || key == "avoid_avatars_by_priority" ||
                   key == "avoid_avatars_reserve") {
            if (!v.is_boolean()) {
                throw std::invalid_argument("planner field '" + key + "': expected a boolean");
            }
            bool& field = key == "common_horizon" ? s.common_horizon
                          : key == "prefer_short_clips_when_dodging"
                              ? s.prefer_short_clips_when_dodging
                          : key == "filter_threats_by_reach" ? s.filter_threats_by_reach
                          : key == "prune_when_full"         ? s.prune_when_full
                          : key == "avoid_avatars"           ? s.avoid_avatars
                          : key == "avoid_avatars_reserve"   ? s.avoid_avatars_reserve
                                                             : s.avoid_avatars_by_priority;
            field = v.get<bool>();
        } else {
            throw std::invalid_argument("planner settings: unknown field '" + key + "'");
        }
    }
    return s;
}

}  // namespace feint::planner
