#include "bot/RoleMix.h"

#include "bot/PilotRoute.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace feint::bot {

RoleMix RoleMix::parse(const std::string& text, const std::string& flag) {
    RoleMix mix;
    std::stringstream in(text);
    std::string item;
    int index = 0;
    while (std::getline(in, item, ',')) {
        const std::string where = flag + " item " + std::to_string(index) + " '" + item + "'";
        const std::size_t colon = item.find(':');
        if (colon == std::string::npos) {
            throw SpecError(where + ": expected mode:weight");
        }
        const std::optional<BotMode> mode = modeFromName(item.substr(0, colon));
        if (!mode) {
            throw SpecError(where + ": mode must be fire, aim, pilot or watch");
        }
        const std::string number = item.substr(colon + 1);
        char* end = nullptr;
        const double w = std::strtod(number.c_str(), &end);
        if (number.empty() || end == nullptr || *end != '\0' || !(w >= 0.0) || w > 1e6) {
            throw SpecError(where + ": weight must be a number >= 0");
        }
        for (const auto& [m, existing] : mix.weights) {
            if (m == *mode) {
                throw SpecError(where + ": mode given twice");
            }
        }
        mix.weights.emplace_back(*mode, w);
        ++index;
    }
    double total = 0.0;
    for (const auto& [m, w] : mix.weights) {
        total += w;
    }
    if (!(total > 0.0)) {
        throw SpecError(flag + ": needs at least one mode with a positive weight");
    }
    return mix;
}

std::vector<BotMode> RoleMix::assign(int connections) const {
    double total = 0.0;
    for (const auto& [m, w] : weights) {
        total += w;
    }
    std::vector<int> count(weights.size(), 0);
    std::vector<std::pair<double, std::size_t>> remainder;
    int given = 0;
    for (std::size_t i = 0; i < weights.size(); ++i) {
        const double exact = connections * weights[i].second / total;
        count[i] = static_cast<int>(std::floor(exact));
        given += count[i];
        remainder.emplace_back(exact - count[i], i);
    }
    std::stable_sort(remainder.begin(), remainder.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t k = 0; given < connections && k < remainder.size(); ++k, ++given) {
        ++count[remainder[k].second];
    }
    // Interleave: take from each mode in turn while it has connections left.
    std::vector<BotMode> out;
    while (static_cast<int>(out.size()) < connections) {
        for (std::size_t i = 0; i < weights.size(); ++i) {
            if (count[i] > 0) {
                out.push_back(weights[i].first);
                --count[i];
            }
        }
    }
    return out;
}

}  // namespace feint::bot
