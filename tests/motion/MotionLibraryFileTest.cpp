// Bad library files: each error names the clip and the field, and nothing is loaded.

#include "TinyLibrary.h"
#include "motion/MotionLibraryFile.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <limits>
#include <string>

using namespace feint::motion;

namespace {

nlohmann::json tinyDocument() {
    return motionLibraryToJson(test::tinyLibrary(), "test");
}

std::string errorOf(const nlohmann::json& doc) {
    try {
        parseMotionLibrary(doc, "bad.json");
    } catch (const MotionLibraryError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("MotionLibraryFile: a good document loads and round-trips") {
    const MotionLibrary lib = parseMotionLibrary(tinyDocument(), "good.json");
    REQUIRE(lib.clips().size() == 2);
    CHECK(lib.clip(2).frames[3].root.z == Approx(0.6f));
    CHECK(motionLibraryToJson(lib, "test") == tinyDocument());
}

TEST_CASE("MotionLibraryFile: a knockout clip's flag is read, written, and left out when false") {
    nlohmann::json doc = tinyDocument();
    CHECK_FALSE(doc["clips"][0].contains("knockout"));
    doc["clips"].push_back(doc["clips"][1]);
    doc["clips"][2]["id"] = 3;
    doc["clips"][2]["name"] = "down";
    doc["clips"][2]["next"] = {3};
    doc["clips"][2]["knockout"] = true;
    const MotionLibrary lib = parseMotionLibrary(doc, "good.json");
    CHECK_FALSE(lib.clip(2).knockout);
    CHECK(lib.clip(3).knockout);
    CHECK(motionLibraryToJson(lib, "test") == doc);
    // The schema wants a boolean; the library's rules name the clip and the field.
    doc["clips"][2]["knockout"] = "yes";
    std::string e = errorOf(doc);
    CHECK(e.find("clip 3 (down)") != std::string::npos);
    CHECK(e.find("/clips/2/knockout") != std::string::npos);
    doc["clips"][2]["knockout"] = true;
    doc["clips"][0]["next"] = {2, 3};
    e = errorOf(doc);
    CHECK(e.find("bad.json: clip 1 (one), field 'next': clip 3 (down) is a knockout clip") == 0);
}

TEST_CASE("MotionLibraryFile: an unknown successor id") {
    nlohmann::json doc = tinyDocument();
    doc["clips"][1]["next"] = {1, 7};
    const std::string e = errorOf(doc);
    CHECK(e.find("bad.json") == 0);
    CHECK(e.find("clip 2 (two)") != std::string::npos);
    CHECK(e.find("'next'") != std::string::npos);
    CHECK(e.find("7") != std::string::npos);
}

TEST_CASE("MotionLibraryFile: a frame count that does not match the poses") {
    nlohmann::json doc = tinyDocument();
    doc["clips"][0]["frames"] = 6;
    const std::string e = errorOf(doc);
    CHECK(e.find("bad.json") == 0);
    CHECK(e.find("clip 1 (one)") != std::string::npos);
    CHECK(e.find("'frames'") != std::string::npos);
}

TEST_CASE("MotionLibraryFile: a non-unit quaternion and a non-finite number") {
    nlohmann::json doc = tinyDocument();
    doc["clips"][1]["poses"][2][3] = 2.0;  // the pelvis quaternion's w
    std::string e = errorOf(doc);
    CHECK(e.find("clip 2 (two)") != std::string::npos);
    CHECK(e.find("poses[2]") != std::string::npos);
    CHECK(e.find("unit quaternion") != std::string::npos);

    doc = tinyDocument();
    doc["clips"][0]["poses"][1][2] = 1e39;  // beyond float: infinite once read
    e = errorOf(doc);
    CHECK(e.find("clip 1 (one)") != std::string::npos);
    CHECK(e.find("poses[1]") != std::string::npos);
    CHECK(e.find("not finite") != std::string::npos);

    doc = tinyDocument();
    doc["clips"][0]["poses"][1][2] = "NaN";
    e = errorOf(doc);
    CHECK(e.find("clip 1 (one)") != std::string::npos);
    CHECK(e.find("/clips/0/poses/1/2") != std::string::npos);
}

TEST_CASE("MotionLibraryFile: a missing field") {
    nlohmann::json doc = tinyDocument();
    doc["clips"][1].erase("preference");
    const std::string e = errorOf(doc);
    CHECK(e.find("bad.json") == 0);
    CHECK(e.find("clip 2 (two)") != std::string::npos);
    CHECK(e.find("preference") != std::string::npos);
}

TEST_CASE("MotionLibraryFile: files that cannot be read or parsed") {
    CHECK_THROWS_AS(loadMotionLibrary("no-such-folder/library.json"), MotionLibraryError);
}
