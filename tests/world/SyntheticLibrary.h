#pragma once

#include "motion/MotionLibrary.h"

namespace feint::test {

/// A motion library with the 22 clips of Figure 6.1 (names, frame counts, successors, inverse
/// clips) made by formula instead of motion capture: walks move the root forward, turns turn
/// it, sideway walks move it sideways, crawls lower it; the arms swing so frames differ. For
/// tests and benchmarks that must not depend on the shipped library.
motion::MotionLibrary syntheticLibrary();

}  // namespace feint::test
