#include "lab/CheckCommand.h"

#include "motion/MotionLibraryFile.h"
#include "world/Scene.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace feint::lab {
namespace {

// Checks one file; throws the loader's error.
void checkFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw std::runtime_error(path + ": cannot be read");
    }
    std::stringstream text;
    text << in.rdbuf();
    // Invalid JSON or a number out of range: let the scene loader phrase it (with the line).
    const nlohmann::json doc = nlohmann::json::parse(text.str(), nullptr, false);
    if (doc.is_discarded()) {
        world::Scene::load(path);
        return;
    }
    if (doc.is_object() && doc.contains("format") && doc["format"] == "feint-motion-library") {
        motion::parseMotionLibrary(doc, path);
    } else {
        world::Scene::parse(doc, path);
    }
}

}  // namespace

int runCheck(const std::vector<std::string>& files, std::ostream& out, std::ostream& err) {
    int failures = 0;
    for (const std::string& file : files) {
        try {
            checkFile(file);
            out << "ok " << file << "\n";
        } catch (const std::exception& e) {
            // Loaders throw std::runtime_error subclasses; a library bug must not crash either.
            err << e.what() << "\n";
            ++failures;
        }
    }
    return failures == 0 ? 0 : 1;
}

void addCheckCommand(CLI::App& app) {
    auto files = std::make_shared<std::vector<std::string>>();
    CLI::App* check =
        app.add_subcommand("check", "Validate scene and motion library files (by content)");
    check->add_option("files", *files, "Files to check")->required();
    check->callback([files]() {
        const int code = runCheck(*files, std::cout, std::cerr);
        if (code != 0) {
            throw CLI::RuntimeError(code);
        }
    });
}

}  // namespace feint::lab
