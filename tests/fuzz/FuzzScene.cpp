// libFuzzer target: the scene loader, world::Scene::load, on any file content: the JSON parse,
// the schema check and the semantic checks. Bad input must end in a SceneError (naming the
// file); any other exception escaping, a crash or a leak is a finding.
#include "FuzzInputFile.h"
#include "world/Scene.h"
#include "world/SceneError.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static feint::fuzz::FuzzInputFile file(".json");
    try {
        const feint::world::Scene scene = feint::world::Scene::load(file.write(data, size));
        // A scene that loads answers its queries: a probe box at the field's centre, a segment
        // across the field's diagonal at t = 1 s.
        const feint::world::FieldBounds& bounds = scene.bounds();
        const glm::vec2 centre = 0.5f * (bounds.min + bounds.max);
        const auto probe =
            feint::motion::Aabb::fromCenterHalf({centre.x, 1.0f, centre.y}, {0.5f, 1.0f, 0.5f});
        (void)scene.overlapsStatic(probe);
        (void)scene.overlapsMoving(probe, 1.0);
        (void)scene.mayOverlapMoving(probe);
        (void)scene.firstContact({bounds.min.x, 1.0f, bounds.min.y},
                                 {bounds.max.x, 1.0f, bounds.max.y}, 1.0);
    } catch (const feint::world::SceneError&) {
    }
    return 0;
}
