#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>

namespace feint::planner {

/// Rocket flights as segments from launch to predicted end, packed by coordinate for the avoid
/// rate of Figure 6.18 against many rockets at once: each segment's origin, its end minus its
/// origin and that vector's squared length, padded to whole groups of four with far points
/// (whose rate is 1, which never lowers a minimum).
class RocketSegments {
  public:
    static constexpr std::size_t kCapacity = 32;

    void clear();
    /// Adds the segment origin -> end (at most kCapacity).
    void add(const glm::vec3& origin, const glm::vec3& end);
    std::size_t size() const { return m_count; }
    bool empty() const { return m_count == 0; }

    /// The least of 1 and rocketAvoidRate(origin, end, p, d_max) over every segment: the same
    /// operations on the same floats, so the same value as that function gives.
    float minRate(const glm::vec3& p, float d_max) const;

  private:
    using Lanes = std::array<float, kCapacity>;
    void pad();
    std::size_t m_count = 0;
    std::size_t m_padded = 0;  ///< m_count rounded up to 4
    Lanes m_ox{}, m_oy{}, m_oz{};
    Lanes m_vx{}, m_vy{}, m_vz{}, m_vv{};
};

}  // namespace feint::planner
