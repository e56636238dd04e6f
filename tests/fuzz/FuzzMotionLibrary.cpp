// libFuzzer target: the motion-library loader, motion::loadMotionLibrary, on any file content:
// the JSON parse, the schema check, the graph's rules and the inverse clips. Bad input must end
// in a MotionLibraryError (naming the file); any other exception escaping, a crash or a leak
// is a finding.
#include "FuzzCheck.h"
#include "FuzzInputFile.h"
#include "motion/MotionLibrary.h"
#include "motion/MotionLibraryFile.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static feint::fuzz::FuzzInputFile file(".json");
    try {
        const feint::motion::MotionLibrary library =
            feint::motion::loadMotionLibrary(file.write(data, size));
        for (const feint::motion::Clip& clip : library.clips()) {
            (void)library.advanceSeconds(clip.id);
            (void)library.successorPlacement(clip.id);
        }
        // What loads can be written and read back (what feint-motion does with a library).
        const nlohmann::json saved = feint::motion::motionLibraryToJson(library, "fuzz");
        try {
            (void)feint::motion::parseMotionLibrary(saved, "fuzz (saved)");
        } catch (const feint::motion::MotionLibraryError& e) {
            FEINT_FUZZ_CHECK(false, e.what());
        }
    } catch (const feint::motion::MotionLibraryError&) {
    }
    return 0;
}
