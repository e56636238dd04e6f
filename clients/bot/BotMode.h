#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace feint::bot {

/// What one connection of the bot does.
enum class BotMode { Fire, Aim, Pilot, Watch };

/// The mode's name on the command line ("fire", "aim", "pilot", "watch").
std::string_view modeName(BotMode mode);
/// The mode of a name, if any.
std::optional<BotMode> modeFromName(std::string_view name);

}  // namespace feint::bot
