#pragma once

#include <optional>
#include <string_view>

namespace feint::world {

/// The four user commands of the avatar control system (thesis 6.2). They are directions in the
/// scene: forward is the scene's forward axis (default +Z), back its opposite, left is forward
/// turned a quarter counter-clockwise seen from above (+X for forward +Z), right its opposite.
enum class Command { Forward, Left, Right, Back };

/// The snake_case name of a command as used in JSON ("forward", ...).
std::string_view commandName(Command command);

/// The command of a given name, if any.
std::optional<Command> commandFromName(std::string_view name);

}  // namespace feint::world
