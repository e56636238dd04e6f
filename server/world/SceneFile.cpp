// Scene::load and Scene::parse: the scene file format (scenarios/scenes/scene.schema.json) and
// its semantic checks. Every error names the file, the entry (object, spawn, ...) and the field.
#include "world/Scene.h"

#include "core/JsonSchema.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace feint::embedded {
extern const char* const kSceneSchema;
}

namespace feint::world {
namespace {

constexpr double kMaxCoordinate_m = 10000.0;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

const core::JsonSchema& schema() {
    static const core::JsonSchema s(embedded::kSceneSchema);
    return s;
}

// The singular noun of a top-level list, for messages.
std::string entryNoun(const std::string& list) {
    static const std::map<std::string, std::string> nouns = {
        {"objects", "object"}, {"spawns", "spawn"},   {"goals", "goal"},
        {"routes", "route"},   {"cameras", "camera"}, {"bounds", "bounds"}};
    const auto it = nouns.find(list);
    return it == nouns.end() ? list : it->second;
}

// "object 'table' (/objects/3), field 'boxes/0/min'" for a schema error's JSON pointer.
std::string describePointer(const nlohmann::json& doc, const std::string& pointer) {
    std::vector<std::string> steps;
    std::stringstream in(pointer);
    std::string step;
    while (std::getline(in, step, '/')) {
        if (!step.empty()) {
            steps.push_back(step);
        }
    }
    if (steps.empty()) {
        return "the document";
    }
    const std::string& list = steps[0];
    if (steps.size() >= 2 && doc.is_object() && doc.contains(list) && doc[list].is_array()) {
        std::string where = entryNoun(list);
        std::size_t index = 0;
        bool numeric =
            !steps[1].empty() && steps[1].find_first_not_of("0123456789") == std::string::npos;
        if (numeric) {
            index = std::stoul(steps[1]);
        }
        if (numeric && index < doc[list].size()) {
            const nlohmann::json& entry = doc[list][index];
            if (entry.is_object() && entry.contains("name") && entry["name"].is_string()) {
                where += " '" + entry["name"].get<std::string>() + "'";
            }
        }
        where += " (/" + list + "/" + steps[1] + ")";
        std::string field;
        for (std::size_t i = 2; i < steps.size(); ++i) {
            field += (field.empty() ? "" : "/") + steps[i];
        }
        return where + (field.empty() ? "" : ", field '" + field + "'");
    }
    std::string field;
    for (const std::string& s : steps) {
        field += (field.empty() ? "" : "/") + s;
    }
    return "field '" + field + "'";
}

// Semantic checks with the context needed for messages.
class Reader {
  public:
    Reader(const std::string& origin, const nlohmann::json& doc) : m_origin(origin), m_doc(doc) {}

    [[noreturn]] void fail(const std::string& entry, const std::string& field,
                           const std::string& what) const {
        std::string message = m_origin + ": ";
        if (!entry.empty()) {
            message += entry + ", ";
        }
        message += "field '" + field + "': " + what;
        throw SceneError(message);
    }

    double number(const nlohmann::json& v, const std::string& entry, const std::string& field,
                  double limit = kMaxCoordinate_m) const {
        const double x = v.get<double>();
        if (!std::isfinite(x)) {
            fail(entry, field, "is not a finite number");
        }
        if (std::fabs(x) > limit) {
            std::ostringstream s;
            s << x << " is out of range (at most " << limit << " in magnitude)";
            fail(entry, field, s.str());
        }
        return x;
    }

    glm::vec2 vec2(const nlohmann::json& v, const std::string& entry,
                   const std::string& field) const {
        return {static_cast<float>(number(v[0], entry, field + "[0]")),
                static_cast<float>(number(v[1], entry, field + "[1]"))};
    }

    glm::vec3 vec3(const nlohmann::json& v, const std::string& entry,
                   const std::string& field) const {
        return {static_cast<float>(number(v[0], entry, field + "[0]")),
                static_cast<float>(number(v[1], entry, field + "[1]")),
                static_cast<float>(number(v[2], entry, field + "[2]"))};
    }

    // Names must be unique within a list; returns "noun 'name' (/list/i)".
    std::vector<std::string> uniqueNames(const std::string& list) const {
        std::vector<std::string> entries;
        if (!m_doc.contains(list)) {
            return entries;
        }
        std::map<std::string, std::size_t> seen;
        const nlohmann::json& items = m_doc[list];
        for (std::size_t i = 0; i < items.size(); ++i) {
            const std::string name = items[i]["name"].get<std::string>();
            const std::string entry =
                entryNoun(list) + " '" + name + "' (/" + list + "/" + std::to_string(i) + ")";
            const auto [it, inserted] = seen.emplace(name, i);
            if (!inserted) {
                fail(entry, "name",
                     "duplicate name (also /" + list + "/" + std::to_string(it->second) + ")");
            }
            entries.push_back(entry);
        }
        return entries;
    }

  private:
    const std::string& m_origin;
    const nlohmann::json& m_doc;
};

}  // namespace

Scene Scene::parse(const nlohmann::json& doc, const std::string& origin) {
    const std::vector<std::string> errors = schema().validate(doc);
    if (!errors.empty()) {
        std::string message = origin + ": does not match the scene schema";
        // valijson also reports every enclosing object as "Failed to validate ..."; those
        // lines add nothing to the innermost ones.
        std::vector<std::string> shown;
        for (const std::string& e : errors) {
            if (e.find(": Failed to validate") == std::string::npos) {
                shown.push_back(e);
            }
        }
        for (const std::string& e : shown.empty() ? errors : shown) {
            const std::size_t colon = e.find(": ");
            const std::string pointer = e.substr(0, colon);
            message += "\n  " + describePointer(doc, pointer) + ": " +
                       (colon == std::string::npos ? e : e.substr(colon + 2));
        }
        throw SceneError(message);
    }
    const Reader r(origin, doc);
    Scene scene;
    scene.m_name = doc["name"].get<std::string>();
    scene.m_description = doc.value("description", std::string());

    scene.m_bounds.min = r.vec2(doc["bounds"]["min"], "bounds", "min");
    scene.m_bounds.max = r.vec2(doc["bounds"]["max"], "bounds", "max");
    for (int a = 0; a < 2; ++a) {
        if (!(scene.m_bounds.max[a] > scene.m_bounds.min[a])) {
            r.fail("bounds", "max[" + std::to_string(a) + "]",
                   "must be greater than min[" + std::to_string(a) + "]");
        }
    }
    if (doc.contains("forward")) {
        const glm::vec2 f = r.vec2(doc["forward"], "", "forward");
        const float len = std::hypot(f.x, f.y);
        if (!(len > 1e-6f)) {
            r.fail("", "forward", "must not be the zero vector");
        }
        scene.m_forward = f / len;
    }

    const std::vector<std::string> objects = r.uniqueNames("objects");
    std::vector<motion::Aabb> static_boxes;
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const nlohmann::json& o = doc["objects"][i];
        const std::string& entry = objects[i];
        const std::string name = o["name"].get<std::string>();
        const std::string kind = o["kind"].get<std::string>();
        if (kind != "static" && kind != "rotating" && kind != "sliding") {
            r.fail(entry, "kind",
                   "unknown object kind '" + kind + "' (expected static, rotating or sliding)");
        }
        const std::map<std::string, std::string> only_for = {
            {"pivot", "rotating"},   {"rate_deg_per_s", "rotating"}, {"phase_deg", "rotating"},
            {"chunk_m", "rotating"}, {"offset", "sliding"},          {"period_s", "sliding"},
            {"phase_s", "sliding"}};
        for (const auto& [field, owner] : only_for) {
            if (o.contains(field) && kind != owner) {
                r.fail(entry, field,
                       "only " + owner + " objects have it (this one is " + kind + ")");
            }
        }
        std::vector<std::string> parts;
        std::vector<motion::Aabb> boxes;
        std::map<std::string, std::size_t> seen_parts;
        for (std::size_t b = 0; b < o["boxes"].size(); ++b) {
            const nlohmann::json& jb = o["boxes"][b];
            const std::string field = "boxes[" + std::to_string(b) + "]";
            const std::string part = jb["part"].get<std::string>();
            const auto [it, inserted] = seen_parts.emplace(part, b);
            if (!inserted) {
                r.fail(entry, field + ".part",
                       "duplicate part name '" + part + "' (also boxes[" +
                           std::to_string(it->second) + "])");
            }
            motion::Aabb box{r.vec3(jb["min"], entry, field + ".min"),
                             r.vec3(jb["max"], entry, field + ".max")};
            for (int a = 0; a < 3; ++a) {
                if (!(box.max[a] > box.min[a])) {
                    r.fail(entry, field + ".max[" + std::to_string(a) + "]",
                           "negative or zero extent: must be greater than min[" +
                               std::to_string(a) + "]");
                }
            }
            parts.push_back(part);
            boxes.push_back(box);
        }
        if (kind == "static") {
            for (std::size_t b = 0; b < boxes.size(); ++b) {
                scene.m_static.push_back({name, parts[b], boxes[b]});
                static_boxes.push_back(boxes[b]);
            }
        } else if (kind == "rotating") {
            for (const char* required : {"pivot", "rate_deg_per_s"}) {
                if (!o.contains(required)) {
                    r.fail(entry, required, "is required for a rotating object");
                }
            }
            const glm::vec2 pivot = r.vec2(o["pivot"], entry, "pivot");
            const double rate = r.number(o["rate_deg_per_s"], entry, "rate_deg_per_s", 3600.0);
            const double phase = o.contains("phase_deg")
                                     ? r.number(o["phase_deg"], entry, "phase_deg", 3600.0)
                                     : 0.0;
            const double chunk =
                o.contains("chunk_m") ? r.number(o["chunk_m"], entry, "chunk_m", 100.0) : 0.25;
            if (!(chunk >= 0.01)) {
                r.fail(entry, "chunk_m", "must be at least 0.01 m");
            }
            scene.m_moving.push_back(MovingObject::rotating(name, parts, boxes, pivot,
                                                            rate * kDegToRad, phase * kDegToRad,
                                                            static_cast<float>(chunk)));
        } else {
            for (const char* required : {"offset", "period_s"}) {
                if (!o.contains(required)) {
                    r.fail(entry, required, "is required for a sliding object");
                }
            }
            const glm::vec3 offset = r.vec3(o["offset"], entry, "offset");
            const double period = r.number(o["period_s"], entry, "period_s", 3600.0);
            if (!(period > 0.0)) {
                r.fail(entry, "period_s", "must be positive");
            }
            const double phase =
                o.contains("phase_s") ? r.number(o["phase_s"], entry, "phase_s", 3600.0) : 0.0;
            scene.m_moving.push_back(
                MovingObject::sliding(name, parts, boxes, offset, period, phase));
        }
    }

    const std::vector<std::string> spawns = r.uniqueNames("spawns");
    for (std::size_t i = 0; i < spawns.size(); ++i) {
        const nlohmann::json& s = doc["spawns"][i];
        SpawnPoint spawn;
        spawn.name = s["name"].get<std::string>();
        spawn.placement.position = r.vec2(s["position"], spawns[i], "position");
        if (s.contains("yaw_deg")) {
            spawn.placement.yaw = motion::wrapAngle(static_cast<float>(
                r.number(s["yaw_deg"], spawns[i], "yaw_deg", 3600.0) * kDegToRad));
        }
        scene.m_spawns.push_back(spawn);
    }

    const std::vector<std::string> goals = r.uniqueNames("goals");
    for (std::size_t i = 0; i < goals.size(); ++i) {
        const nlohmann::json& g = doc["goals"][i];
        Goal goal;
        goal.name = g["name"].get<std::string>();
        goal.position = r.vec2(g["position"], goals[i], "position");
        goal.radius_m = static_cast<float>(r.number(g["radius_m"], goals[i], "radius_m"));
        if (!(goal.radius_m > 0.0f)) {
            r.fail(goals[i], "radius_m", "must be positive");
        }
        scene.m_goals.push_back(goal);
    }

    const std::vector<std::string> routes = r.uniqueNames("routes");
    for (std::size_t i = 0; i < routes.size(); ++i) {
        const nlohmann::json& jr = doc["routes"][i];
        Route route;
        route.name = jr["name"].get<std::string>();
        if (jr.contains("waypoints")) {
            for (std::size_t w = 0; w < jr["waypoints"].size(); ++w) {
                route.waypoints.push_back(
                    r.vec2(jr["waypoints"][w], routes[i], "waypoints[" + std::to_string(w) + "]"));
            }
        }
        if (jr.contains("commands")) {
            for (std::size_t c = 0; c < jr["commands"].size(); ++c) {
                const std::string field = "commands[" + std::to_string(c) + "]";
                const nlohmann::json& jc = jr["commands"][c];
                TimedCommand tc;
                tc.t_s = r.number(jc["t_s"], routes[i], field + ".t_s", 1e6);
                if (tc.t_s < 0.0 ||
                    (!route.commands.empty() && tc.t_s < route.commands.back().t_s)) {
                    r.fail(routes[i], field + ".t_s",
                           "times must be non-negative and in increasing order");
                }
                // The schema admits only the four names.
                tc.command = *commandFromName(jc["command"].get<std::string>());
                route.commands.push_back(tc);
            }
        }
        if (route.waypoints.empty() && route.commands.empty()) {
            r.fail(routes[i], "waypoints", "a route needs waypoints or commands");
        }
        scene.m_routes.push_back(std::move(route));
    }

    const std::vector<std::string> cameras = r.uniqueNames("cameras");
    for (std::size_t i = 0; i < cameras.size(); ++i) {
        const nlohmann::json& jc = doc["cameras"][i];
        CameraSpot cam;
        cam.name = jc["name"].get<std::string>();
        cam.position = r.vec3(jc["position"], cameras[i], "position");
        cam.look_at = r.vec3(jc["look_at"], cameras[i], "look_at");
        if (cam.position == cam.look_at) {
            r.fail(cameras[i], "look_at", "must differ from position");
        }
        scene.m_cameras.push_back(cam);
    }

    scene.m_grid = BoxGrid(static_boxes);
    return scene;
}

Scene Scene::load(const std::string& path) {
    return parse(readDocument(path), path);
}

nlohmann::json Scene::readDocument(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw SceneError(path + ": cannot be read");
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw SceneError(path + ": not valid JSON: " + e.what());
    } catch (const nlohmann::json::exception& e) {
        // A number too large for a double: find its line for the message.
        std::string message = path + ": not valid JSON: " + e.what();
        const std::string what = e.what();
        const std::size_t q0 = what.find('\'');
        const std::size_t q1 = what.rfind('\'');
        if (q0 != std::string::npos && q1 > q0 + 1) {
            const std::size_t at = text.find(what.substr(q0 + 1, q1 - q0 - 1));
            if (at != std::string::npos) {
                const auto line =
                    1 +
                    std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
                message += " (line " + std::to_string(line) + ")";
            }
        }
        throw SceneError(message);
    }
    return doc;
}

}  // namespace feint::world
