#include "protocol/JsonCodec.h"

#include "FieldReader.h"
#include "MeaningWriter.h"
#include "MessageFields.h"
#include "TextWriter.h"

#include <nlohmann/json.hpp>

#include <exception>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

namespace feint::protocol {
namespace {

using detail::FieldReader;
using detail::Fields;
using detail::MeaningWriter;
using detail::Pointer;
using detail::TextWriter;

std::string indexPath(const char* list, std::size_t i, const char* field = nullptr) {
    std::string path = std::string("/") + list + "/" + std::to_string(i);
    if (field)
        path += std::string("/") + field;
    return path;
}

// Checks that need more than one field at a time; wire paths.
std::optional<ProtocolError> semanticCheck(const Hello& m) {
    if (m.role == Role::Operator && !m.token) {
        return ProtocolError{"missing_field", "the operator role needs a token", "/token"};
    }
    return std::nullopt;
}

std::optional<ProtocolError> semanticCheck(const Welcome& m) {
    for (int axis = 0; axis < 3; ++axis) {
        if (!(m.bounds_min_m[axis] < m.bounds_max_m[axis])) {
            return ProtocolError{"bad_value", "bounds must have min < max on every axis",
                                 "/bmax/" + std::to_string(axis)};
        }
    }
    return std::nullopt;
}

// A round's number and end come together (events and keyframes).
template <class M>
std::optional<ProtocolError> roundCheck(const M& m) {
    if (m.round.has_value() != m.round_end_ms.has_value()) {
        return ProtocolError{"missing_field", "a round gives both rnd and rend",
                             m.round ? "/rend" : "/rnd"};
    }
    return std::nullopt;
}

std::optional<ProtocolError> semanticCheck(const Events& m) {
    for (std::size_t i = 0; i < m.ended.size(); ++i) {
        const RocketEnded& e = m.ended[i];
        if (e.outcome == RocketOutcome::Hit) {
            if (!e.avatar)
                return ProtocolError{"missing_field", "a hit names the avatar",
                                     indexPath("end", i, "a")};
            if (!e.part)
                return ProtocolError{"missing_field", "a hit names the body part",
                                     indexPath("end", i, "part")};
            if (!e.damage)
                return ProtocolError{"missing_field", "a hit gives the damage",
                                     indexPath("end", i, "dmg")};
        } else {
            const char* extra = e.avatar ? "a" : e.part ? "part" : e.damage ? "dmg" : nullptr;
            if (extra) {
                return ProtocolError{"bad_value", "only a hit has an avatar, part and damage",
                                     indexPath("end", i, extra)};
            }
        }
    }
    return roundCheck(m);
}

std::optional<ProtocolError> semanticCheck(const Keyframe& m) {
    if (m.part.has_value() != m.parts.has_value()) {
        return ProtocolError{"missing_field", "a split keyframe gives both part and parts",
                             m.part ? "/parts" : "/part"};
    }
    if (m.part && *m.part >= *m.parts) {
        return ProtocolError{"bad_value", "part must be less than parts", "/part"};
    }
    return roundCheck(m);
}

std::optional<ProtocolError> semanticCheck(const TreeDebug& m) {
    if (m.nodes.size() > static_cast<std::size_t>(m.total_nodes)) {
        return ProtocolError{"bad_value", "more nodes than total_nodes", "/total"};
    }
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
        const int parent = m.nodes[i].parent;
        const bool ok = i == 0 ? parent == -1 : parent >= 0 && static_cast<std::size_t>(parent) < i;
        if (!ok) {
            return ProtocolError{"bad_value",
                                 i == 0 ? "the first node is the root (parent -1)"
                                        : "a node's parent must come before it",
                                 indexPath("n", i) + "/0"};
        }
    }
    for (std::size_t k = 0; k < m.best_path.size(); ++k) {
        const int node = m.best_path[k];
        bool ok = static_cast<std::size_t>(node) < m.nodes.size();
        if (ok)
            ok = k == 0 ? node == 0
                        : m.nodes[static_cast<std::size_t>(node)].parent == m.best_path[k - 1];
        if (!ok) {
            return ProtocolError{"bad_value", "the best path must run from the root down the tree",
                                 indexPath("best", k)};
        }
    }
    return std::nullopt;
}

template <class M>
std::optional<ProtocolError> semanticCheck(const M&) {
    return std::nullopt;
}

/// Reads message type M from an object whose `type` is known to be M's.
template <class M>
std::variant<M, ProtocolError> readMessage(const nlohmann::json& object, bool meaning) {
    const Pointer root;  // the message itself
    FieldReader reader(object, root, meaning, false);
    reader.consume("type");
    M message{};
    Fields<M>::visit(reader, message);
    reader.finish();
    if (reader.failed())
        return *reader.error();
    if (!meaning) {
        if (auto error = semanticCheck(message))
            return *error;
    }
    return message;
}

template <class Variant, std::size_t I = 0>
std::variant<Variant, ProtocolError> readByType(std::string_view type, const nlohmann::json& object,
                                                bool meaning) {
    if constexpr (I == std::variant_size_v<Variant>) {
        return ProtocolError{"unknown_type", "unknown message type '" + std::string(type) + "'",
                             "/type"};
    } else {
        using M = std::variant_alternative_t<I, Variant>;
        if (type != M::kType)
            return readByType<Variant, I + 1>(type, object, meaning);
        auto result = readMessage<M>(object, meaning);
        if (auto* error = std::get_if<ProtocolError>(&result))
            return std::move(*error);
        return Variant(std::in_place_index<I>, std::move(std::get<M>(result)));
    }
}

template <class Variant>
std::variant<Variant, ProtocolError> readObject(const nlohmann::json& object, bool meaning) {
    if (!object.is_object()) {
        return ProtocolError{"not_an_object", "a message is a JSON object", ""};
    }
    const auto it = object.find("type");
    if (it == object.end())
        return ProtocolError{"missing_field", "missing required field", "/type"};
    if (!it->is_string())
        return ProtocolError{"wrong_type", "expected a string", "/type"};
    return readByType<Variant>(it->get_ref<const std::string&>(), object, meaning);
}

/// Deepest nesting of arrays and objects in a JSON text, stopping early past `limit`.
std::size_t nestingDepth(std::string_view text, std::size_t limit) {
    std::size_t depth = 0;
    std::size_t deepest = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') {
                ++i;
            } else if (c == '"') {
                in_string = false;
            }
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
            if (deepest > limit)
                return deepest;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

template <class Variant>
std::variant<Variant, ProtocolError> decodeText(std::string_view text, const DecodeLimits& limits) {
    try {
        if (text.size() > limits.max_frame_bytes) {
            return ProtocolError{"frame_too_large",
                                 "frame of " + std::to_string(text.size()) + " bytes exceeds " +
                                     std::to_string(limits.max_frame_bytes),
                                 ""};
        }
        if (nestingDepth(text, limits.max_nesting) > limits.max_nesting) {
            return ProtocolError{"too_deep",
                                 "nesting deeper than " + std::to_string(limits.max_nesting), ""};
        }
        const nlohmann::json document = nlohmann::json::parse(text, nullptr, false);
        if (document.is_discarded()) {
            return ProtocolError{"malformed_json", "the frame is not valid JSON", ""};
        }
        return readObject<Variant>(document, false);
    } catch (const std::exception& e) {
        return ProtocolError{"internal", std::string("decoder failure: ") + e.what(), ""};
    }
}

template <class Variant>
std::variant<Variant, ProtocolError> fromMeaning(const nlohmann::json& meaning) {
    try {
        return readObject<Variant>(meaning, true);
    } catch (const std::exception& e) {
        return ProtocolError{"internal", std::string("decoder failure: ") + e.what(), ""};
    }
}

/// The meaning form of a message as a document.
template <class Variant>
nlohmann::ordered_json writeMeaning(const Variant& message) {
    return std::visit(
        [](const auto& m) {
            using M = std::decay_t<decltype(m)>;
            MeaningWriter writer;
            writer.out()["type"] = std::string(M::kType);
            Fields<M>::visit(writer, const_cast<M&>(m));  // the writer only reads
            return std::move(writer.out());
        },
        message);
}

/// The wire form of a message as text.
template <class Variant>
std::string writeText(const Variant& message) {
    return std::visit(
        [](const auto& m) {
            using M = std::decay_t<decltype(m)>;
            std::string text;
            TextWriter writer(text, false);
            writer.field("type", M::kType);
            Fields<M>::visit(writer, const_cast<M&>(m));  // the writer only reads
            writer.finish();
            return text;
        },
        message);
}

std::string dump(const nlohmann::ordered_json& json) {
    return json.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

}  // namespace

std::string encode(const ClientMessage& message) {
    return writeText(message);
}
std::string encode(const ServerMessage& message) {
    return writeText(message);
}

ClientDecodeResult decodeClientMessage(std::string_view text, const DecodeLimits& limits) {
    return decodeText<ClientMessage>(text, limits);
}

ServerDecodeResult decodeServerMessage(std::string_view text, const DecodeLimits& limits) {
    return decodeText<ServerMessage>(text, limits);
}

nlohmann::json toMeaning(const ClientMessage& message) {
    return nlohmann::json::parse(dump(writeMeaning(message)));
}

nlohmann::json toMeaning(const ServerMessage& message) {
    return nlohmann::json::parse(dump(writeMeaning(message)));
}

ClientDecodeResult clientMessageFromMeaning(const nlohmann::json& meaning) {
    return fromMeaning<ClientMessage>(meaning);
}

ServerDecodeResult serverMessageFromMeaning(const nlohmann::json& meaning) {
    return fromMeaning<ServerMessage>(meaning);
}

std::string_view typeOf(const ClientMessage& message) {
    return std::visit([](const auto& m) { return std::decay_t<decltype(m)>::kType; }, message);
}

std::string_view typeOf(const ServerMessage& message) {
    return std::visit([](const auto& m) { return std::decay_t<decltype(m)>::kType; }, message);
}

}  // namespace feint::protocol
