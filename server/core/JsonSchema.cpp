#include "core/JsonSchema.h"

#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include <stdexcept>

namespace feint::core {

struct JsonSchema::Impl {
    valijson::Schema schema;
};

JsonSchema::JsonSchema(const std::string& schema_text) : m_impl(std::make_unique<Impl>()) {
    const nlohmann::json doc = nlohmann::json::parse(schema_text, nullptr, false);
    if (doc.is_discarded()) {
        throw std::invalid_argument("schema is not valid JSON");
    }
    valijson::SchemaParser parser;
    valijson::adapters::NlohmannJsonAdapter adapter(doc);
    parser.populateSchema(adapter, m_impl->schema);
}

JsonSchema::~JsonSchema() = default;

std::vector<std::string> JsonSchema::validate(const nlohmann::json& document) const {
    valijson::Validator validator;
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter adapter(document);
    std::vector<std::string> errors;
    if (validator.validate(m_impl->schema, adapter, &results)) {
        return errors;
    }
    valijson::ValidationResults::Error error;
    while (results.popError(error)) {
        // The context is "<root>", then "[3]" or "[\"name\"]" steps: turn it into a pointer.
        std::string pointer;
        for (std::size_t i = 1; i < error.context.size(); ++i) {
            std::string step = error.context[i];
            if (step.size() >= 2 && step.front() == '[' && step.back() == ']') {
                step = step.substr(1, step.size() - 2);
            }
            if (step.size() >= 2 && step.front() == '"' && step.back() == '"') {
                step = step.substr(1, step.size() - 2);
            }
            pointer += "/" + step;
        }
        errors.push_back((pointer.empty() ? "/" : pointer) + ": " + error.description);
    }
    return errors;
}

}  // namespace feint::core
