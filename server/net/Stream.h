#pragma once

#include "motion/MotionLibrary.h"
#include "motion/MotionSegment.h"
#include "protocol/ServerMessages.h"

#include <vector>

namespace feint::net {

/// Whether a client can tell `segment` from the one before it, so that a stream of protocol
/// version 2 leaves it out: its clip is the one its predecessor's clip goes on with (`goes_on`).
/// An appended segment always starts at its predecessor's start plus its advance, where the
/// predecessor's successors stand, so the clip alone decides.
bool predictable(const motion::MotionLibrary& library, const motion::MotionSegment& previous,
                 const motion::MotionSegment& segment);

/// One tick's events as messages whose lists fit the protocol's limits, in order: applying them
/// one after the other is applying `events` (each list is cut where it fills a message, and the
/// lists after it go on in the next one). One message when everything fits, none when empty.
std::vector<protocol::Events> splitEvents(const protocol::Events& events);

/// A keyframe as parts whose lists fit the protocol's limits, each avatar in one part with its
/// segments, rockets and players in the first parts; several parts carry `part` and `parts`.
std::vector<protocol::Keyframe> splitKeyframe(const protocol::Keyframe& keyframe);

}  // namespace feint::net
