#include "ProtocolDocument.h"

#include <sstream>

namespace feint::protocol::test {
namespace {

std::string trim(const std::string& s) {
    const std::size_t b = s.find_first_not_of(" \t");
    const std::size_t e = s.find_last_not_of(" \t");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<std::string> cells(const std::string& row) {
    std::vector<std::string> out;
    std::string inner = trim(row);
    inner = inner.substr(1, inner.size() - (inner.back() == '|' ? 2 : 1));
    std::size_t start = 0;
    for (std::size_t at = inner.find(" | "); at != std::string::npos;
         at = inner.find(" | ", start)) {
        out.push_back(trim(inner.substr(start, at - start)));
        start = at + 3;
    }
    out.push_back(trim(inner.substr(start)));
    return out;
}

/// The entries of a fields cell: split at ';' outside (), [] and backticks.
std::vector<std::string> entries(const std::string& cell) {
    std::vector<std::string> out;
    int depth = 0;
    bool code = false;
    std::string current;
    for (char c : cell) {
        if (c == '`') {
            code = !code;
        } else if (!code && (c == '(' || c == '[')) {
            ++depth;
        } else if (!code && (c == ')' || c == ']')) {
            --depth;
        } else if (!code && depth == 0 && c == ';') {
            out.push_back(trim(current));
            current.clear();
            continue;
        }
        current += c;
    }
    if (!trim(current).empty()) {
        out.push_back(trim(current));
    }
    return out;
}

/// The wire names an entry starts with, or an error.
bool namesOf(const std::string& entry, MessageFields& fields, std::string& error) {
    std::size_t i = 0;
    for (;;) {
        if (i >= entry.size() || entry[i] != '`') {
            error = "does not start with a wire name in backticks";
            return false;
        }
        const std::size_t close = entry.find('`', i + 1);
        if (close == std::string::npos || close == i + 1) {
            error = "has an unclosed or empty wire name";
            return false;
        }
        const std::string name = entry.substr(i + 1, close - i - 1);
        i = close + 1;
        const bool optional = i < entry.size() && entry[i] == '?';
        if (optional) {
            ++i;
        }
        if (!fields.emplace(name, optional).second) {
            error = "lists `" + name + "` twice";
            return false;
        }
        if (entry.compare(i, 3, ", `") == 0) {
            i += 2;
            continue;
        }
        break;
    }
    if (i < entry.size() && entry[i] != ':') {
        error = "has neither ':' nor ', `' after its wire names";
        return false;
    }
    return true;
}

std::string describe(bool optional) {
    return optional ? "optional" : "required";
}

}  // namespace

ProtocolDocument parseProtocolDocument(const std::string& markdown) {
    ProtocolDocument doc;
    std::istringstream in(markdown);
    std::string line;
    std::string direction;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.rfind("## ", 0) == 0) {
            const std::string heading = line.substr(3);
            direction = heading == "Client to server"   ? "client to server"
                        : heading == "Server to client" ? "server to client"
                                                        : "";
            continue;
        }
        if (direction.empty() || line.rfind("| `", 0) != 0) {
            continue;
        }
        const std::string where = "line " + std::to_string(line_no) + ": ";
        const std::vector<std::string> row = cells(line);
        const std::string& type_cell = row[0];
        if (row.size() < 2 || type_cell.size() < 3 || type_cell.back() != '`' ||
            type_cell.find('`', 1) != type_cell.size() - 1) {
            doc.errors.push_back(where + "the first cell is not one type in backticks");
            continue;
        }
        const std::string type = type_cell.substr(1, type_cell.size() - 2);
        MessageFields fields;
        for (const std::string& entry : entries(row[1])) {
            std::string error;
            if (!namesOf(entry, fields, error)) {
                doc.errors.push_back(where + type + ": the entry '" + entry + "' " + error);
            }
        }
        if (!doc.types[direction].emplace(type, fields).second) {
            doc.errors.push_back(where + type + " has a row already");
        }
    }
    return doc;
}

SchemaMessage schemaMessage(const nlohmann::json& schema) {
    SchemaMessage m;
    const std::string title = schema.value("title", "");
    const std::size_t open = title.find('(');
    const std::size_t comma = title.find(',', open);
    if (open != std::string::npos && comma != std::string::npos) {
        m.direction = title.substr(open + 1, comma - open - 1);
    }
    const nlohmann::json required = schema.value("required", nlohmann::json::array());
    for (const auto& [name, property] : schema.at("properties").items()) {
        if (name == "type") {
            continue;
        }
        bool is_required = false;
        for (const nlohmann::json& r : required) {
            is_required = is_required || r == name;
        }
        m.fields[name] = !is_required;
    }
    return m;
}

std::vector<std::string> documentDrift(const ProtocolDocument& document,
                                       const std::map<std::string, SchemaMessage>& schemas) {
    std::vector<std::string> drift;
    std::map<std::string, std::string> documented;  // type -> direction
    for (const auto& [direction, types] : document.types) {
        for (const auto& [type, fields] : types) {
            documented[type] = direction;
            auto it = schemas.find(type);
            if (it == schemas.end()) {
                drift.push_back(type + ": in the document (" + direction + "), no schema");
                continue;
            }
            const SchemaMessage& schema = it->second;
            if (schema.direction != direction) {
                drift.push_back(type + ": the document has it " + direction + ", the schema " +
                                schema.direction);
            }
            for (const auto& [name, optional] : fields) {
                auto f = schema.fields.find(name);
                if (f == schema.fields.end()) {
                    drift.push_back(type + "." + name + ": in the document, not in the schema");
                } else if (f->second != optional) {
                    drift.push_back(type + "." + name + ": " + describe(optional) +
                                    " in the document, " + describe(f->second) + " in the schema");
                }
            }
            for (const auto& [name, optional] : schema.fields) {
                if (fields.count(name) == 0) {
                    drift.push_back(type + "." + name + ": in the schema (" + describe(optional) +
                                    "), not in the document");
                }
            }
        }
    }
    for (const auto& [type, schema] : schemas) {
        if (documented.count(type) == 0) {
            drift.push_back(type + ": a schema (" + schema.direction + "), not in the document");
        }
    }
    return drift;
}

}  // namespace feint::protocol::test
