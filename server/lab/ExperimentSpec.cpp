#include "lab/ExperimentSpec.h"

#include "core/JsonSchema.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace feint::embedded {
extern const char* const kExperimentSchema;
}

namespace feint::lab {
namespace {

ExperimentKind kindFromName(const std::string& name) {
    if (name == "scenes") {
        return ExperimentKind::Scenes;
    }
    if (name == "maze") {
        return ExperimentKind::Maze;
    }
    if (name == "shooter") {
        return ExperimentKind::Shooter;
    }
    if (name == "response") {
        return ExperimentKind::Response;
    }
    if (name == "crossing") {
        return ExperimentKind::Crossing;
    }
    return ExperimentKind::RandomRockets;  // the schema allows nothing else
}

SampleSpec samples(const nlohmann::ordered_json& s) {
    SampleSpec out;
    out.duration_s = s["duration_s"].get<double>();
    out.repeats = s["repeats"].get<int>();
    return out;
}

}  // namespace

std::int64_t BudgetSpec::nodesPerTick(double ms_per_frame) const {
    return std::max<std::int64_t>(1, std::llround(msPerTick(ms_per_frame) * nodes_per_ms));
}

std::string experimentKindName(ExperimentKind kind) {
    switch (kind) {
        case ExperimentKind::Scenes:
            return "scenes";
        case ExperimentKind::Maze:
            return "maze";
        case ExperimentKind::RandomRockets:
            return "random_rockets";
        case ExperimentKind::Shooter:
            return "shooter";
        case ExperimentKind::Response:
            return "response";
        case ExperimentKind::Crossing:
            return "crossing";
    }
    return "random_rockets";
}

ExperimentSpec ExperimentSpec::load(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw ExperimentError(path + ": cannot be read");
    }
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::ordered_json doc;
    try {
        doc = nlohmann::ordered_json::parse(text.str());
    } catch (const nlohmann::json::parse_error& e) {
        // e.byte is the offset of the error: name the line.
        const std::string s = text.str();
        const std::size_t upto = std::min<std::size_t>(e.byte, s.size());
        const long line = 1 + std::count(s.begin(), s.begin() + static_cast<long>(upto), '\n');
        throw ExperimentError(path + ": line " + std::to_string(line) + ": not JSON: " + e.what());
    }
    return parse(doc, path);
}

ExperimentSpec ExperimentSpec::parse(const nlohmann::ordered_json& doc, const std::string& origin) {
    static const core::JsonSchema schema(embedded::kExperimentSchema);
    const std::vector<std::string> errors = schema.validate(nlohmann::json::parse(doc.dump()));
    if (!errors.empty()) {
        std::string message = origin + ": does not match the experiment schema";
        for (const std::string& e : errors) {
            message += "\n  " + e;
        }
        throw ExperimentError(message);
    }
    ExperimentSpec spec;
    spec.document = doc;
    spec.name = doc["name"].get<std::string>();
    spec.title = doc["title"].get<std::string>();
    spec.description = doc.value("description", "");
    spec.kind = kindFromName(doc["kind"].get<std::string>());
    spec.seed = doc.value("seed", 1U);
    const nlohmann::ordered_json& b = doc["budget"];
    spec.budget.wall_clock = b["mode"] == "wall_clock";
    spec.budget.nodes_per_ms = b.value("nodes_per_ms", spec.budget.nodes_per_ms);
    spec.budget.thesis_fps = b.value("thesis_fps", spec.budget.thesis_fps);
    spec.budget.tick_hz = b.value("tick_hz", spec.budget.tick_hz);
    spec.full = samples(doc["samples"]["full"]);
    spec.quick = samples(doc["samples"]["quick"]);
    if (doc.contains("chart")) {
        spec.chart = doc["chart"];
    }
    if (doc.contains("thesis")) {
        spec.thesis = doc["thesis"];
    }
    if (doc.contains("thesis_claims")) {
        spec.thesis_claims = doc["thesis_claims"];
    }

    ExperimentPoint base;
    for (const auto& [key, value] : doc["base"].items()) {
        try {
            applyParameter(base, key, nlohmann::json::parse(value.dump()));
        } catch (const std::invalid_argument& e) {
            throw ExperimentError(origin + ": field 'base." + key + "': " + e.what());
        }
    }
    for (std::size_t i = 0; i < doc["sweep"].size(); ++i) {
        const nlohmann::ordered_json& axis = doc["sweep"][i];
        SweepAxis a;
        a.param = axis["param"].get<std::string>();
        for (const SweepAxis& other : spec.sweep) {
            if (other.param == a.param) {
                throw ExperimentError(origin + ": field 'sweep[" + std::to_string(i) +
                                      "].param': '" + a.param + "' is swept twice");
            }
        }
        for (std::size_t j = 0; j < axis["values"].size(); ++j) {
            const nlohmann::json v = nlohmann::json::parse(axis["values"][j].dump());
            ExperimentPoint probe = base;
            try {
                applyParameter(probe, a.param, v);
            } catch (const std::invalid_argument& e) {
                throw ExperimentError(origin + ": field 'sweep[" + std::to_string(i) + "].values[" +
                                      std::to_string(j) + "]' (parameter '" + a.param +
                                      "'): " + e.what());
            }
            a.values.push_back(v);
        }
        spec.sweep.push_back(std::move(a));
    }
    // The cartesian product, first axis outermost.
    std::vector<std::size_t> index(spec.sweep.size(), 0);
    while (true) {
        ExperimentPoint p = base;
        for (std::size_t k = 0; k < spec.sweep.size(); ++k) {
            const nlohmann::json& v = spec.sweep[k].values[index[k]];
            applyParameter(p, spec.sweep[k].param, v);
            p.swept[spec.sweep[k].param] = nlohmann::ordered_json::parse(v.dump());
        }
        spec.points.push_back(std::move(p));
        std::size_t k = spec.sweep.size();
        while (k > 0) {
            --k;
            if (++index[k] < spec.sweep[k].values.size()) {
                break;
            }
            index[k] = 0;
            if (k == 0) {
                k = spec.sweep.size() + 1;  // done
                break;
            }
        }
        if (k == spec.sweep.size() + 1) {
            break;
        }
    }
    if (spec.points.size() > 10000) {
        throw ExperimentError(origin + ": field 'sweep': more than 10000 points");
    }
    for (std::size_t i = 0; i < spec.points.size(); ++i) {
        if (spec.points[i].scene.empty()) {
            throw ExperimentError(origin + ": field 'base.scene': missing (no scene for point " +
                                  std::to_string(i) + ")");
        }
    }
    return spec;
}

}  // namespace feint::lab
