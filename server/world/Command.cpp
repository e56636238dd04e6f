#include "world/Command.h"

namespace feint::world {

std::string_view commandName(Command command) {
    switch (command) {
        case Command::Forward:
            return "forward";
        case Command::Left:
            return "left";
        case Command::Right:
            return "right";
        case Command::Back:
            return "back";
    }
    return "forward";
}

std::optional<Command> commandFromName(std::string_view name) {
    for (Command c : {Command::Forward, Command::Left, Command::Right, Command::Back}) {
        if (commandName(c) == name) {
            return c;
        }
    }
    return std::nullopt;
}

}  // namespace feint::world
