#include "world/Route.h"

namespace feint::world {

Command Route::commandAt(double t_s) const {
    Command current = Command::Forward;
    for (const TimedCommand& c : commands) {
        if (c.t_s > t_s) {
            break;
        }
        current = c.command;
    }
    return current;
}

}  // namespace feint::world
