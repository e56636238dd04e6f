#include "lab/Statistics.h"

#include <algorithm>
#include <cmath>

namespace feint::lab {
namespace {
constexpr double kZ95 = 1.959963984540054;
}

double nearestRank(std::vector<double> samples, double q) {
    if (samples.empty()) {
        return 0.0;
    }
    std::sort(samples.begin(), samples.end());
    const auto n = static_cast<double>(samples.size());
    const auto rank = static_cast<std::size_t>(std::max(1.0, std::ceil(q * n)));
    return samples[std::min(rank, samples.size()) - 1];
}

Estimate proportion(std::int64_t k, std::int64_t n) {
    Estimate e;
    e.n = n;
    if (n <= 0) {
        return e;
    }
    const double nn = static_cast<double>(n);
    const double p = static_cast<double>(k) / nn;
    const double z2 = kZ95 * kZ95;
    const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
    const double half =
        kZ95 / (1.0 + z2 / nn) * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
    e.mean = p;
    e.sd = std::sqrt(p * (1.0 - p));
    e.lo = std::max(0.0, centre - half);
    e.hi = std::min(1.0, centre + half);
    return e;
}

void SampleSums::add(double x) {
    ++m_n;
    m_sum += x;
    m_sum_sq += x * x;
}

void SampleSums::merge(const SampleSums& other) {
    m_n += other.m_n;
    m_sum += other.m_sum;
    m_sum_sq += other.m_sum_sq;
}

Estimate SampleSums::estimate() const {
    Estimate e;
    e.n = m_n;
    if (m_n == 0) {
        return e;
    }
    const double n = static_cast<double>(m_n);
    e.mean = m_sum / n;
    e.sd = m_n > 1 ? std::sqrt(std::max(0.0, (m_sum_sq - n * e.mean * e.mean) / (n - 1.0))) : 0.0;
    const double half = kZ95 * e.sd / std::sqrt(n);
    e.lo = e.mean - half;
    e.hi = e.mean + half;
    return e;
}

}  // namespace feint::lab
