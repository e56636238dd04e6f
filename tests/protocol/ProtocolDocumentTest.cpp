#include "TestPaths.h"

#include "ProtocolDocument.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

using feint::protocol::test::documentDrift;
using feint::protocol::test::parseProtocolDocument;
using feint::protocol::test::SchemaMessage;
using feint::protocol::test::schemaMessage;

namespace {

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    REQUIRE(in);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string document() {
    return readFile(std::string(FEINT_SOURCE_DIR) + "/protocol/README.md");
}

std::map<std::string, SchemaMessage> schemas() {
    std::map<std::string, SchemaMessage> out;
    const std::string suffix = ".schema.json";
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(FEINT_SOURCE_DIR) + "/protocol/schemas")) {
        const std::string name = entry.path().filename().string();
        if (name.size() > suffix.size() &&
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
            out[name.substr(0, name.size() - suffix.size())] =
                schemaMessage(nlohmann::json::parse(readFile(entry.path().string())));
        }
    }
    return out;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

bool has(const std::vector<std::string>& list, const std::string& item) {
    return std::find(list.begin(), list.end(), item) != list.end();
}

}  // namespace

TEST_CASE("the protocol document's message tables are the schemas' types and fields",
          "[protocol]") {
    const auto doc = parseProtocolDocument(document());
    for (const std::string& e : doc.errors) {
        FAIL_CHECK(e);
    }
    REQUIRE(doc.types.count("client to server") == 1);
    REQUIRE(doc.types.count("server to client") == 1);
    CHECK(doc.types.at("client to server").size() == 11);
    CHECK(doc.types.at("server to client").size() == 8);
    const auto all = schemas();
    CHECK(all.size() == 19);
    for (const std::string& d : documentDrift(doc, all)) {
        FAIL_CHECK(d);
    }
}

TEST_CASE("the protocol document check names each drift of the document or of a schema",
          "[protocol]") {
    const std::string text = document();
    auto all = schemas();
    REQUIRE(documentDrift(parseProtocolDocument(text), all).empty());

    const auto drift = [&](const std::string& changed) {
        return documentDrift(parseProtocolDocument(changed), all);
    };
    CHECK(drift(replaced(text, "; `token`?: token |", " |")) ==
          std::vector<std::string>{"hello.token: in the schema (optional), not in the document"});
    CHECK(drift(replaced(text, "`room`: ident; `name`?", "`room`?: ident; `name`?")) ==
          std::vector<std::string>{"hello.room: optional in the document, required in the schema"});
    CHECK(drift(replaced(text, "| `op_reset` | `token`; `room` | operator |\n", "")) ==
          std::vector<std::string>{"op_reset: a schema (client to server), not in the document"});
    CHECK(drift(replaced(text, "`vy`: view_yaw_rad", "`vy`: view_yaw_rad; `speed`: m/s")) ==
          std::vector<std::string>{"cmd.speed: in the document, not in the schema"});

    // A schema that changes alone drifts too.
    all["cmd"].fields["hold"] = true;
    CHECK(has(documentDrift(parseProtocolDocument(text), all),
              "cmd.hold: in the schema (optional), not in the document"));
    all["pong"].direction = "client to server";
    CHECK(has(documentDrift(parseProtocolDocument(text), all),
              "pong: the document has it server to client, the schema client to server"));

    // A row out of the tables' form is reported, not skipped.
    const auto loose = parseProtocolDocument(replaced(text, "`t`; `join`?", "`t`; lists `join`?"));
    REQUIRE(loose.errors.size() == 1);
    CHECK(loose.errors[0].find("events: the entry 'lists `join`?, `spawn`?") != std::string::npos);
}
