#include "motion/MotionQuality.h"

#include "motion/Clip.h"
#include "motion/SegmentPlayback.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace feint::motion {
namespace {

constexpr float kDegreesPerRadian = 57.29577951308232f;
constexpr float kCm = 100.0f;

constexpr std::array<BodyPart, 2> kFeet = {BodyPart::FootLeft, BodyPart::FootRight};
constexpr std::array<BodyPart, 2> kShins = {BodyPart::ShinLeft, BodyPart::ShinRight};
constexpr std::array<BodyPart, 2> kForearms = {BodyPart::ForearmLeft, BodyPart::ForearmRight};

/// How far a limb's lower part bends past straight, in its parent's frame: the angle about the
/// lateral axis between the rest direction (straight down) and the part's own, counted where
/// `forward_is_wrong` says the joint does not bend (degrees, 0 when it bends the right way).
float hyperextensionDeg(const glm::quat& local, bool forward_is_wrong) {
    const glm::vec3 down = local * glm::vec3(0.0f, -1.0f, 0.0f);
    const float forward = std::atan2(down.z, -down.y) * kDegreesPerRadian;
    return std::max(0.0f, forward_is_wrong ? forward : -forward);
}

}  // namespace

QualityMeter::QualityMeter(const Skeleton& skeleton, float fps, QualitySettings settings)
    : m_skeleton(skeleton), m_fps(fps), m_settings(settings) {}

void QualityMeter::add(const Pose& pose) {
    const PartTransforms transforms = forwardKinematics(m_skeleton, pose);
    ++m_out.frames;

    // Each foot's heel and toe: the middle of its sole's back and front edges.
    std::array<Foot, 4> feet{};
    for (std::size_t side = 0; side < kFeet.size(); ++side) {
        const PartDefinition& part = m_skeleton.parts[index(kFeet[side])];
        const PartTransform& t = transforms[index(kFeet[side])];
        for (std::size_t end = 0; end < 2; ++end) {
            const glm::vec3 local =
                part.box_center +
                glm::vec3(0.0f, -part.box_half.y, end == 0 ? -part.box_half.z : part.box_half.z);
            const glm::vec3 p = t.position + t.rotation * local;
            feet[side * 2 + end] = {p, p.y};
        }
    }

    const PartBoxes boxes = partBoxes(m_skeleton, transforms);
    for (const Aabb& box : boxes) {
        m_out.max_penetration_cm = std::max(m_out.max_penetration_cm, -box.min.y * kCm);
    }
    for (std::size_t side = 0; side < 2; ++side) {
        m_out.max_knee_hyperextension_deg =
            std::max(m_out.max_knee_hyperextension_deg,
                     hyperextensionDeg(pose.rotations[index(kShins[side])], true));
        m_out.max_elbow_hyperextension_deg =
            std::max(m_out.max_elbow_hyperextension_deg,
                     hyperextensionDeg(pose.rotations[index(kForearms[side])], false));
    }

    if (m_history >= 1) {
        ++m_out.steps;
        bool skating = false;
        for (std::size_t side = 0; side < feet.size(); ++side) {
            const glm::vec3 d = feet[side].contact - m_last_feet[side].contact;
            const float v_m = std::sqrt(d.x * d.x + d.z * d.z);
            const float h = feet[side].height;
            if (h < m_settings.mann_height_m) {
                m_mann_sum_cm +=
                    0.25 * v_m * kCm * (2.0 - std::pow(2.0, h / m_settings.mann_height_m));
            }
            skating |= h < m_settings.contact_height_m &&
                       m_last_feet[side].height < m_settings.contact_height_m &&
                       v_m * m_fps > m_settings.skate_speed_mps;
        }
        m_skating_steps += skating ? 1 : 0;
    }
    for (std::size_t i = 0; i < kBodyPartCount; ++i) {
        const glm::vec3 centre = boxes[i].center();
        const glm::vec3 step = centre - m_last_centres[i];
        if (m_history >= 2) {
            m_out.max_roughness_cm =
                std::max(m_out.max_roughness_cm, glm::length(step - m_last_steps[i]) * kCm);
        }
        m_last_steps[i] = step;
        m_last_centres[i] = centre;
    }
    m_last_feet = feet;
    m_history = std::min(m_history + 1, 2);
}

QualityMeasures QualityMeter::measures() const {
    QualityMeasures out = m_out;
    if (out.steps > 0) {
        out.mann_skating_cm = m_mann_sum_cm / static_cast<double>(out.steps);
        out.skating_ratio = static_cast<double>(m_skating_steps) / static_cast<double>(out.steps);
    }
    return out;
}

QualityMeasures framesQuality(const MotionLibrary& library, const std::vector<Pose>& frames,
                              const QualitySettings& settings) {
    QualityMeter meter(library.skeleton(), library.fps(), settings);
    for (const Pose& pose : frames) {
        meter.add(pose);
    }
    return meter.measures();
}

QualityMeasures clipQuality(const MotionLibrary& library, int clip,
                            const QualitySettings& settings) {
    return framesQuality(library, library.clip(clip).frames, settings);
}

QualityMeasures blendQuality(const MotionLibrary& library, int from, int to, int margin,
                             const QualitySettings& settings) {
    QualityMeter meter(library.skeleton(), library.fps(), settings);
    const MotionSegment first{from, 0.0, Placement{}};
    const MotionSegment second = followingSegment(library, first, to);
    const int start = library.advanceFrames(from);
    const int lead = std::min(margin, start);
    const int trail = std::min(library.blendFrames() + margin, library.clip(to).frameCount() - 1);
    for (int f = -lead; f <= trail; ++f) {
        const double t = second.start_time_s + f / static_cast<double>(library.fps());
        meter.add(segmentPose(library, second, &first, t));
    }
    return meter.measures();
}

void addSegmentFrames(QualityMeter& meter, const MotionLibrary& library,
                      const std::vector<MotionSegment>& segments) {
    if (segments.empty()) {
        return;
    }
    const double fps = library.fps();
    const MotionSegment& last = segments.back();
    const double end_s =
        last.start_time_s + (library.hasClip(last.clip) ? library.advanceSeconds(last.clip) : 0.0);
    std::size_t current = 0;
    for (std::int64_t f = 0;; ++f) {
        const double t = segments.front().start_time_s + static_cast<double>(f) / fps;
        if (t > end_s + 1e-9) {
            break;
        }
        while (current + 1 < segments.size() && segments[current + 1].start_time_s <= t + 1e-9) {
            ++current;
        }
        const MotionSegment* previous = current > 0 ? &segments[current - 1] : nullptr;
        meter.add(segmentPose(library, segments[current], previous, t));
    }
}

}  // namespace feint::motion
