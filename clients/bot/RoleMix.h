#pragma once

#include "bot/BotMode.h"

#include <string>
#include <vector>

namespace feint::bot {

/// The share of each mode among a load run's connections.
struct RoleMix {
    /// (mode, weight) pairs; weights are positive and need not sum to 1.
    std::vector<std::pair<BotMode, double>> weights;

    /// Parses "watch:0.7,fire:0.1,aim:0.1,pilot:0.1". Throws SpecError naming `flag` and the item.
    static RoleMix parse(const std::string& text, const std::string& flag = "--mix");
    /// The modes of `connections` connections, in proportion to the weights (largest
    /// remainders), interleaved so that a ramp brings every mode in early.
    std::vector<BotMode> assign(int connections) const;
};

}  // namespace feint::bot
