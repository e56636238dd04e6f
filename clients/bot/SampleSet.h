#pragma once

#include <cstddef>
#include <vector>

namespace feint::bot {

/// Samples of one measured quantity (e.g. round-trip times in milliseconds), for percentiles.
/// Keeps at most `capacity` samples (reservoir-free: the first ones), counts all of them.
class SampleSet {
  public:
    /// Keeps up to `capacity` samples.
    explicit SampleSet(std::size_t capacity = 200000) : m_capacity(capacity) {}

    /// Adds one sample.
    void add(double value);
    /// Adds every sample of another set.
    void merge(const SampleSet& other);
    /// The p-quantile (p in 0..1, nearest rank) of the kept samples; 0 when empty.
    double percentile(double p) const;
    /// The largest sample; 0 when empty.
    double max() const;
    /// Samples added (kept or not).
    std::size_t count() const { return m_count; }

  private:
    std::size_t m_capacity;
    std::size_t m_count = 0;
    std::vector<double> m_values;
};

}  // namespace feint::bot
