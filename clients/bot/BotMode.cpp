#include "bot/BotMode.h"

namespace feint::bot {

std::string_view modeName(BotMode mode) {
    switch (mode) {
        case BotMode::Fire:
            return "fire";
        case BotMode::Aim:
            return "aim";
        case BotMode::Pilot:
            return "pilot";
        case BotMode::Watch:
            return "watch";
    }
    return "watch";
}

std::optional<BotMode> modeFromName(std::string_view name) {
    for (BotMode m : {BotMode::Fire, BotMode::Aim, BotMode::Pilot, BotMode::Watch}) {
        if (modeName(m) == name) {
            return m;
        }
    }
    return std::nullopt;
}

}  // namespace feint::bot
