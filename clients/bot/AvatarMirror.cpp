#include "bot/AvatarMirror.h"

#include "motion/ForwardKinematics.h"
#include "motion/SegmentPlayback.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace feint::bot {

motion::MotionSegment toMotionSegment(const protocol::SegmentEvent& segment,
                                      std::int64_t message_time_ms) {
    motion::MotionSegment s;
    s.clip = segment.clip;
    s.start_time_s = static_cast<double>(message_time_ms + segment.start_offset_ms) / 1000.0;
    s.placement.position = segment.start.position_m;
    s.placement.yaw = segment.start.yaw_rad;
    return s;
}

void AvatarMirror::applyKeyframe(const protocol::Keyframe& keyframe) {
    if (keyframe.part.value_or(0) == 0) {
        m_segments.clear();
    }
    for (const protocol::AvatarSpawned& a : keyframe.avatars) {
        m_segments[a.avatar];
    }
    for (const protocol::SegmentEvent& s : keyframe.segments) {
        addSegment(s, keyframe.time_ms);
    }
}

void AvatarMirror::applyEvents(const protocol::Events& events) {
    for (const protocol::AvatarSpawned& a : events.spawned) {
        m_segments[a.avatar].clear();
    }
    for (const protocol::SegmentEvent& s : events.segments) {
        addSegment(s, events.time_ms);
    }
    for (protocol::AvatarId a : events.removed) {
        m_segments.erase(a);
    }
    for (protocol::AvatarId a : events.far) {  // beyond our interest: as if removed
        m_segments.erase(a);
    }
}

std::optional<std::string> AvatarMirror::applyContinuations(
    const motion::MotionLibrary& library, const protocol::ContinuationFrame& frame) {
    std::optional<std::string> error;
    for (const protocol::SegmentContinuation& c : frame.continuations) {
        const double start_s =
            static_cast<double>(static_cast<std::int64_t>(frame.time_ms) + c.start_offset_ms) /
            1000.0;
        auto it = m_segments.find(c.avatar);
        if (it == m_segments.end() || it->second.empty()) {
            error = error.value_or("continuation of unknown avatar " + std::to_string(c.avatar));
            continue;
        }
        extend(library, c.avatar, start_s + kSameStartS);
        std::vector<motion::MotionSegment>& list = it->second;
        // The last held segment whose successor starts there.
        std::optional<motion::MotionSegment> next;
        for (auto s = list.rbegin(); s != list.rend() && !next; ++s) {
            if (library.hasClip(s->clip) &&
                std::abs(s->start_time_s + library.advanceSeconds(s->clip) - start_s) <=
                    kSameStartS) {
                next = motion::followingSegment(library, *s, c.clip);
            }
        }
        if (!next) {
            error = error.value_or("continuation of avatar " + std::to_string(c.avatar) + " at " +
                                   std::to_string(start_s) + " s: no held segment ends there");
            continue;
        }
        add(list, *next);
    }
    return error;
}

void AvatarMirror::add(std::vector<motion::MotionSegment>& list, const motion::MotionSegment& s) {
    // Segments arrive in start order; one that starts no later than queued ones replaces them
    // (a re-plan, or implicit segments of a clip that did not go on), so the list stays ordered
    // by start time.
    while (!list.empty() && list.back().start_time_s >= s.start_time_s - kSameStartS) {
        list.pop_back();
    }
    list.push_back(s);
}

void AvatarMirror::addSegment(const protocol::SegmentEvent& segment, std::int64_t message_time_ms) {
    add(m_segments[segment.avatar], toMotionSegment(segment, message_time_ms));
}

std::vector<protocol::AvatarId> AvatarMirror::avatars() const {
    std::vector<protocol::AvatarId> out;
    for (const auto& [id, list] : m_segments) {
        if (!list.empty()) {
            out.push_back(id);
        }
    }
    return out;
}

bool AvatarMirror::has(protocol::AvatarId avatar) const {
    auto it = m_segments.find(avatar);
    return it != m_segments.end() && !it->second.empty();
}

std::optional<double> AvatarMirror::lastSegmentStart(protocol::AvatarId avatar) const {
    auto it = m_segments.find(avatar);
    if (it == m_segments.end() || it->second.empty()) {
        return std::nullopt;
    }
    return it->second.back().start_time_s;
}

void AvatarMirror::extend(const motion::MotionLibrary& library, protocol::AvatarId avatar,
                          double time_s) {
    auto it = m_segments.find(avatar);
    if (it == m_segments.end()) {
        return;
    }
    std::vector<motion::MotionSegment>& list = it->second;
    for (std::size_t k = 0; k < list.size(); ++k) {
        const motion::MotionSegment a = list[k];
        if (!library.hasClip(a.clip)) {
            continue;
        }
        const double next = a.start_time_s + library.advanceSeconds(a.clip);
        if (next > time_s + 1e-9) {
            break;  // later segments' successors start later still
        }
        const int goes_on = library.clip(a.clip).goes_on;
        if (goes_on == 0 || !library.hasClip(goes_on) ||
            (k + 1 < list.size() && list[k + 1].start_time_s <= next + kSameStartS)) {
            continue;  // nothing to predict, or its successor was sent
        }
        list.insert(list.begin() + static_cast<std::ptrdiff_t>(k + 1),
                    motion::followingSegment(library, a, goes_on));
    }
}

std::vector<motion::MotionSegment> AvatarMirror::segments(protocol::AvatarId avatar) const {
    auto it = m_segments.find(avatar);
    return it == m_segments.end() ? std::vector<motion::MotionSegment>{} : it->second;
}

std::optional<motion::Pose> AvatarMirror::poseAt(const motion::MotionLibrary& library,
                                                 protocol::AvatarId avatar, double time_s) {
    extend(library, avatar, time_s);
    auto it = m_segments.find(avatar);
    if (it == m_segments.end() || it->second.empty()) {
        return std::nullopt;
    }
    const std::vector<motion::MotionSegment>& list = it->second;
    // The segment playing now is the last one that has started (as the server picks it).
    std::size_t cur = 0;
    bool started = false;
    for (std::size_t i = 0; i < list.size(); ++i) {
        if (list[i].start_time_s <= time_s + 1e-9) {
            cur = i;
            started = true;
        }
    }
    if (!started) {
        return std::nullopt;
    }
    const motion::MotionSegment* prev = cur > 0 ? &list[cur - 1] : nullptr;
    return motion::segmentPose(library, list[cur], prev, time_s);
}

std::optional<glm::vec3> AvatarMirror::partCentreAt(const motion::MotionLibrary& library,
                                                    protocol::AvatarId avatar, int part,
                                                    double time_s) {
    const std::optional<motion::Pose> pose = poseAt(library, avatar, time_s);
    if (!pose || part < 0 || part >= static_cast<int>(motion::kBodyPartCount)) {
        return std::nullopt;
    }
    const motion::Skeleton& skeleton = library.skeleton();
    const motion::PartTransforms t = motion::forwardKinematics(skeleton, *pose);
    const auto p = static_cast<std::size_t>(part);
    return t[p].position + t[p].rotation * skeleton.parts[p].box_center;
}

void AvatarMirror::forgetBefore(double time_s) {
    for (auto& [id, list] : m_segments) {
        // Keep the segment before the one playing at time_s: it may still blend in.
        std::size_t playing = 0;  // the list is in start order
        while (playing + 1 < list.size() && list[playing + 1].start_time_s <= time_s) {
            ++playing;
        }
        if (playing >= 2) {
            list.erase(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(playing - 1));
        }
    }
}

}  // namespace feint::bot
