#pragma once

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <string>
#include <vector>

namespace feint::core {

/// A compiled JSON Schema (draft 7) that documents can be checked against.
class JsonSchema {
  public:
    /// Parses a schema given as JSON text; throws std::invalid_argument if it is not one.
    explicit JsonSchema(const std::string& schema_text);
    ~JsonSchema();
    JsonSchema(const JsonSchema&) = delete;
    JsonSchema& operator=(const JsonSchema&) = delete;

    /// Every violation, each as "<json pointer>: <what is wrong>"; empty when the document
    /// conforms.
    std::vector<std::string> validate(const nlohmann::json& document) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace feint::core
