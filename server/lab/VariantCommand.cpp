#include "lab/VariantCommand.h"

#include "world/Scene.h"
#include "world/SceneVariant.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

namespace feint::lab {

void addVariantCommand(CLI::App& app) {
    struct Args {
        std::string scene;
        std::uint32_t seed = 0;
    };
    auto args = std::make_shared<Args>();
    CLI::App* variant = app.add_subcommand(
        "variant", "Print the variant of a scene that a run of a seed plays (a scene file)");
    variant->add_option("scene", args->scene, "Scene file (scenarios/scenes/NAME.json)")
        ->required()
        ->check(CLI::ExistingFile);
    variant
        ->add_option("--seed", args->seed,
                     "Seed of the run (an experiment's repeat r of seed S plays S*1000+r)")
        ->required();
    variant->callback([args]() {
        // The file is validated first, so that an error names what is wrong with it.
        try {
            const nlohmann::json doc = world::Scene::readDocument(args->scene);
            world::Scene::parse(doc, args->scene);
            const nlohmann::json out = world::sceneVariant(doc, args->seed);
            world::Scene::parse(out, args->scene + " (variant)");
            std::cout << out.dump(2) << "\n";
        } catch (const std::exception& e) {
            std::cerr << "feint-lab variant: " << e.what() << "\n";
            throw CLI::RuntimeError(1);
        }
    });
}

}  // namespace feint::lab
