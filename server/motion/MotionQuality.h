#pragma once

#include "motion/ForwardKinematics.h"
#include "motion/MotionLibrary.h"
#include "motion/MotionSegment.h"
#include "motion/Pose.h"
#include "motion/Skeleton.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace feint::motion {

/// The thresholds of the quality metrics (server/motion/README.md, "Motion quality").
struct QualitySettings {
    /// H of MANN's foot skating (Zhang et al. 2018): a foot below it skates by its horizontal
    /// motion times (2 - 2^(h/H)).
    float mann_height_m = 0.025f;
    /// The skating ratio's contact height: a foot below it in two adjacent frames is planted.
    float contact_height_m = 0.05f;
    /// A planted foot moving faster than this skates (the skating ratio).
    float skate_speed_mps = 0.5f;
};

/// What a stretch of played frames measures, as the animation literature measures it.
struct QualityMeasures {
    std::int64_t frames = 0;  ///< frames measured
    std::int64_t steps = 0;   ///< pairs of adjacent frames (the skating metrics' unit)
    /// MANN's foot skating: the mean over steps and both feet of v * (2 - 2^(h/H)) for a foot
    /// lower than H, v its horizontal motion over the step, h its height (cm per frame).
    double mann_skating_cm = 0.0;
    /// The share of steps in which a foot lower than the contact height at both frames moves
    /// horizontally faster than the skating speed.
    double skating_ratio = 0.0;
    float max_penetration_cm = 0.0f;  ///< deepest any part box reaches below the ground
    /// Roughness: the largest change of a part box centre's per-frame displacement from one
    /// step to the next (cm); a blend cut short or a jump shows here.
    float max_roughness_cm = 0.0f;
    float max_knee_hyperextension_deg = 0.0f;   ///< a shin bent forward past straight
    float max_elbow_hyperextension_deg = 0.0f;  ///< a forearm bent backward past straight
};

/// Measures played frames one at a time, sequence after sequence: the figures of every frame
/// added so far. Frames are world poses `1 / fps` apart; the ground is y = 0.
class QualityMeter {
  public:
    QualityMeter(const Skeleton& skeleton, float fps, QualitySettings settings = {});

    /// The next frame of the current sequence.
    void add(const Pose& pose);
    /// The next frame added starts a new sequence: no step joins it to the last one.
    void breakSequence() { m_history = 0; }
    QualityMeasures measures() const;

  private:
    struct Foot {
        glm::vec3 contact{0.0f};  ///< a point of the sole: the middle of its heel or toe edge
        float height = 0.0f;      ///< its height
    };

    const Skeleton& m_skeleton;
    float m_fps;
    QualitySettings m_settings;
    int m_history = 0;                  ///< frames of the current sequence held (at most 2)
    std::array<Foot, 4> m_last_feet{};  ///< left heel, left toe, right heel, right toe
    std::array<glm::vec3, kBodyPartCount> m_last_centres{};
    std::array<glm::vec3, kBodyPartCount> m_last_steps{};
    QualityMeasures m_out;
    double m_mann_sum_cm = 0.0;
    std::int64_t m_skating_steps = 0;
};

/// Frames `1 / fps` apart (world poses of one sequence) measured as played in order.
QualityMeasures framesQuality(const MotionLibrary& library, const std::vector<Pose>& frames,
                              const QualitySettings& settings = {});

/// A clip's frames measured as played from start to end.
QualityMeasures clipQuality(const MotionLibrary& library, int clip,
                            const QualitySettings& settings = {});

/// Clip `from` going on into `to` (one of its `next`) measured around the blend: from
/// `margin` frames before `to` starts to `margin` frames after the blend ends (as far as the
/// clips last).
QualityMeasures blendQuality(const MotionLibrary& library, int from, int to, int margin = 3,
                             const QualitySettings& settings = {});

/// Adds the frames an avatar plays over its segments (in order, each following the one before)
/// from the first one's start to the last one's blend window, one frame every 1 / fps.
void addSegmentFrames(QualityMeter& meter, const MotionLibrary& library,
                      const std::vector<MotionSegment>& segments);

}  // namespace feint::motion
