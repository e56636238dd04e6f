#pragma once

namespace CLI {
class App;
}

namespace feint::lab {

/// Adds the `variant SCENE --seed N` subcommand: prints the scene variant (world::sceneVariant)
/// that a scene_variants run of that seed plays, as a scene file any tool can load.
void addVariantCommand(CLI::App& app);

}  // namespace feint::lab
