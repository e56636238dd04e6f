// The shared pose vectors (protocol/vectors/segment-poses.json) are what every pose evaluator
// must reproduce; the C++ one passes them here, the browser's in web/'s tests.
#include "TestPaths.h"

#include "motion/MotionLibraryFile.h"
#include "motion/PoseVectors.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

using namespace feint::motion;

TEST_CASE("Pose vectors: the committed file matches the C++ evaluation") {
    const MotionLibrary library =
        loadMotionLibrary(std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json");
    std::ifstream in(std::string(FEINT_SOURCE_DIR) + "/protocol/vectors/segment-poses.json");
    REQUIRE(in);
    const nlohmann::json doc = nlohmann::json::parse(in);
    REQUIRE(doc["cases"].size() >= 10);
    const double tol = doc["tolerance"]["position_m"].get<double>();
    for (const nlohmann::json& c : doc["cases"]) {
        PoseVectorCase pc;
        pc.name = c["name"].get<std::string>();
        pc.time_s = c["time_s"].get<double>();
        for (const nlohmann::json& s : c["segments"]) {
            pc.segments.push_back(
                {s["clip"].get<int>(),
                 s["start_time_s"].get<double>(),
                 {{s["x"].get<float>(), s["z"].get<float>()}, s["yaw"].get<float>()}});
        }
        const nlohmann::json got = evaluatePoseVector(library, pc);
        INFO(pc.name);
        REQUIRE(got.size() == 16);
        for (std::size_t p = 0; p < 16; ++p) {
            for (int k = 0; k < 3; ++k) {
                CHECK(std::fabs(got[p]["position"][k].get<double>() -
                                c["parts"][p]["position"][k].get<double>()) <= tol);
            }
            for (int k = 0; k < 4; ++k) {
                CHECK(std::fabs(got[p]["rotation"][k].get<double>() -
                                c["parts"][p]["rotation"][k].get<double>()) <= tol);
            }
        }
    }
}

TEST_CASE("Pose vectors: the mismatched 1 -> 3 blend differs from the next clip alone") {
    const MotionLibrary library =
        loadMotionLibrary(std::string(FEINT_SCENARIOS_DIR) + "/motions/default.json");
    for (const PoseVectorCase& c : standardPoseVectorCases(library)) {
        // The walk clips share their overlap frames (a seamless blend); 1 -> 3 does not.
        if (c.segments.size() != 2 || c.name.find("mismatched") == std::string::npos) {
            continue;
        }
        PoseVectorCase only_current = c;
        only_current.segments.erase(only_current.segments.begin());
        const nlohmann::json blended = evaluatePoseVector(library, c);
        const nlohmann::json alone = evaluatePoseVector(library, only_current);
        double diff = 0.0;
        for (std::size_t p = 0; p < 16; ++p) {
            for (int k = 0; k < 3; ++k) {
                diff = std::max(diff, std::fabs(blended[p]["position"][k].get<double>() -
                                                alone[p]["position"][k].get<double>()));
            }
        }
        INFO(c.name);
        CHECK(diff > 1e-4);  // the previous clip still weighs in
    }
}
