#include "TestPaths.h"

#include "VectorFiles.h"
#include "core/JsonSchema.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

using feint::core::JsonSchema;
using feint::protocol::test::loadVectors;

namespace {

const JsonSchema* schemaFor(const std::string& type) {
    static std::map<std::string, std::unique_ptr<JsonSchema>> schemas;
    auto it = schemas.find(type);
    if (it == schemas.end()) {
        std::ifstream in(std::string(FEINT_SOURCE_DIR) + "/protocol/schemas/" + type +
                         ".schema.json");
        if (!in)
            return nullptr;
        std::stringstream text;
        text << in.rdbuf();
        it = schemas.emplace(type, std::make_unique<JsonSchema>(text.str())).first;
    }
    return it->second.get();
}

// JSON Schema counts 14.0 as an integer, valijson does not: write integral numbers as integers.
nlohmann::json integralAsIntegers(const nlohmann::json& value) {
    if (value.is_number_float()) {
        const double d = value.get<double>();
        if (std::floor(d) == d && std::fabs(d) < 9e15)
            return static_cast<std::int64_t>(d);
        return value;
    }
    nlohmann::json out = value;
    if (value.is_structured()) {
        for (auto it = out.begin(); it != out.end(); ++it)
            *it = integralAsIntegers(*it);
    }
    return out;
}

}  // namespace

// The schemas document the wire; the decoders implement the same rules. Valid vectors conform
// to their message's schema, and invalid ones whose error is a single-field rule do not.
TEST_CASE("the message schemas agree with the vectors", "[protocol]") {
    int checked_valid = 0;
    int checked_invalid = 0;
    for (const char* file : {"client.json", "server.json"}) {
        for (const auto& vector : loadVectors(file)) {
            INFO(file << ": " << vector["name"].get<std::string>());
            const auto document = integralAsIntegers(
                nlohmann::json::parse(vector["encoded"].get<std::string>(), nullptr, false));
            if (document.is_discarded() || !document.is_object() || !document.contains("type") ||
                !document["type"].is_string())
                continue;
            const JsonSchema* schema = schemaFor(document["type"].get<std::string>());
            if (vector["valid"].get<bool>()) {
                REQUIRE(schema != nullptr);
                const auto errors = schema->validate(document);
                INFO((errors.empty() ? "" : errors.front()));
                CHECK(errors.empty());
                ++checked_valid;
                continue;
            }
            const std::string code = vector["error"]["code"].get<std::string>();
            const bool single_field = code == "missing_field" || code == "wrong_type" ||
                                      code == "out_of_range" || code == "unknown_field";
            const std::string field = vector["error"]["field"].get<std::string>();
            // Cross-field rules (README.md) are beyond a schema.
            const bool cross_field =
                field == "/token" || field == "/total" || field.rfind("/end/", 0) == 0 ||
                field.rfind("/best", 0) == 0 || field == "/part" ||
                (field == "/parts" && code == "missing_field") ||
                ((field == "/rnd" || field == "/rend") && code == "missing_field");
            if (!schema || !single_field || cross_field)
                continue;
            CHECK_FALSE(schema->validate(document).empty());
            ++checked_invalid;
        }
    }
    CHECK(checked_valid > 25);
    CHECK(checked_invalid > 20);
}
