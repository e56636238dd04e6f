#pragma once

// The message tables of protocol/README.md, read as data, and their comparison with the
// message schemas (protocol/schemas/): the document is the contract, so either drifting from
// the other is a test failure.

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace feint::protocol::test {

/// A message type's fields by wire name (without "type"): true when the field is optional.
using MessageFields = std::map<std::string, bool>;

/// The two tables of message types ("client to server", "server to client").
struct ProtocolDocument {
    std::map<std::string, std::map<std::string, MessageFields>> types;  ///< direction -> type
    std::vector<std::string> errors;  ///< rows and entries not in the tables' form
};

/// Reads the tables under the "## Client to server" and "## Server to client" headings: each
/// row's first cell is the type in backticks; its second a list of entries separated by ';'
/// (outside brackets), each starting with one or more wire names in backticks separated by
/// ", ", a '?' after a name for an optional field, then nothing or ':' and what it means.
ProtocolDocument parseProtocolDocument(const std::string& markdown);

/// One message schema: its direction (from its title) and its fields.
struct SchemaMessage {
    std::string direction;
    MessageFields fields;
};

/// Reads a schema of protocol/schemas/ (title "TYPE (DIRECTION, protocol version 1)").
SchemaMessage schemaMessage(const nlohmann::json& schema);

/// Every difference between the document and the schemas (by type), one sentence each; empty
/// when they agree.
std::vector<std::string> documentDrift(const ProtocolDocument& document,
                                       const std::map<std::string, SchemaMessage>& schemas);

}  // namespace feint::protocol::test
