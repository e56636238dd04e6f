#include "motion/MotionLog.h"

#include "motion/SegmentPlayback.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <istream>
#include <map>
#include <ostream>
#include <utility>

namespace feint::motion {
namespace {

constexpr const char* kFormat = "feint-motion-log";
constexpr int kVersion = 1;
/// How far a segment may stand from where its predecessor puts it (seconds, metres, radians):
/// the writers append exactly, so this only absorbs the decimal printing.
constexpr double kFollowTolerance = 1e-3;

[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
    throw MotionLogError(source + ":" + std::to_string(line) + ": " + what);
}

double number(const nlohmann::json& j, const char* field, const std::string& source, int line) {
    if (!j.contains(field) || !j[field].is_number()) {
        fail(source, line, std::string("'") + field + "' must be a number");
    }
    const double v = j[field].get<double>();
    if (!std::isfinite(v)) {
        fail(source, line, std::string("'") + field + "' must be finite");
    }
    return v;
}

int integer(const nlohmann::json& j, const char* field, int lo, int hi, const std::string& source,
            int line) {
    if (!j.contains(field) || !j[field].is_number_integer()) {
        fail(source, line, std::string("'") + field + "' must be an integer");
    }
    const auto v = j[field].get<std::int64_t>();
    if (v < lo || v > hi) {
        fail(source, line,
             std::string("'") + field + "' must be in " + std::to_string(lo) + ".." +
                 std::to_string(hi));
    }
    return static_cast<int>(v);
}

double wrappedDifference(double a, double b) {
    const double d = std::remainder(a - b, 2.0 * 3.14159265358979323846);
    return std::fabs(d);
}

}  // namespace

void writeMotionLog(std::ostream& out, const MotionLog& log) {
    out << nlohmann::json{{"format", kFormat},
                          {"version", kVersion},
                          {"motion_graph", motionGraphKindName(log.graph.kind)},
                          {"exit_spacing_frames", log.graph.exit_spacing_frames},
                          {"max_joint_gap_m", std::round(log.graph.max_joint_gap_m * 1e6) / 1e6},
                          {"pieces", log.pieces}}
               .dump()
        << "\n";
    for (const LoggedAvatar& a : log.avatars) {
        for (const MotionSegment& s : a.segments) {
            out << nlohmann::json{{"run", a.run},
                                  {"avatar", a.avatar},
                                  {"clip", s.clip},
                                  {"t", s.start_time_s},
                                  {"x", s.placement.position.x},
                                  {"z", s.placement.position.y},
                                  {"yaw", s.placement.yaw}}
                       .dump()
                << "\n";
        }
    }
}

MotionLog readMotionLog(std::istream& in, const std::string& source) {
    MotionLog log;
    std::map<std::pair<std::string, int>, std::size_t> index;  // (run, avatar) -> avatars[i]
    std::string text;
    int line = 0;
    bool header = false;
    while (std::getline(in, text)) {
        ++line;
        if (text.empty()) {
            continue;
        }
        const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
        if (j.is_discarded() || !j.is_object()) {
            fail(source, line, "not a JSON object");
        }
        if (!header) {
            if (j.value("format", std::string()) != kFormat) {
                fail(source, line, std::string("'format' must be \"") + kFormat + "\"");
            }
            integer(j, "version", kVersion, kVersion, source, line);
            if (!j.contains("motion_graph") || !j["motion_graph"].is_string()) {
                fail(source, line, "'motion_graph' must be \"thesis\" or \"exits\"");
            }
            try {
                log.graph.kind = parseMotionGraphKind(j["motion_graph"].get<std::string>());
            } catch (const std::invalid_argument& e) {
                fail(source, line, std::string("'motion_graph': ") + e.what());
            }
            log.graph.exit_spacing_frames = integer(j, "exit_spacing_frames", 1, 60, source, line);
            const double gap = number(j, "max_joint_gap_m", source, line);
            if (gap < 0.0 || gap > 2.0) {
                fail(source, line, "'max_joint_gap_m' must be in 0..2");
            }
            log.graph.max_joint_gap_m = static_cast<float>(gap);
            log.pieces = integer(j, "pieces", 1, 1000000, source, line);
            header = true;
            continue;
        }
        if (!j.contains("run") || !j["run"].is_string() || j["run"].get<std::string>().empty()) {
            fail(source, line, "'run' must be a non-empty string");
        }
        const std::string run = j["run"].get<std::string>();
        const int avatar = integer(j, "avatar", 0, 1 << 30, source, line);
        MotionSegment s;
        s.clip = integer(j, "clip", 1, log.pieces, source, line);
        s.start_time_s = number(j, "t", source, line);
        s.placement.position.x = static_cast<float>(number(j, "x", source, line));
        s.placement.position.y = static_cast<float>(number(j, "z", source, line));
        s.placement.yaw = static_cast<float>(number(j, "yaw", source, line));
        auto [it, added] = index.try_emplace({run, avatar}, log.avatars.size());
        if (added) {
            log.avatars.push_back({run, avatar, {}, {}});
        }
        LoggedAvatar& a = log.avatars[it->second];
        if (!a.segments.empty() && !(s.start_time_s > a.segments.back().start_time_s)) {
            fail(source, line,
                 "'t' must be later than avatar " + std::to_string(avatar) + "'s segment before");
        }
        a.segments.push_back(s);
        a.lines.push_back(line);
    }
    if (!header) {
        fail(source, std::max(line, 1), "no header line");
    }
    return log;
}

void checkMotionLog(const MotionLog& log, const MotionLibrary& pieces, const std::string& source) {
    if (static_cast<int>(pieces.clips().size()) != log.pieces) {
        fail(source, 1,
             "'pieces' is " + std::to_string(log.pieces) + " but the motion graph has " +
                 std::to_string(pieces.clips().size()));
    }
    for (const LoggedAvatar& a : log.avatars) {
        for (std::size_t i = 1; i < a.segments.size(); ++i) {
            const MotionSegment& before = a.segments[i - 1];
            const MotionSegment& s = a.segments[i];
            const int line = i < a.lines.size() ? a.lines[i] : 0;
            const std::vector<int>& next = pieces.clip(before.clip).next;
            if (std::find(next.begin(), next.end(), s.clip) == next.end()) {
                fail(source, line,
                     "'clip' " + std::to_string(s.clip) + " cannot follow clip " +
                         std::to_string(before.clip));
            }
            const MotionSegment expected = followingSegment(pieces, before, s.clip);
            if (std::fabs(expected.start_time_s - s.start_time_s) > kFollowTolerance) {
                fail(source, line,
                     "'t' must be " + std::to_string(expected.start_time_s) +
                         ", where the segment before ends");
            }
            const glm::vec2 d = expected.placement.position - s.placement.position;
            if (std::hypot(d.x, d.y) > kFollowTolerance ||
                wrappedDifference(expected.placement.yaw, s.placement.yaw) > kFollowTolerance) {
                fail(source, line, "'x', 'z' and 'yaw' must be where the segment before ends");
            }
        }
    }
}

}  // namespace feint::motion
