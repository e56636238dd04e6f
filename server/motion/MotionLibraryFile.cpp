#include "motion/MotionLibraryFile.h"

#include "core/JsonSchema.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace feint::embedded {
extern const char* const kMotionLibrarySchema;
}

namespace feint::motion {
namespace {

const core::JsonSchema& schema() {
    static const core::JsonSchema s(embedded::kMotionLibrarySchema);
    return s;
}

double rounded(double v) {
    return std::round(v * 1e6) / 1e6;
}

Pose poseFromArray(const nlohmann::json& a) {
    Pose pose;
    pose.root = {a[0].get<float>(), a[1].get<float>(), a[2].get<float>()};
    for (std::size_t p = 0; p < kBodyPartCount; ++p) {
        const std::size_t o = 3 + 4 * p;
        pose.rotations[p] = glm::quat(a[o].get<float>(), a[o + 1].get<float>(),
                                      a[o + 2].get<float>(), a[o + 3].get<float>());
    }
    return pose;
}

nlohmann::json poseToArray(const Pose& pose) {
    nlohmann::json a = nlohmann::json::array();
    for (int i = 0; i < 3; ++i) {
        a.push_back(rounded(pose.root[i]));
    }
    for (const glm::quat& q : pose.rotations) {
        const glm::quat n = glm::normalize(q);
        a.push_back(rounded(n.w));
        a.push_back(rounded(n.x));
        a.push_back(rounded(n.y));
        a.push_back(rounded(n.z));
    }
    return a;
}

// " (clip <id> (<name>))" for a schema error under /clips/<i>, so that the message names the
// clip as the thesis numbers it; empty otherwise.
std::string clipOfPointer(const nlohmann::json& document, const std::string& error) {
    const std::string prefix = "/clips/";
    if (error.compare(0, prefix.size(), prefix) != 0) {
        return "";
    }
    std::size_t i = 0;
    std::size_t pos = prefix.size();
    bool digits = false;
    while (pos < error.size() && error[pos] >= '0' && error[pos] <= '9') {
        i = i * 10 + static_cast<std::size_t>(error[pos] - '0');
        ++pos;
        digits = true;
    }
    const nlohmann::json* clips =
        document.is_object() && document.contains("clips") ? &document["clips"] : nullptr;
    if (!digits || clips == nullptr || !clips->is_array() || i >= clips->size()) {
        return "";
    }
    const nlohmann::json& c = (*clips)[i];
    if (!c.is_object()) {
        return "";
    }
    const std::string id = c.contains("id") && c["id"].is_number_integer()
                               ? std::to_string(c["id"].get<long long>())
                               : "?";
    const std::string name =
        c.contains("name") && c["name"].is_string() ? c["name"].get<std::string>() : "?";
    return " (clip " + id + " (" + name + "))";
}

}  // namespace

MotionLibrary parseMotionLibrary(const nlohmann::json& document, const std::string& origin) {
    const std::vector<std::string> errors = schema().validate(document);
    if (!errors.empty()) {
        std::string message = origin + ": does not match the motion library schema";
        for (const std::string& e : errors) {
            message += "\n  " + e + clipOfPointer(document, e);
        }
        throw MotionLibraryError(message);
    }
    std::vector<Clip> clips;
    for (const nlohmann::json& c : document["clips"]) {
        Clip clip;
        clip.id = c["id"].get<int>();
        clip.name = c["name"].get<std::string>();
        clip.next = c["next"].get<std::vector<int>>();
        clip.preference = c["preference"].get<float>();
        clip.inverse_of = c.value("inverse_of", 0);
        clip.goes_on = c.value("goes_on", 0);
        clip.knockout = c.value("knockout", false);
        const std::size_t declared = c["frames"].get<std::size_t>();
        if (c.contains("poses")) {
            const nlohmann::json& poses = c["poses"];
            if (poses.size() != declared) {
                throw MotionLibraryError(origin + ": clip " + std::to_string(clip.id) + " (" +
                                         clip.name + "), field 'frames': declares " +
                                         std::to_string(declared) + " frames but 'poses' holds " +
                                         std::to_string(poses.size()));
            }
            for (const nlohmann::json& p : poses) {
                clip.frames.push_back(poseFromArray(p));
            }
        } else {
            // An inverse clip: the library fills its frames; keep the count to check against.
            clip.frames.resize(declared);
        }
        clips.push_back(std::move(clip));
    }
    try {
        return MotionLibrary(document["fps"].get<float>(), document["blend_frames"].get<int>(),
                             std::move(clips));
    } catch (const MotionLibraryError& e) {
        throw MotionLibraryError(origin + ": " + e.what());
    }
}

MotionLibrary loadMotionLibrary(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw MotionLibraryError(path + ": cannot be read");
    }
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json document;
    try {
        document = nlohmann::json::parse(text.str());
    } catch (const nlohmann::json::exception& e) {
        // parse_error, or out_of_range for a number beyond a double (e.g. 1e400).
        throw MotionLibraryError(path + ": not valid JSON: " + e.what());
    }
    return parseMotionLibrary(document, path);
}

nlohmann::json motionLibraryToJson(const MotionLibrary& library, const std::string& source) {
    nlohmann::json clips = nlohmann::json::array();
    for (const Clip& clip : library.clips()) {
        nlohmann::json c = {{"id", clip.id},
                            {"name", clip.name},
                            {"frames", clip.frameCount()},
                            {"next", clip.next},
                            {"preference", rounded(clip.preference)}};
        if (clip.goes_on != 0) {
            c["goes_on"] = clip.goes_on;
        }
        if (clip.knockout) {
            c["knockout"] = true;
        }
        if (clip.inverse_of != 0) {
            c["inverse_of"] = clip.inverse_of;
        } else {
            nlohmann::json poses = nlohmann::json::array();
            for (const Pose& pose : clip.frames) {
                poses.push_back(poseToArray(pose));
            }
            c["poses"] = std::move(poses);
        }
        clips.push_back(std::move(c));
    }
    return {{"format", "feint-motion-library"},
            {"version", 1},
            {"fps", library.fps()},
            {"blend_frames", library.blendFrames()},
            {"skeleton", "standard"},
            {"source", source},
            {"clips", std::move(clips)}};
}

void saveMotionLibrary(const MotionLibrary& library, const std::string& source,
                       const std::string& path) {
    std::ofstream out(path);
    if (!out) {
        throw MotionLibraryError(path + ": cannot be written");
    }
    // One clip per line keeps diffs of the committed library readable.
    const nlohmann::json doc = motionLibraryToJson(library, source);
    out << "{\n";
    bool first = true;
    for (auto it = doc.begin(); it != doc.end(); ++it) {
        if (it.key() == "clips") {
            continue;
        }
        out << (first ? "" : ",\n") << "  " << nlohmann::json(it.key()).dump() << ": "
            << it.value().dump();
        first = false;
    }
    out << ",\n  \"clips\": [\n";
    const nlohmann::json& clips = doc["clips"];
    for (std::size_t i = 0; i < clips.size(); ++i) {
        out << "    " << clips[i].dump() << (i + 1 < clips.size() ? ",\n" : "\n");
    }
    out << "  ]\n}\n";
}

}  // namespace feint::motion
