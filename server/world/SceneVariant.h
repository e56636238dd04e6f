#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>

namespace feint::world {

/// How far a scene variant may move, and what it may add.
struct SceneVariantRanges {
    float lateral_m = 1.5f;  ///< every obstacle moved across the line by up to this, either way
    float forward_m = 0.5f;  ///< and along it by up to this
    int max_crates = 2;      ///< crates strewn on the way in (0 to this many)
    float crate_clearance_m = 1.0f;  ///< the least room between a crate and any other box
};

/// A variant of one of the thesis' scenes (a scene document), drawn from a seed: mirrored
/// about the line the avatar walks (half the time), every obstacle moved across and along the
/// line together (a gap may end up anywhere within `lateral_m` of the line; the walls that run
/// to the field's edges are cut at them), and a few crates, 0.3-0.6 m across and 0.4-0.8 m
/// tall, between the start and the obstacles, with room around each to walk by. Spawns and
/// goals stay. The same document and seed give the same variant. Static and rotating objects
/// only: throws std::invalid_argument naming an object of another kind.
nlohmann::json sceneVariant(const nlohmann::json& scene, std::uint32_t seed,
                            const SceneVariantRanges& ranges = {});

}  // namespace feint::world
