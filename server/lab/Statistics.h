#pragma once

#include <cstdint>
#include <vector>

namespace feint::lab {

/// A mean with its spread: for a proportion (Wilson score interval) or a sample mean (normal
/// approximation, mean +- 1.96 sd / sqrt(n)).
struct Estimate {
    double mean = 0.0;
    double sd = 0.0;  ///< standard deviation of the samples (a proportion: sqrt(p (1 - p)))
    double lo = 0.0;  ///< 95% interval
    double hi = 0.0;
    std::int64_t n = 0;  ///< samples behind it
};

/// The proportion k / n with its 95% Wilson score interval (n = 0: all zero).
Estimate proportion(std::int64_t k, std::int64_t n);

/// The nearest-rank quantile q (0..1) of samples (none: 0).
double nearestRank(std::vector<double> samples, double q);

/// Running sums of samples (no storage): mean, standard deviation, 95% interval of the mean.
class SampleSums {
  public:
    /// Adds one sample.
    void add(double x);
    /// Adds every sample of another.
    void merge(const SampleSums& other);
    /// The mean with its spread (n = 0: all zero).
    Estimate estimate() const;
    std::int64_t count() const { return m_n; }

  private:
    std::int64_t m_n = 0;
    double m_sum = 0.0;
    double m_sum_sq = 0.0;
};

}  // namespace feint::lab
