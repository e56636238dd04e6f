#pragma once

// Runs the real `feint-lab run ... --quick` on a shipped experiment file and reads its JSON.

#include "TestPaths.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace feint::test {

/// The shipped experiment file of a name.
inline std::string experimentFile(const std::string& name) {
    return std::string(FEINT_SCENARIOS_DIR) + "/experiments/" + name + ".json";
}

/// Runs `feint-lab run FILE --quick --jobs N --motion-graph GRAPH --out TMP/TAG` and returns
/// the result document; throws when the program fails. The folder is the test process's own
/// (tests that run at once may run the same experiment), and is removed once read.
inline nlohmann::json runQuick(const std::string& name, int jobs = 2, const std::string& tag = "",
                               const std::string& graph = "thesis") {
    const std::filesystem::path out = std::filesystem::temp_directory_path() /
                                      ("feint-lab-trends-" + std::to_string(::getpid())) /
                                      (name + tag + "-" + graph + "-j" + std::to_string(jobs));
    std::filesystem::remove_all(out);
    const std::string command = std::string("\"") + FEINT_BIN_DIR + "/feint-lab\" run \"" +
                                experimentFile(name) + "\" --quick --quiet --jobs " +
                                std::to_string(jobs) + " --motion-graph " + graph + " --out \"" +
                                out.string() + "\" >/dev/null";
    if (std::system(command.c_str()) != 0) {
        throw std::runtime_error("failed: " + command);
    }
    nlohmann::json result;
    {
        std::ifstream in(out / (name + (graph == "thesis" ? "" : "." + graph) + ".json"));
        if (!in) {
            throw std::runtime_error("no result for " + name);
        }
        result = nlohmann::json::parse(in);
    }
    std::filesystem::remove_all(out.parent_path());
    return result;
}

}  // namespace feint::test
