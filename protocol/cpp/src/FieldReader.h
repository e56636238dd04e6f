#pragma once

#include "FieldRules.h"
#include "protocol/ProtocolError.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

// Private to the codec: reads a message's fields out of a parsed JSON value, checking every
// rule, and stops at the first violation. The same reader reads the wire form (short names,
// fixed-point integers, tuples) and the meaning form (snake_case names, SI units, objects).
namespace feint::protocol::detail {

/// The field list of message or element type M (MessageFields.h specialises it).
template <class M>
struct Fields;

/// Where a value lies in a message, as a JSON Pointer ("/seg/3/c"), written out only when a
/// refusal names it: a parent's pointer and a key or an index, on the reader's stack, so that
/// reading a field whose value is fine builds no string. The parent must outlive it.
class Pointer {
  public:
    Pointer() = default;  // the message itself: ""
    Pointer(const Pointer& parent, std::string_view key) : m_parent(&parent), m_key(key) {}
    Pointer(const Pointer& parent, std::size_t index)
        : m_parent(&parent), m_index(index), m_is_index(true) {}

    std::string str() const {
        if (m_parent == nullptr)
            return "";
        std::string out = m_parent->str();
        out += '/';
        if (m_is_index)
            out += std::to_string(m_index);
        else
            out += m_key;
        return out;
    }

  private:
    const Pointer* m_parent = nullptr;
    std::string_view m_key;
    std::size_t m_index = 0;
    bool m_is_index = false;
};

class FieldReader {
  public:
    /// Reads from `object` (an object, or an array in tuple mode) at `at`, which must outlive
    /// the reader.
    FieldReader(const nlohmann::json& container, const Pointer& at, bool meaning, bool tuple)
        : m_container(container), m_at(at), m_meaning(meaning), m_tuple(tuple) {}

    bool failed() const { return m_error.has_value(); }
    const std::optional<ProtocolError>& error() const { return m_error; }
    void fail(std::string code, std::string message, const Pointer& at) {
        if (!m_error)
            m_error = ProtocolError{std::move(code), std::move(message), at.str()};
    }
    /// Marks a key as read without reading it (the `type` of a message).
    void consume(const char* key) { m_consumed.emplace_back(key); }

    /// After the fields: refuses keys (or tuple elements) that no field read.
    void finish() {
        if (failed())
            return;
        if (m_tuple) {
            if (m_container.size() > m_index) {
                fail("unknown_field", "tuple has more elements than its layout",
                     Pointer(m_at, m_index));
            }
            return;
        }
        std::optional<std::string> first;
        for (const auto& item : m_container.items()) {
            if (std::find(m_consumed.begin(), m_consumed.end(), item.key()) == m_consumed.end()) {
                if (!first || item.key() < *first)
                    first = item.key();
            }
        }
        if (first)
            fail("unknown_field", "unknown field '" + *first + "'", Pointer(m_at, *first));
    }

    template <class T>
    void integer(const char* wire, const char* meaning, T& value, std::int64_t lo,
                 std::int64_t hi) {
        Pointer path;
        const nlohmann::json* item = required(wire, meaning, path);
        std::int64_t v = 0;
        if (item && readInteger(*item, path, lo, hi, v))
            value = static_cast<T>(v);
    }

    template <class T>
    void optInteger(const char* wire, const char* meaning, std::optional<T>& value, std::int64_t lo,
                    std::int64_t hi) {
        Pointer path;
        const nlohmann::json* item = optional(wire, meaning, path);
        value.reset();
        std::int64_t v = 0;
        if (item && readInteger(*item, path, lo, hi, v))
            value = static_cast<T>(v);
    }

    template <class T>
    void fixed(const char* wire, const char* meaning, T& value, double scale, std::int64_t lo,
               std::int64_t hi) {
        Pointer path;
        const nlohmann::json* item = required(wire, meaning, path);
        if (item)
            readFixed(*item, path, scale, lo, hi, value);
    }

    template <class T>
    void optFixed(const char* wire, const char* meaning, std::optional<T>& value, double scale,
                  std::int64_t lo, std::int64_t hi) {
        Pointer path;
        const nlohmann::json* item = optional(wire, meaning, path);
        value.reset();
        T v{};
        if (item && readFixed(*item, path, scale, lo, hi, v))
            value = v;
    }

    template <int N, class Vec>
    void fixedVec(const char* wire, const char* meaning, Vec& value, double scale, std::int64_t lo,
                  std::int64_t hi) {
        Pointer path;
        const nlohmann::json* item = required(wire, meaning, path);
        if (!item)
            return;
        if (!item->is_array()) {
            return fail("wrong_type", "expected an array of " + std::to_string(N) + " numbers",
                        path);
        }
        if (item->size() != static_cast<std::size_t>(N)) {
            return fail("out_of_range", "expected exactly " + std::to_string(N) + " numbers", path);
        }
        for (int i = 0; i < N; ++i) {
            float component = 0.0f;
            if (!readFixed((*item)[static_cast<std::size_t>(i)],
                           Pointer(path, static_cast<std::size_t>(i)), scale, lo, hi, component))
                return;
            value[i] = component;
        }
    }

    void flag(const char* wire, const char* meaning, bool& value) {
        Pointer path;
        const nlohmann::json* item = required(wire, meaning, path);
        if (!item)
            return;
        if (m_meaning) {
            if (!item->is_boolean())
                return fail("wrong_type", "expected a boolean", path);
            value = item->get<bool>();
            return;
        }
        std::int64_t v = 0;
        if (readInteger(*item, path, 0, 1, v))
            value = v != 0;
    }

    void string(const char* wire, const char* meaning, std::string& value, StringRule rule) {
        Pointer path;
        const nlohmann::json* item = required(wire, meaning, path);
        if (item)
            readString(*item, path, rule, value);
    }

    void optString(const char* wire, const char* meaning, std::optional<std::string>& value,
                   StringRule rule) {
        Pointer path;
        const nlohmann::json* item = optional(wire, meaning, path);
        value.reset();
        std::string v;
        if (item && readString(*item, path, rule, v))
            value = std::move(v);
    }

    template <class E, std::size_t N>
    void enumeration(const char* wire, const char* meaning, E& value,
                     const std::array<std::string_view, N>& names) {
        Pointer path;
        const nlohmann::json* item = required(wire, meaning, path);
        std::size_t index = 0;
        if (item && readName(*item, path, names, index))
            value = static_cast<E>(index);
    }

    template <std::size_t N>
    void optNameIndex(const char* wire, const char* meaning, std::optional<int>& value,
                      const std::array<std::string_view, N>& names) {
        Pointer path;
        const nlohmann::json* item = optional(wire, meaning, path);
        value.reset();
        std::size_t index = 0;
        if (item && readName(*item, path, names, index))
            value = static_cast<int>(index);
    }

    /// A list of integers; absent on the wire means empty.
    template <class T>
    void intList(const char* wire, const char* meaning, std::vector<T>& value, std::int64_t lo,
                 std::int64_t hi, std::size_t max_count) {
        Pointer path;
        const nlohmann::json* item = optional(wire, meaning, path);
        value.clear();
        if (!item)
            return;
        if (!checkArray(*item, path, max_count))
            return;
        for (std::size_t i = 0; i < item->size(); ++i) {
            std::int64_t v = 0;
            if (!readInteger((*item)[i], Pointer(path, i), lo, hi, v))
                return;
            value.push_back(static_cast<T>(v));
        }
    }

    /// Protocol versions: one integer or a non-empty array of them.
    void versions(const char* wire, const char* meaning, std::vector<int>& value) {
        Pointer path;
        const nlohmann::json* item = required(wire, meaning, path);
        value.clear();
        if (!item)
            return;
        if (item->is_array()) {
            if (item->empty())
                return fail("out_of_range", "expected at least one version", path);
            if (!checkArray(*item, path, 16))
                return;
            for (std::size_t i = 0; i < item->size(); ++i) {
                std::int64_t v = 0;
                if (!readInteger((*item)[i], Pointer(path, i), 1, 65535, v))
                    return;
                value.push_back(static_cast<int>(v));
            }
            return;
        }
        std::int64_t v = 0;
        if (item->is_number() || !m_meaning) {
            if (readInteger(*item, path, 1, 65535, v))
                value.push_back(static_cast<int>(v));
            return;
        }
        fail("wrong_type", "expected an array of integers", path);
    }

    /// A list of nested structs: objects, or tuples (arrays) on the wire when `tuple_on_wire`.
    template <class S>
    void structList(const char* wire, const char* meaning, std::vector<S>& value,
                    std::size_t max_count, bool tuple_on_wire) {
        Pointer path;
        const nlohmann::json* item = optional(wire, meaning, path);
        value.clear();
        if (!item)
            return;
        if (!checkArray(*item, path, max_count))
            return;
        const bool tuple = tuple_on_wire && !m_meaning;
        for (std::size_t i = 0; i < item->size(); ++i) {
            const nlohmann::json& element = (*item)[i];
            const Pointer element_path(path, i);
            if (tuple ? !element.is_array() : !element.is_object()) {
                return fail("wrong_type", tuple ? "expected an array" : "expected an object",
                            element_path);
            }
            FieldReader nested(element, element_path, m_meaning, tuple);
            S s{};
            Fields<S>::visit(nested, s);
            nested.finish();
            if (nested.failed()) {
                m_error = nested.error();
                return;
            }
            value.push_back(std::move(s));
        }
    }

  private:
    const nlohmann::json* lookup(const char* wire, const char* meaning, Pointer& path) {
        if (failed())
            return nullptr;
        if (m_tuple) {
            const std::size_t index = m_index++;
            path = Pointer(m_at, index);
            return index < m_container.size() ? &m_container[index] : nullptr;
        }
        const char* key = m_meaning ? meaning : wire;
        m_consumed.emplace_back(key);
        path = Pointer(m_at, key);
        const auto it = m_container.find(key);
        return it == m_container.end() ? nullptr : &*it;
    }

    const nlohmann::json* required(const char* wire, const char* meaning, Pointer& path) {
        const nlohmann::json* item = lookup(wire, meaning, path);
        if (!item && !failed())
            fail("missing_field", "missing required field", path);
        return item;
    }

    const nlohmann::json* optional(const char* wire, const char* meaning, Pointer& path) {
        return lookup(wire, meaning, path);
    }

    bool checkArray(const nlohmann::json& item, const Pointer& path, std::size_t max_count) {
        if (!item.is_array()) {
            fail("wrong_type", "expected an array", path);
            return false;
        }
        if (item.size() > max_count) {
            fail("out_of_range", "more than " + std::to_string(max_count) + " elements", path);
            return false;
        }
        return true;
    }

    bool readInteger(const nlohmann::json& item, const Pointer& path, std::int64_t lo,
                     std::int64_t hi, std::int64_t& out) {
        if (item.is_number_unsigned()) {
            const auto u = item.get<std::uint64_t>();
            if (u > static_cast<std::uint64_t>(hi)) {
                fail("out_of_range", rangeText(lo, hi), path);
                return false;
            }
            out = static_cast<std::int64_t>(u);
        } else if (item.is_number_integer()) {
            out = item.get<std::int64_t>();
        } else if (item.is_number_float()) {
            const double d = item.get<double>();
            if (!std::isfinite(d) || d != std::floor(d)) {
                fail("wrong_type", "expected an integer", path);
                return false;
            }
            if (d < static_cast<double>(lo) || d > static_cast<double>(hi)) {
                fail("out_of_range", rangeText(lo, hi), path);
                return false;
            }
            out = static_cast<std::int64_t>(d);
        } else {
            fail("wrong_type", "expected an integer", path);
            return false;
        }
        if (out < lo || out > hi) {
            fail("out_of_range", rangeText(lo, hi), path);
            return false;
        }
        return true;
    }

    template <class T>
    bool readFixed(const nlohmann::json& item, const Pointer& path, double scale, std::int64_t lo,
                   std::int64_t hi, T& out) {
        std::int64_t q = 0;
        if (m_meaning) {
            if (!item.is_number()) {
                fail("wrong_type", "expected a number", path);
                return false;
            }
            const double scaled = std::round(item.get<double>() * scale);
            if (!(scaled >= static_cast<double>(lo) && scaled <= static_cast<double>(hi))) {
                fail("out_of_range", rangeText(lo, hi) + " (wire units)", path);
                return false;
            }
            q = static_cast<std::int64_t>(scaled);
        } else if (!readInteger(item, path, lo, hi, q)) {
            return false;
        }
        out = static_cast<T>(static_cast<double>(q) / scale);
        return true;
    }

    bool readString(const nlohmann::json& item, const Pointer& path, StringRule rule,
                    std::string& out) {
        if (!item.is_string()) {
            fail("wrong_type", "expected a string", path);
            return false;
        }
        const auto& text = item.get_ref<const std::string&>();
        if (text.size() < rule.min_bytes || text.size() > rule.max_bytes) {
            fail("out_of_range",
                 "length must be " + std::to_string(rule.min_bytes) + ".." +
                     std::to_string(rule.max_bytes) + " bytes",
                 path);
            return false;
        }
        if (!charsetAllows(rule.charset, text)) {
            fail("bad_value", "character not allowed here", path);
            return false;
        }
        out = text;
        return true;
    }

    template <std::size_t N>
    bool readName(const nlohmann::json& item, const Pointer& path,
                  const std::array<std::string_view, N>& names, std::size_t& index) {
        if (!item.is_string()) {
            fail("wrong_type", "expected a string", path);
            return false;
        }
        const auto& text = item.get_ref<const std::string&>();
        for (std::size_t i = 0; i < N; ++i) {
            if (names[i] == text) {
                index = i;
                return true;
            }
        }
        fail("bad_value", "not one of the allowed names", path);
        return false;
    }

    static std::string rangeText(std::int64_t lo, std::int64_t hi) {
        return "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    }

    const nlohmann::json& m_container;
    const Pointer& m_at;
    bool m_meaning;
    bool m_tuple;
    std::size_t m_index = 0;
    std::vector<std::string_view> m_consumed;  // keys: the fields' names, string literals
    std::optional<ProtocolError> m_error;
};

}  // namespace feint::protocol::detail
