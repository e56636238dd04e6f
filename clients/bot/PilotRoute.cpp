#include "bot/PilotRoute.h"

#include <cstdlib>
#include <sstream>

namespace feint::bot {

PilotRoute PilotRoute::parse(const std::string& text, const std::string& flag) {
    PilotRoute route;
    if (text == "random") {
        return route;
    }
    std::stringstream in(text);
    std::string item;
    int index = 0;
    while (std::getline(in, item, ',')) {
        const std::string where = flag + " item " + std::to_string(index) + " '" + item + "'";
        const std::size_t colon = item.find(':');
        if (colon == std::string::npos) {
            throw SpecError(where + ": expected command:seconds");
        }
        const std::string name = item.substr(0, colon);
        RouteLeg leg;
        bool known = false;
        for (std::size_t c = 0; c < protocol::kCommandNames.size(); ++c) {
            if (protocol::kCommandNames[c] == name) {
                leg.command = static_cast<protocol::Command>(c);
                known = true;
            }
        }
        if (!known) {
            throw SpecError(where + ": command must be none, forward, left, right or back");
        }
        const std::string number = item.substr(colon + 1);
        char* end = nullptr;
        leg.seconds = std::strtod(number.c_str(), &end);
        if (number.empty() || end == nullptr || *end != '\0' || !(leg.seconds > 0.0) ||
            leg.seconds > 3600.0) {
            throw SpecError(where + ": seconds must be a number in (0, 3600]");
        }
        route.legs.push_back(leg);
        ++index;
    }
    if (route.legs.empty()) {
        throw SpecError(flag + ": empty route (give command:seconds items or 'random')");
    }
    return route;
}

}  // namespace feint::bot
