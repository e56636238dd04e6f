#pragma once

namespace feint::bot {

/// A proportion's confidence interval: [low, high] in 0..1.
struct ProportionInterval {
    double low = 0.0;   ///< lower bound
    double high = 1.0;  ///< upper bound
};

/// The Wilson score interval of `successes` out of `trials` at normal quantile `z` (1.96: 95%).
/// With no trials it is the whole [0, 1].
ProportionInterval wilsonInterval(long long successes, long long trials, double z = 1.96);

}  // namespace feint::bot
