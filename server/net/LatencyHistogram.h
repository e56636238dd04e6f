#pragma once

#include <cstdint>
#include <vector>

namespace feint::net {

/// Durations in milliseconds, counted in logarithmic bins 1% wide from 1 us to 1000 s, for
/// percentiles over a whole run in fixed memory (17 KB): a server that runs for days reports
/// the tick's p99 of all its ticks, not of the first million. A percentile is exact to within
/// one bin (1%), and never above the largest value added.
class LatencyHistogram {
  public:
    LatencyHistogram();

    /// Counts one duration; negative or non-finite ones count as 0.
    void add(double ms);
    /// The nearest-rank percentile p (0..1): the upper edge of the bin holding it (at most 1%
    /// above it), capped at the largest duration added; 0 when empty.
    double percentile(double p) const;
    std::uint64_t count() const { return m_count; }
    double max() const { return m_max; }

  private:
    std::vector<std::uint64_t> m_bins;  ///< bin 0: below 1 us; bin i: [lower(i), lower(i+1))
    std::uint64_t m_count = 0;
    double m_max = 0.0;
};

}  // namespace feint::net
