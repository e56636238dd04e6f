#include "motion/BvhSkeletonMap.h"

#include "core/JsonSchema.h"
#include "motion/BvhError.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace feint::embedded {
extern const char* const kBvhSkeletonMapSchema;
}

namespace feint::motion {
namespace {

const core::JsonSchema& schema() {
    static const core::JsonSchema s(embedded::kBvhSkeletonMapSchema);
    return s;
}

}  // namespace

BvhSkeletonMap parseBvhSkeletonMap(const nlohmann::json& document, const std::string& origin) {
    const std::vector<std::string> errors = schema().validate(document);
    if (!errors.empty()) {
        std::string message = "does not match the BVH map schema";
        for (const std::string& e : errors) {
            message += "\n  " + e;
        }
        throw BvhError(origin, 0, message);
    }
    BvhSkeletonMap map;
    map.name = document["name"].get<std::string>();
    map.description = document.value("description", std::string());
    map.units_to_metres = document["units_to_metres"].get<double>();
    const nlohmann::json& parts = document["parts"];
    for (BodyPart part : kAllBodyParts) {
        const std::string name(bodyPartName(part));
        const nlohmann::json& entry = parts[name];
        BvhPartMapping& mapping = map.parts[index(part)];
        mapping.joint = entry["joint"].get<std::string>();
        mapping.tip = entry.value("tip", std::string());
        if (mapping.tip == mapping.joint) {
            throw BvhError(origin, 0,
                           "part '" + name + "', field 'tip': must differ from 'joint' ('" +
                               mapping.joint + "')");
        }
    }
    return map;
}

BvhSkeletonMap loadBvhSkeletonMap(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw BvhError(path, 0, "cannot be read");
    }
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json document;
    try {
        document = nlohmann::json::parse(text.str());
    } catch (const nlohmann::json::parse_error& e) {
        throw BvhError(path, 0, std::string("not valid JSON: ") + e.what());
    }
    return parseBvhSkeletonMap(document, path);
}

}  // namespace feint::motion
