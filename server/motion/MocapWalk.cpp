#include "motion/MocapWalk.h"

#include "motion/ClipAnalysis.h"
#include "motion/PlacedPose.h"
#include "motion/PoseDistance.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace feint::motion {
namespace {

constexpr std::array<BodyPart, 2> kFeet{BodyPart::FootLeft, BodyPart::FootRight};

[[noreturn]] void failTake(const MocapTake& take, const std::string& why) {
    throw MotionLibraryError("take '" + take.name + "': " + why);
}

/// Ground speed of a point over the frames, by central differences (metres a second).
std::vector<float> groundSpeeds(const std::vector<glm::vec3>& points, float fps) {
    std::vector<float> out(points.size(), 0.0f);
    const int count = static_cast<int>(points.size());
    for (int f = 0; f < count; ++f) {
        const int a = std::max(0, f - 1);
        const int b = std::min(count - 1, f + 1);
        if (b == a) {
            continue;
        }
        const glm::vec3 d =
            points[static_cast<std::size_t>(b)] - points[static_cast<std::size_t>(a)];
        out[static_cast<std::size_t>(f)] = std::hypot(d.x, d.z) * fps / static_cast<float>(b - a);
    }
    return out;
}

/// The take's frames lowered so that its feet rest on the floor, with its feet's planted
/// stretches and the frames at which the figure stands.
struct TakeContacts {
    std::vector<Pose> frames;
    float floor_shift_m = 0.0f;
    std::vector<Stance> stances;  ///< planted stretches (drift unset), by first frame
    std::vector<bool> standing;
};

float median(std::vector<float> v) {
    if (v.empty()) {
        return 0.0f;
    }
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

TakeContacts contactsOf(const MocapTake& take, const MocapWalkSettings& settings) {
    TakeContacts out;
    out.frames = take.frames;
    Clip whole;
    whole.frames = take.frames;
    const std::vector<PartBoxes> boxes = clipBoxes(whole, Skeleton::standard());
    const int count = static_cast<int>(boxes.size());
    // Each foot's height at rest: the median of its sole's height over the frames it moves
    // slowly (a capture's soles sit a few centimetres apart, and a tilted foot dips a corner).
    std::array<std::vector<float>, 2> height;
    std::array<std::vector<float>, 2> speed;
    std::array<float, 2> rest{};
    for (std::size_t k = 0; k < kFeet.size(); ++k) {
        std::vector<glm::vec3> centres;
        for (const PartBoxes& b : boxes) {
            centres.push_back(b[index(kFeet[k])].center());
            height[k].push_back(b[index(kFeet[k])].min.y);
        }
        speed[k] = groundSpeeds(centres, settings.fps);
        std::vector<float> slow;
        for (int f = 0; f < count; ++f) {
            if (speed[k][static_cast<std::size_t>(f)] <= settings.contact_speed_mps) {
                slow.push_back(height[k][static_cast<std::size_t>(f)]);
            }
        }
        rest[k] = median(slow);
    }
    out.floor_shift_m = std::min(rest[0], rest[1]);
    for (Pose& p : out.frames) {
        p.root.y -= out.floor_shift_m;
    }
    std::array<std::vector<bool>, 2> planted;
    for (std::size_t k = 0; k < kFeet.size(); ++k) {
        planted[k].resize(boxes.size());
        for (int f = 0; f < count; ++f) {
            const auto i = static_cast<std::size_t>(f);
            planted[k][i] = height[k][i] <= rest[k] + settings.contact_m &&
                            speed[k][i] <= settings.contact_speed_mps;
        }
        for (int f = 0; f < count;) {
            if (!planted[k][static_cast<std::size_t>(f)]) {
                ++f;
                continue;
            }
            int last = f;
            while (last + 1 < count && planted[k][static_cast<std::size_t>(last + 1)]) {
                ++last;
            }
            if (last - f + 1 >= settings.min_stance_frames) {
                out.stances.push_back({kFeet[k], f, last, 0.0f});
            }
            f = last + 1;
        }
    }
    std::sort(out.stances.begin(), out.stances.end(),
              [](const Stance& a, const Stance& b) { return a.first < b.first; });
    std::vector<glm::vec3> roots;
    std::vector<float> root_heights;
    for (const Pose& p : out.frames) {
        roots.push_back(p.root);
        root_heights.push_back(p.root.y);
    }
    const std::vector<float> root_speed = groundSpeeds(roots, settings.fps);
    // Standing upright: a crouch with both feet down is not standing.
    const float upright_m = settings.upright_share * median(root_heights);
    out.standing.resize(boxes.size());
    for (int f = 0; f < count; ++f) {
        const auto i = static_cast<std::size_t>(f);
        out.standing[i] = planted[0][i] && planted[1][i] &&
                          root_speed[i] <= settings.stand_speed_mps &&
                          out.frames[i].root.y >= upright_m;
    }
    return out;
}

/// Standing frames closed into a loop: the root's drift over the frames its successor starts
/// after (position and heading) taken out evenly, so that the clip plays on in place.
std::vector<Pose> closedStand(std::vector<Pose> frames, int advance) {
    const Placement g0 = groundOf(frames.front());
    const Placement g1 = groundOf(frames[static_cast<std::size_t>(advance)]);
    const glm::vec2 drift = g1.position - g0.position;
    const float turn = wrapAngle(g1.yaw - g0.yaw);
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const float w = std::min(1.0f, static_cast<float>(f) / static_cast<float>(advance));
        frames[f].root.x -= drift.x * w;
        frames[f].root.z -= drift.y * w;
        frames[f].rotations[0] = yawRotation(-turn * w) * frames[f].rotations[0];
    }
    return frames;
}

std::vector<Pose> cutFrames(const std::vector<Pose>& frames, int first, int end) {
    return rebasedFrames(std::vector<Pose>(frames.begin() + first, frames.begin() + end));
}

}  // namespace

const char* mocapCutKindName(MocapCutKind kind) {
    switch (kind) {
        case MocapCutKind::Stand:
            return "stand";
        case MocapCutKind::Start:
            return "start";
        case MocapCutKind::Step:
            return "step";
        case MocapCutKind::Stop:
            return "stop";
    }
    return "?";
}

MocapWalk buildMocapWalk(const std::vector<MocapTake>& takes, const MocapWalkSettings& settings) {
    if (takes.empty()) {
        throw MotionLibraryError("a walking library needs at least one take");
    }
    const int n = settings.blend_frames;
    const int stand_length = settings.stand_frames + n;
    std::vector<Clip> clips;
    std::vector<MocapCut> cuts;
    std::vector<int> shifts;
    const auto add = [&](int take, MocapCutKind kind, int first, int end, BodyPart stance,
                         std::vector<Pose> frames, std::string name, float preference) {
        Clip c;
        c.id = static_cast<int>(clips.size()) + 1;
        c.name = std::move(name);
        c.preference = preference;
        c.frames = std::move(frames);
        clips.push_back(std::move(c));
        cuts.push_back({static_cast<int>(clips.size()), take, kind, first, end, stance});
        return static_cast<int>(clips.size());
    };
    for (int t = 0; t < static_cast<int>(takes.size()); ++t) {
        const MocapTake& take = takes[static_cast<std::size_t>(t)];
        const TakeContacts contacts = contactsOf(take, settings);
        const int count = static_cast<int>(contacts.frames.size());
        shifts.push_back(static_cast<int>(std::lround(contacts.floor_shift_m * 100.0f)));
        // The stretches of frames the figure stands still; the walk lies between the first and
        // the last that are long enough for a standing clip.
        std::vector<std::pair<int, int>> stands;
        for (int f = 0; f < count;) {
            if (!contacts.standing[static_cast<std::size_t>(f)]) {
                ++f;
                continue;
            }
            int end = f;
            while (end < count && contacts.standing[static_cast<std::size_t>(end)]) {
                ++end;
            }
            if (end - f >= stand_length) {
                stands.emplace_back(f, end);
            }
            f = end;
        }
        if (stands.size() < 2) {
            failTake(take, "stands still long enough for a standing clip (" +
                               std::to_string(stand_length) + " frames) " +
                               std::to_string(stands.size()) +
                               " time(s); a walking take needs a stand before and after its walk");
        }
        const int a0 = stands.front().second - stand_length;
        const int start_first = a0 + settings.stand_frames;
        const int settle = stands.back().first;
        // Heel strikes: where a stance begins while the figure walks, the feet by turns and a
        // step's length apart at least (a foot put down again, or both at once, is no step).
        std::vector<Stance> strikes;
        for (const Stance& st : contacts.stances) {
            if (st.first <= start_first || st.first >= settle) {
                continue;
            }
            if (!strikes.empty() && (st.foot == strikes.back().foot ||
                                     st.first - strikes.back().first < settings.min_step_frames)) {
                continue;
            }
            strikes.push_back(st);
        }
        if (strikes.size() < 2) {
            failTake(take, "holds " + std::to_string(strikes.size()) +
                               " heel strikes between its stands; a walk needs 2 or more");
        }
        const std::string tag = " (" + take.name + ")";
        // Forward: stand, start, the steps, stop, stand; each goes on into the next.
        std::vector<int> walk;
        const int stand_before = add(
            t, MocapCutKind::Stand, a0, a0 + stand_length, BodyPart::FootLeft,
            closedStand(cutFrames(contacts.frames, a0, a0 + stand_length), settings.stand_frames),
            t == 0 ? std::string("Stand") : "Stand" + tag, 0.8f);
        walk.push_back(add(t, MocapCutKind::Start, start_first, strikes[0].first + n,
                           strikes[0].foot,
                           cutFrames(contacts.frames, start_first, strikes[0].first + n),
                           "Stand to Walk" + tag, 1.0f));
        for (std::size_t k = 0; k + 1 < strikes.size(); ++k) {
            const int first = strikes[k].first;
            const int end = strikes[k + 1].first + n;
            const bool left = strikes[k].foot == BodyPart::FootLeft;
            walk.push_back(add(t, MocapCutKind::Step, first, end, strikes[k].foot,
                               cutFrames(contacts.frames, first, end),
                               std::string("Walk ") + (left ? "L" : "R") + " (" + take.name + " #" +
                                   std::to_string(k + 1) + ")",
                               1.0f));
        }
        const int stop_first = strikes.back().first;
        walk.push_back(add(t, MocapCutKind::Stop, stop_first, settle + n, strikes.back().foot,
                           cutFrames(contacts.frames, stop_first, settle + n), "Walk to Stop" + tag,
                           1.0f));
        const int stand_after =
            add(t, MocapCutKind::Stand, settle, settle + stand_length, BodyPart::FootLeft,
                closedStand(cutFrames(contacts.frames, settle, settle + stand_length),
                            settings.stand_frames),
                "Stand" + tag + " after", 0.8f);
        // Backward: each clip of the walk played backwards goes on into the one cut before it,
        // so a figure that stopped where the take ends walks back to where it starts (the
        // capture's final pose is its own: no other clip begins near it).
        std::vector<int> back;
        for (auto it = walk.rbegin(); it != walk.rend(); ++it) {
            const MocapCut source = cuts[static_cast<std::size_t>(*it - 1)];
            const int id = add(t, source.kind, source.first, source.end, source.stance, {},
                               "Inverse of " + clips[static_cast<std::size_t>(*it - 1)].name, 0.8f);
            clips.back().inverse_of = *it;
            cuts.back().inverse = true;
            back.push_back(id);
        }
        const auto link = [&](int from, int to) {
            clips[static_cast<std::size_t>(from - 1)].next.push_back(to);
        };
        link(stand_before, stand_before);
        link(stand_before, walk.front());
        for (std::size_t k = 0; k + 1 < walk.size(); ++k) {
            link(walk[k], walk[k + 1]);
            link(back[k], back[k + 1]);
        }
        link(walk.back(), stand_after);
        link(stand_after, stand_after);
        link(stand_after, back.front());
        link(back.back(), stand_before);
    }
    const MotionLibrary chained(settings.fps, n, clips);
    std::vector<ClipJoints> joints;
    for (const Clip& c : chained.clips()) {
        joints.push_back(clipJoints(c, chained.skeleton()));
    }
    std::vector<MocapLink> links;
    for (const Clip& a : chained.clips()) {
        const int x = chained.advanceFrames(a.id);
        for (const Clip& b : chained.clips()) {
            std::vector<int>& next = clips[static_cast<std::size_t>(a.id - 1)].next;
            if (std::find(next.begin(), next.end(), b.id) != next.end()) {
                continue;
            }
            const WindowGap gap = windowGap(a, joints[static_cast<std::size_t>(a.id - 1)], x, b,
                                            joints[static_cast<std::size_t>(b.id - 1)], 0, n);
            if (gap.joint_m <= settings.max_joint_gap_m) {
                next.push_back(b.id);
                links.push_back({a.id, b.id, gap.joint_m});
            }
        }
    }
    return {MotionLibrary(settings.fps, n, std::move(clips)), std::move(cuts), std::move(links),
            std::move(shifts)};
}

}  // namespace feint::motion
