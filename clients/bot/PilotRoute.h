#pragma once

#include "protocol/WireTypes.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace feint::bot {

/// A route or mix flag that cannot be read; the message names the flag, the item and the field.
class SpecError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// One leg of a pilot's route: a command held for a while.
struct RouteLeg {
    protocol::Command command = protocol::Command::None;  ///< scene direction, or none
    double seconds = 1.0;                                 ///< how long it is held (seconds)
};

/// A pilot's route: legs played in order, then again from the first.
struct PilotRoute {
    std::vector<RouteLeg> legs;  ///< empty: random commands (the "random" route)

    /// Parses "forward:2,left:1.5,none:1" (command:seconds, seconds in (0, 3600]) or "random".
    /// Throws SpecError naming `flag`, the item's index and what is wrong.
    static PilotRoute parse(const std::string& text, const std::string& flag = "--route");
};

}  // namespace feint::bot
