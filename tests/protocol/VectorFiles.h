#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace feint::protocol::test {

/// The vectors of protocol/vectors/<file> (an array of {name, encoded, decoded, valid, error}).
nlohmann::json loadVectors(const std::string& file);

/// The bytes of a base64 text (standard alphabet, with padding).
std::string base64Decode(const std::string& text);

/// Whether two meanings are equal, numbers within `tolerance` (absolute, or relative above 1).
bool sameMeaning(const nlohmann::json& a, const nlohmann::json& b, double tolerance = 0.0);

}  // namespace feint::protocol::test
