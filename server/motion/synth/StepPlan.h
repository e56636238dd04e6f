#pragma once

#include <glm/vec2.hpp>

#include <vector>

namespace feint::motion::synth {

/// One contact of a limb with the ground: from the frame it lands to the frame it lifts, at a
/// fixed place and heading.
struct Plant {
    double land = 0.0;         ///< frame the limb is down from
    double lift = 0.0;         ///< frame the limb leaves the ground
    glm::vec2 position{0.0f};  ///< (x, z) on the ground (metres)
    float yaw = 0.0f;          ///< heading of the foot/hand/knee (radians)
};

/// Where a limb is at a frame of its plan.
struct LimbSample {
    glm::vec2 position{0.0f};  ///< (x, z) on the ground (metres)
    float height = 0.0f;       ///< lift above its contact height (metres)
    float yaw = 0.0f;          ///< heading (radians)
    float swing = 0.0f;        ///< progress through a swing in [0, 1]; 0 when planted
    bool planted = true;       ///< true while on the ground
};

/// A limb's contacts, in time order, and the swings between them: a swing lifts the limb by a
/// sine arc of the given height and eases it from one plant to the next (zero speed at both
/// ends). With a clearance, the limb moves across the ground only while it is at least that
/// high: it rises straight up from its plant until it clears it, and comes straight down to
/// the next one once it is below it again. A foot near the ground then never moves fast, so
/// nothing skates (the skating ratio of MotionQuality counts a foot under 5 cm moving faster
/// than 0.5 m/s).
class StepPlan {
  public:
    /// An empty plan with a swing height and a clearance (metres; 0: eased over the whole
    /// swing).
    explicit StepPlan(float swing_height_m = kFootSwingHeight, float clearance_m = kFootClearance);

    /// A foot's swing: how high it lifts, and how high it is before it moves across the ground
    /// (1 cm over the skating threshold of 5 cm, for the heel lowered by the toes' lift).
    static constexpr float kFootSwingHeight = 0.12f;
    static constexpr float kFootClearance = 0.06f;

    /// Appends a plant (its land frame must follow the previous plant's lift frame).
    StepPlan& add(const Plant& plant) {
        m_plants.push_back(plant);
        return *this;
    }

    /// The limb at a fractional frame; before the first plant and after the last it stays on
    /// them.
    LimbSample at(double frame) const;

    /// The plants, in time order.
    const std::vector<Plant>& plants() const { return m_plants; }

  private:
    float m_height;
    double m_rise;  ///< share of a swing spent rising to the clearance (and coming down)
    std::vector<Plant> m_plants;
};

}  // namespace feint::motion::synth
