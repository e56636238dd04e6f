#include "world/Scene.h"

#include "WorldFixture.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using Catch::Matchers::Contains;
using feint::world::Scene;
using feint::world::SceneError;

namespace {

// Writes text to a fresh file under the temp directory and returns its path.
std::string writeTemp(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / "feint-scene-errors";
    std::filesystem::create_directories(dir);
    const auto path = dir / name;
    std::ofstream(path) << text;
    return path.string();
}

// The message of the SceneError that loading a document throws.
std::string errorOf(const nlohmann::json& doc, const std::string& name) {
    const std::string path = writeTemp(name, doc.dump(2));
    try {
        Scene::load(path);
    } catch (const SceneError& e) {
        return e.what();
    }
    FAIL("no error for " << name);
    return {};
}

nlohmann::json withTable() {
    nlohmann::json doc = feint::test::minimalSceneDocument();
    doc["objects"].push_back(
        feint::test::staticObject("wall", {{-1.0f, 0.0f, 3.0f}, {1.0f, 2.0f, 3.2f}}));
    doc["objects"].push_back(
        feint::test::staticObject("table", {{-1.0f, 0.0f, 5.0f}, {1.0f, 0.8f, 6.0f}}));
    return doc;
}

}  // namespace

TEST_CASE("Scene errors: bad JSON names the file and the line") {
    const std::string path =
        writeTemp("bad_json.json", "{\n  \"format\": \"feint-scene\",\n  \"version\": 1,,\n}\n");
    try {
        Scene::load(path);
        FAIL("loaded");
    } catch (const SceneError& e) {
        CHECK_THAT(e.what(), Contains(path));
        CHECK_THAT(e.what(), Contains("line 3"));
    }
}

TEST_CASE("Scene errors: a schema violation names the object and the field path") {
    nlohmann::json doc = withTable();
    doc["objects"][1]["boxes"][0]["max"] = {1.0, "high", 6.0};
    const std::string e = errorOf(doc, "schema.json");
    CHECK_THAT(e, Contains("schema.json"));
    CHECK_THAT(e, Contains("object 'table' (/objects/1)"));
    CHECK_THAT(e, Contains("field 'boxes/0/max/1'"));
    // A missing required field, and an unknown one.
    nlohmann::json doc2 = withTable();
    doc2["objects"][0].erase("boxes");
    doc2["spawns"][0]["colour"] = "red";
    const std::string e2 = errorOf(doc2, "schema2.json");
    CHECK_THAT(e2, Contains("object 'wall' (/objects/0)"));
    CHECK_THAT(e2, Contains("boxes"));
    CHECK_THAT(e2, Contains("spawn 'start' (/spawns/0)"));
    CHECK_THAT(e2, Contains("colour"));
}

TEST_CASE("Scene errors: numbers too large for a double name the line") {
    const std::string text = withTable().dump(2);
    const std::string broken =
        text.substr(0, text.rfind("6.0")) + "1e999" + text.substr(text.rfind("6.0") + 3);
    const std::string path = writeTemp("overflow.json", broken);
    try {
        Scene::load(path);
        FAIL("loaded");
    } catch (const SceneError& e) {
        CHECK_THAT(e.what(), Contains(path));
        CHECK_THAT(e.what(), Contains("1e999"));
        CHECK_THAT(e.what(), Contains("line"));
    }
}

TEST_CASE("Scene errors: huge and non-finite numbers name the object and the field") {
    nlohmann::json doc = withTable();
    doc["objects"][1]["boxes"][0]["max"][1] = 1e300;
    const std::string e = errorOf(doc, "huge.json");
    CHECK_THAT(e, Contains("huge.json"));
    CHECK_THAT(e, Contains("object 'table' (/objects/1)"));
    CHECK_THAT(e, Contains("field 'boxes[0].max[1]'"));
    CHECK_THAT(e, Contains("out of range"));
    // NaN cannot be written in JSON, but a document built in code can hold one.
    nlohmann::json nan_doc = withTable();
    nan_doc["spawns"][0]["position"][0] = std::nan("");
    try {
        Scene::parse(nan_doc, "built-in");
        FAIL("parsed");
    } catch (const SceneError& err) {
        CHECK_THAT(err.what(), Contains("built-in"));
        CHECK_THAT(err.what(), Contains("spawn 'start' (/spawns/0)"));
        CHECK_THAT(err.what(), Contains("field 'position[0]'"));
        CHECK_THAT(err.what(), Contains("not a finite number"));
    }
}

TEST_CASE("Scene errors: a negative or zero extent names the object and the field") {
    nlohmann::json doc = withTable();
    doc["objects"][1]["boxes"][0]["max"][2] = 4.0;  // min z is 5
    const std::string e = errorOf(doc, "extent.json");
    CHECK_THAT(e, Contains("extent.json"));
    CHECK_THAT(e, Contains("object 'table' (/objects/1)"));
    CHECK_THAT(e, Contains("field 'boxes[0].max[2]'"));
    CHECK_THAT(e, Contains("extent"));
    nlohmann::json flat = withTable();
    flat["objects"][0]["boxes"][0]["max"][1] = 0.0;  // min y is 0
    CHECK_THAT(errorOf(flat, "flat.json"),
               Contains("object 'wall' (/objects/0), field 'boxes[0].max[1]'"));
}

TEST_CASE("Scene errors: an unknown object kind names the object and the field") {
    nlohmann::json doc = withTable();
    doc["objects"][1]["kind"] = "floating";
    const std::string e = errorOf(doc, "kind.json");
    CHECK_THAT(e, Contains("kind.json"));
    CHECK_THAT(e, Contains("object 'table' (/objects/1), field 'kind'"));
    CHECK_THAT(e, Contains("unknown object kind 'floating'"));
    // Fields of another kind, and missing fields of the kind.
    nlohmann::json doc2 = withTable();
    doc2["objects"][0]["pivot"] = {0, 0};
    CHECK_THAT(errorOf(doc2, "pivot.json"), Contains("object 'wall' (/objects/0), field 'pivot'"));
    nlohmann::json doc3 = withTable();
    doc3["objects"][0]["kind"] = "rotating";
    CHECK_THAT(errorOf(doc3, "rate.json"), Contains("object 'wall' (/objects/0), field 'pivot'"));
}

TEST_CASE("Scene errors: duplicate names name both entries") {
    nlohmann::json doc = withTable();
    doc["objects"][1]["name"] = "wall";
    const std::string e = errorOf(doc, "dup.json");
    CHECK_THAT(e, Contains("dup.json"));
    CHECK_THAT(e, Contains("object 'wall' (/objects/1), field 'name'"));
    CHECK_THAT(e, Contains("duplicate"));
    CHECK_THAT(e, Contains("/objects/0"));
    nlohmann::json parts = withTable();
    parts["objects"][1]["boxes"].push_back(parts["objects"][1]["boxes"][0]);
    CHECK_THAT(errorOf(parts, "dup_part.json"),
               Contains("object 'table' (/objects/1), field 'boxes[1].part'"));
    nlohmann::json spawns = withTable();
    spawns["spawns"].push_back(spawns["spawns"][0]);
    CHECK_THAT(errorOf(spawns, "dup_spawn.json"),
               Contains("spawn 'start' (/spawns/1), field 'name'"));
}

TEST_CASE("Scene errors: nothing loads half, and a good document loads") {
    nlohmann::json doc = withTable();
    CHECK_NOTHROW(Scene::parse(doc, "good"));
    // The error is in the last entry; the whole load fails (no partial scene is returned).
    doc["spawns"].push_back({{"name", "late"}, {"position", {0, 1e9}}});
    CHECK_THROWS_AS(Scene::parse(doc, "late error"), SceneError);
    CHECK_THROWS_WITH(Scene::load("no-such-folder/scene.json"), Contains("cannot be read"));
}
