#include "sim/CommandDirection.h"

namespace feint::sim {

glm::vec2 commandDirection(world::Command command, const glm::vec2& forward) {
    switch (command) {
        case world::Command::Forward:
            return forward;
        case world::Command::Back:
            return -forward;
        case world::Command::Left:
            return {forward.y, -forward.x};
        case world::Command::Right:
            return {-forward.y, forward.x};
    }
    return forward;
}

}  // namespace feint::sim
