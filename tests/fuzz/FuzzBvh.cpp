// libFuzzer target: the BVH importer on any file content: motion::parseBvh (the text), then,
// when the hierarchy has the joints of the CMU name map, importBvh (retargeting and resampling
// to 30 fps). Bad input must end in a BvhError; any other exception escaping, a crash, a leak
// or a hang is a finding.
#include "TestPaths.h"

#include "motion/BvhError.h"
#include "motion/BvhImporter.h"
#include "motion/BvhParser.h"
#include "motion/BvhSkeletonMap.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

using namespace feint::motion;

namespace {

const BvhSkeletonMap& cmuMap() {
    static const BvhSkeletonMap map =
        loadBvhSkeletonMap(FEINT_SCENARIOS_DIR "/motions/bvh-maps/cmu-3dsmax.json");
    return map;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    BvhFile file;
    try {
        file = parseBvh(text, "fuzz.bvh");
    } catch (const BvhError&) {
        return 0;
    }
    if (file.jointIndex(cmuMap().parts[0].joint) < 0) {
        return 0;
    }
    try {
        (void)importBvh(file, cmuMap(), BvhImportSettings{}, "fuzz.bvh");
    } catch (const BvhError&) {
    }
    return 0;
}
