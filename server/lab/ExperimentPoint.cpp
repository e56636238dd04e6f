#include "lab/ExperimentPoint.h"

#include <cmath>
#include <stdexcept>

namespace feint::lab {
namespace {

double number(const nlohmann::json& v, double lo, double hi, const char* what) {
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < lo ||
        v.get<double>() > hi) {
        throw std::invalid_argument(std::string("expected ") + what);
    }
    return v.get<double>();
}

int integer(const nlohmann::json& v, int lo, int hi, const char* what) {
    if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi) {
        throw std::invalid_argument(std::string("expected ") + what);
    }
    return v.get<int>();
}

bool boolean(const nlohmann::json& v) {
    if (!v.is_boolean()) {
        throw std::invalid_argument("expected true or false");
    }
    return v.get<bool>();
}

std::string text(const nlohmann::json& v) {
    if (!v.is_string() || v.get<std::string>().empty()) {
        throw std::invalid_argument("expected a non-empty string");
    }
    return v.get<std::string>();
}

const std::string kPlannerPrefix = "planner.";

// Checks an object of planner settings (naming the bad field) and returns it.
nlohmann::json plannerObject(const nlohmann::json& value) {
    for (const char* own : {"command_strategy", "dodge_strategy", "analysis", "max_depth"}) {
        if (value.contains(own)) {
            throw std::invalid_argument(std::string("'") + own +
                                        "' has a parameter of its own (strategy, analysis, "
                                        "max_depth)");
        }
    }
    planner::plannerSettingsFromJson(value);  // validates: names the bad field
    return value;
}

}  // namespace

void applyParameter(ExperimentPoint& p, const std::string& name, const nlohmann::json& value) {
    if (name == "scene") {
        p.scene = text(value);
    } else if (name == "ms_per_frame") {
        p.ms_per_frame = number(value, 0.01, 1000.0, "milliseconds in [0.01, 1000]");
    } else if (name == "strategy") {
        const auto s = planner::strategyFromName(text(value));
        if (!s) {
            throw std::invalid_argument(
                "expected goal_aging, goal_only, breadth_first, goal_depth or goal_depth_aging");
        }
        p.strategy = s;
    } else if (name == "analysis") {
        const auto a = planner::analysisFromName(text(value));
        if (!a) {
            throw std::invalid_argument("expected best_path, best_subtree or root_children");
        }
        p.analysis = *a;
    } else if (name == "max_depth") {
        p.max_depth = integer(value, 0, 1000, "an integer in [0, 1000] (0: unlimited)");
    } else if (name == "max_alive") {
        p.max_alive = integer(value, 1, 1000, "an integer in [1, 1000]");
    } else if (name == "speed_mps") {
        p.speed_mps = number(value, 0.1, 1000.0, "metres per second in [0.1, 1000]");
    } else if (name == "pitch_deg") {
        p.pitch_deg = number(value, 0.0, 90.0, "degrees in [0, 90]");
    } else if (name == "dist_m") {
        p.dist_m = number(value, 0.5, 1000.0, "metres in [0.5, 1000]");
    } else if (name == "min_interval_s") {
        p.min_interval_s = number(value, 0.0, 60.0, "seconds in [0, 60]");
    } else if (name == "lead") {
        p.lead = boolean(value);
    } else if (name == "vary_scene") {
        p.vary_scene = boolean(value);
    } else if (name == "fire_distance_m") {
        p.fire_distance_m = number(value, 0.5, 1000.0, "metres in [0.5, 1000]");
    } else if (name == "shot_speed_mps") {
        p.shot_speed_mps = number(value, 0.1, 1000.0, "metres per second in [0.1, 1000]");
    } else if (name == "reload_s") {
        p.reload_s = number(value, 0.0, 60.0, "seconds in [0, 60]");
    } else if (name == "route") {
        p.route = text(value);
    } else if (name == "avoidance") {
        // Shorthand for the planner's two settings of avatars as obstacles.
        const std::string v = value.is_string() ? value.get<std::string>() : std::string();
        if (v != "off" && v != "priorities" && v != "reservations") {
            throw std::invalid_argument("expected off, priorities or reservations");
        }
        nlohmann::json merged = p.planner;
        merged["avoid_avatars"] = v != "off";
        merged["avoid_avatars_reserve"] = v == "reservations";
        p.planner = plannerObject(merged);
    } else if (name == "group_size") {
        p.group_size = integer(value, 1, 500, "an integer in [1, 500]");
    } else if (name == "abreast") {
        p.abreast = integer(value, 1, 100, "an integer in [1, 100]");
    } else if (name == "spacing_m") {
        p.spacing_m = number(value, 0.5, 100.0, "metres in [0.5, 100]");
    } else if (name == "gap_m") {
        p.gap_m = number(value, 1.0, 1000.0, "metres in [1, 1000]");
    } else if (name == "rockets") {
        p.rockets = boolean(value);
    } else if (name == "nodes_per_s") {
        p.nodes_per_s = number(value, 0.1, 1.0e6, "expansions a second in [0.1, 1e6]");
    } else if (name == "planner") {
        if (!value.is_object()) {
            throw std::invalid_argument("expected an object of planner settings");
        }
        p.planner = plannerObject(value);
    } else if (name.rfind(kPlannerPrefix, 0) == 0 && name.size() > kPlannerPrefix.size()) {
        if (value.is_object() || value.is_array()) {
            throw std::invalid_argument("expected one value (a number, a boolean or a name)");
        }
        nlohmann::json merged = p.planner;
        merged[name.substr(kPlannerPrefix.size())] = value;
        p.planner = plannerObject(merged);
    } else {
        throw std::invalid_argument("unknown parameter");
    }
}

}  // namespace feint::lab
