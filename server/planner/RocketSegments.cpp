#include "planner/RocketSegments.h"

#include <glm/geometric.hpp>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <cmath>

namespace feint::planner {

void RocketSegments::clear() {
    m_count = 0;
    m_padded = 0;
}

void RocketSegments::add(const glm::vec3& origin, const glm::vec3& end) {
    if (m_count == kCapacity) {
        return;
    }
    const std::size_t k = m_count++;
    const glm::vec3 v = end - origin;
    m_ox[k] = origin.x;
    m_oy[k] = origin.y;
    m_oz[k] = origin.z;
    m_vx[k] = v.x;
    m_vy[k] = v.y;
    m_vz[k] = v.z;
    m_vv[k] = glm::dot(v, v);
    pad();
}

void RocketSegments::pad() {
    // A point segment far away: its distance is huge, so its rate is 1.
    m_padded = (m_count + 3) / 4 * 4;
    for (std::size_t j = m_count; j < m_padded; ++j) {
        m_ox[j] = m_oy[j] = m_oz[j] = 1e18f;
        m_vx[j] = m_vy[j] = m_vz[j] = m_vv[j] = 0.0f;
    }
}

float RocketSegments::minRate(const glm::vec3& p, float d_max) const {
    // rocketAvoidRate() operation for operation: w = p - origin, b = clamp(w.v / v.v) (0 for a
    // point), closest = origin + b v, d = |closest - p|, rate = d > d_max ? 1 : d / d_max; the
    // least rate kept per lane (a minimum is exact in any order). With SSE2 four segments at a
    // time: the same IEEE operations on the same floats, so the same value.
#if defined(__SSE2__)
    const __m128 px = _mm_set1_ps(p.x);
    const __m128 py = _mm_set1_ps(p.y);
    const __m128 pz = _mm_set1_ps(p.z);
    const __m128 zero = _mm_setzero_ps();
    const __m128 one = _mm_set1_ps(1.0f);
    const __m128 dmax = _mm_set1_ps(d_max);
    __m128 least = one;
    for (std::size_t g = 0; g < m_padded; g += 4) {
        const __m128 ox = _mm_loadu_ps(&m_ox[g]);
        const __m128 oy = _mm_loadu_ps(&m_oy[g]);
        const __m128 oz = _mm_loadu_ps(&m_oz[g]);
        const __m128 vx = _mm_loadu_ps(&m_vx[g]);
        const __m128 vy = _mm_loadu_ps(&m_vy[g]);
        const __m128 vz = _mm_loadu_ps(&m_vz[g]);
        const __m128 vv = _mm_loadu_ps(&m_vv[g]);
        const __m128 wx = _mm_sub_ps(px, ox);
        const __m128 wy = _mm_sub_ps(py, oy);
        const __m128 wz = _mm_sub_ps(pz, oz);
        const __m128 wv =
            _mm_add_ps(_mm_add_ps(_mm_mul_ps(wx, vx), _mm_mul_ps(wy, vy)), _mm_mul_ps(wz, vz));
        const __m128 q = _mm_div_ps(wv, vv);
        // clamp(q, 0, 1): q < 0 gives 0, 1 < q gives 1; then 0 where vv is not > 0.
        const __m128 above = _mm_cmplt_ps(one, q);
        const __m128 capped = _mm_or_ps(_mm_and_ps(above, one), _mm_andnot_ps(above, q));
        const __m128 clamped = _mm_andnot_ps(_mm_cmplt_ps(q, zero), capped);
        const __m128 b = _mm_and_ps(_mm_cmpgt_ps(vv, zero), clamped);
        const __m128 dx = _mm_sub_ps(_mm_add_ps(ox, _mm_mul_ps(b, vx)), px);
        const __m128 dy = _mm_sub_ps(_mm_add_ps(oy, _mm_mul_ps(b, vy)), py);
        const __m128 dz = _mm_sub_ps(_mm_add_ps(oz, _mm_mul_ps(b, vz)), pz);
        const __m128 d = _mm_sqrt_ps(
            _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz)));
        const __m128 far = _mm_cmpgt_ps(d, dmax);
        const __m128 rate =
            _mm_or_ps(_mm_and_ps(far, one), _mm_andnot_ps(far, _mm_div_ps(d, dmax)));
        least = _mm_min_ps(rate, least);  // rate < least ? rate : least
    }
    least = _mm_min_ps(least, _mm_movehl_ps(least, least));
    least = _mm_min_ps(least, _mm_shuffle_ps(least, least, 1));
    return _mm_cvtss_f32(least);
#else
    float least = 1.0f;
    for (std::size_t k = 0; k < m_count; ++k) {
        const float wx = p.x - m_ox[k];
        const float wy = p.y - m_oy[k];
        const float wz = p.z - m_oz[k];
        const float vv = m_vv[k];
        const float wv = wx * m_vx[k] + wy * m_vy[k] + wz * m_vz[k];
        const float b = vv > 0.0f ? std::clamp(wv / vv, 0.0f, 1.0f) : 0.0f;
        const float dx = m_ox[k] + b * m_vx[k] - p.x;
        const float dy = m_oy[k] + b * m_vy[k] - p.y;
        const float dz = m_oz[k] + b * m_vz[k] - p.z;
        const float d = std::sqrt(dx * dx + dy * dy + dz * dz);
        least = std::min(least, d > d_max ? 1.0f : d / d_max);
    }
    return least;
#endif
}

}  // namespace feint::planner
