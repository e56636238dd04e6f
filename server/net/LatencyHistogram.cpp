#include "net/LatencyHistogram.h"

#include <algorithm>
#include <cmath>

namespace feint::net {
namespace {

constexpr double kSmallestMs = 0.001;  // 1 us: bin 1's lower edge
constexpr double kGrowth = 1.01;       // each bin 1% wider than the one before
const double kLogGrowth = std::log(kGrowth);
// Bins up to 1000 s: ln(1e6 / 1e-3) / ln(1.01) = 2083, plus the one below 1 us.
const int kBins = 2 + static_cast<int>(std::ceil(std::log(1.0e6 / kSmallestMs) / kLogGrowth));

int binOf(double ms) {
    if (!(ms >= kSmallestMs)) {  // also NaN
        return 0;
    }
    const int i = 1 + static_cast<int>(std::floor(std::log(ms / kSmallestMs) / kLogGrowth));
    return std::min(i, kBins - 1);
}

double upperEdge(int bin) {
    return kSmallestMs * std::pow(kGrowth, bin);
}

}  // namespace

LatencyHistogram::LatencyHistogram() : m_bins(static_cast<std::size_t>(kBins), 0) {}

void LatencyHistogram::add(double ms) {
    if (!std::isfinite(ms) || ms < 0.0) {
        ms = 0.0;
    }
    m_bins[static_cast<std::size_t>(binOf(ms))] += 1;
    m_count += 1;
    m_max = std::max(m_max, ms);
}

double LatencyHistogram::percentile(double p) const {
    if (m_count == 0) {
        return 0.0;
    }
    // Nearest rank: the k-th smallest duration, k = ceil(p * count), at least the first.
    const double clamped = std::clamp(p, 0.0, 1.0);
    const auto rank = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::ceil(clamped * static_cast<double>(m_count))));
    std::uint64_t seen = 0;
    for (int i = 0; i < kBins; ++i) {
        seen += m_bins[static_cast<std::size_t>(i)];
        if (seen >= rank) {
            return i == kBins - 1 ? m_max : std::min(i == 0 ? kSmallestMs : upperEdge(i), m_max);
        }
    }
    return m_max;
}

}  // namespace feint::net
