#pragma once

#include "TestPaths.h"

#include "motion/MotionLibrary.h"
#include "motion/MotionLibraryFile.h"

#include <string>

namespace feint::motion::test {

/// Path of the committed default motion library.
inline std::string defaultLibraryPath() {
    return std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json";
}

/// The committed default library, loaded once through the validating loader.
inline const MotionLibrary& defaultLibrary() {
    static const MotionLibrary library = loadMotionLibrary(defaultLibraryPath());
    return library;
}

/// Clips whose successors are the standing group (they end in the neutral stance).
inline constexpr int kEndsStanding[] = {4, 5, 6, 7, 13, 18, 19, 20, 21, 22};
/// The standing group: clips that follow a standing clip (they start in the neutral stance).
inline constexpr int kStartsStanding[] = {1, 6, 7, 13, 15, 19, 20, 21, 22};

}  // namespace feint::motion::test
