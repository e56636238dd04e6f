#include "world/WorldEvent.h"

namespace feint::world {

const char* worldEventKindName(WorldEventKind kind) {
    switch (kind) {
        case WorldEventKind::RocketLaunched:
            return "rocket_launched";
        case WorldEventKind::RocketHit:
            return "rocket_hit";
        case WorldEventKind::RocketExploded:
            return "rocket_exploded";
        case WorldEventKind::RocketExpired:
            return "rocket_expired";
        case WorldEventKind::SegmentAppended:
            return "segment_appended";
        case WorldEventKind::MotionRestarted:
            return "motion_restarted";
    }
    return "unknown";
}

}  // namespace feint::world
