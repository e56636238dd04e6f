#include "bot/SampleSet.h"

#include <algorithm>
#include <cmath>

namespace feint::bot {

void SampleSet::add(double value) {
    ++m_count;
    if (m_values.size() < m_capacity) {
        m_values.push_back(value);
    }
}

void SampleSet::merge(const SampleSet& other) {
    m_count += other.m_count - other.m_values.size();
    for (double v : other.m_values) {
        add(v);
    }
}

double SampleSet::percentile(double p) const {
    if (m_values.empty()) {
        return 0.0;
    }
    std::vector<double> v = m_values;
    // Nearest rank: the smallest value with at least p of the samples at or below it.
    const double rank = std::ceil(std::clamp(p, 0.0, 1.0) * static_cast<double>(v.size()));
    const std::size_t k = static_cast<std::size_t>(std::max(1.0, rank)) - 1;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

double SampleSet::max() const {
    return m_values.empty() ? 0.0 : *std::max_element(m_values.begin(), m_values.end());
}

}  // namespace feint::bot
