#pragma once

// The shared CMU motion-capture files, read where they lie (never copied into the project).

#include "TestPaths.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <string>

namespace feint::motion::test {

/// The folder of the shared mocap files.
inline const std::string& mocapDir() {
    static const std::string dir = FEINT_MOCAP_DIR;
    return dir;
}

/// Whether a shared mocap file can be read. When it cannot, the test calling this skips with
/// a warning, or fails when FEINT_REQUIRE_MOCAP=1 (CI sets it: there a test that cannot find
/// its data must not pass).
inline bool mocapPresent(const std::string& file = "131_01.bvh") {
    const std::string path = mocapDir() + "/" + file;
    if (std::ifstream(path)) {
        return true;
    }
    const char* required = std::getenv("FEINT_REQUIRE_MOCAP");
    if (required != nullptr && std::string(required) == "1") {
        FAIL("the mocap file " << path << " is absent, and FEINT_REQUIRE_MOCAP=1 requires it");
    }
    WARN("skipped: the mocap file is absent (" << path << ")");
    return false;
}

}  // namespace feint::motion::test
