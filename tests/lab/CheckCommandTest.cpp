#include "TestPaths.h"

#include "lab/CheckCommand.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using Catch::Matchers::Contains;

namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / "feint-lab-check";
    std::filesystem::create_directories(dir);
    const auto path = dir / name;
    std::ofstream(path) << text;
    return path.string();
}

std::string scene(const std::string& name) {
    return std::string(FEINT_SCENARIOS_DIR) + "/scenes/" + name + ".json";
}

}  // namespace

TEST_CASE("feint-lab check: good scenes print ok and exit 0") {
    std::ostringstream out;
    std::ostringstream err;
    const int code = feint::lab::runCheck({scene("arena"), scene("maze")}, out, err);
    CHECK(code == 0);
    CHECK(out.str() == "ok " + scene("arena") + "\nok " + scene("maze") + "\n");
    CHECK(err.str().empty());
}

TEST_CASE("feint-lab check: a bad scene is reported with file, object and field, exit 1") {
    nlohmann::json doc = nlohmann::json::parse(std::ifstream(scene("house")));
    doc["objects"][0]["boxes"][3]["max"][0] = -100.0;
    const std::string bad = writeTemp("bad_house.json", doc.dump());
    std::ostringstream out;
    std::ostringstream err;
    const int code = feint::lab::runCheck({scene("arena"), bad}, out, err);
    CHECK(code == 1);
    CHECK(out.str() == "ok " + scene("arena") + "\n");
    CHECK_THAT(err.str(), Contains(bad));
    CHECK_THAT(err.str(), Contains("object 'house' (/objects/0)"));
    CHECK_THAT(err.str(), Contains("field 'boxes[3].max[0]'"));
}

TEST_CASE("feint-lab check: a motion library is told by its format and checked as one") {
    nlohmann::json lib = {{"format", "feint-motion-library"}, {"version", 1}, {"clips", 3}};
    const std::string path = writeTemp("bad_library.json", lib.dump());
    std::ostringstream out;
    std::ostringstream err;
    CHECK(feint::lab::runCheck({path}, out, err) == 1);
    CHECK_THAT(err.str(), Contains(path));
    CHECK_THAT(err.str(), Contains("motion library schema"));
    // Not JSON at all: the line is named.
    const std::string junk = writeTemp("junk.json", "{\n\n  oops\n}");
    std::ostringstream out2;
    std::ostringstream err2;
    CHECK(feint::lab::runCheck({junk, "no-such-file.json"}, out2, err2) == 1);
    CHECK_THAT(err2.str(), Contains("line 3"));
    CHECK_THAT(err2.str(), Contains("no-such-file.json: cannot be read"));
}
