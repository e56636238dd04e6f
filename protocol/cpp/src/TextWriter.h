#pragma once

#include "FieldRules.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

// Private to the codec: writes a message's fields in the wire form straight into JSON text,
// compact JSON in the fields' order (short names, fixed-point integers rounded and clamped to
// the wire's ranges, tuples, empty lists left out), without building a document first. A tick's
// events hold thousands of segments; this is what encodes them.
namespace feint::protocol::detail {

template <class M>
struct Fields;

class TextWriter {
  public:
    /// Writes into `out`: an object, or with `tuple` an array of the values in field order.
    TextWriter(std::string& out, bool tuple) : m_out(out), m_tuple(tuple) {
        m_out.push_back(tuple ? '[' : '{');
    }
    /// Closes the object or array.
    void finish() { m_out.push_back(m_tuple ? ']' : '}'); }

    /// A field written before the visited ones (the message's "type").
    void field(const char* wire, std::string_view text) {
        key(wire);
        quoted(text);
    }

    void consume(const char*) {}
    bool failed() const { return false; }

    template <class T>
    void integer(const char* wire, const char*, const T& value, std::int64_t lo, std::int64_t hi) {
        key(wire);
        number(std::clamp<std::int64_t>(static_cast<std::int64_t>(value), lo, hi));
    }

    template <class T>
    void optInteger(const char* wire, const char* meaning, const std::optional<T>& value,
                    std::int64_t lo, std::int64_t hi) {
        if (value)
            integer(wire, meaning, *value, lo, hi);
    }

    template <class T>
    void fixed(const char* wire, const char*, const T& value, double scale, std::int64_t lo,
               std::int64_t hi) {
        key(wire);
        number(fixedValue(static_cast<double>(value), scale, lo, hi));
    }

    template <class T>
    void optFixed(const char* wire, const char* meaning, const std::optional<T>& value,
                  double scale, std::int64_t lo, std::int64_t hi) {
        if (value)
            fixed(wire, meaning, *value, scale, lo, hi);
    }

    template <int N, class Vec>
    void fixedVec(const char* wire, const char*, const Vec& value, double scale, std::int64_t lo,
                  std::int64_t hi) {
        key(wire);
        m_out.push_back('[');
        for (int i = 0; i < N; ++i) {
            if (i > 0)
                m_out.push_back(',');
            number(fixedValue(static_cast<double>(value[i]), scale, lo, hi));
        }
        m_out.push_back(']');
    }

    void flag(const char* wire, const char*, const bool& value) {
        key(wire);
        m_out.push_back(value ? '1' : '0');
    }

    void string(const char* wire, const char*, const std::string& value, StringRule) {
        key(wire);
        quoted(value);
    }

    void optString(const char* wire, const char* meaning, const std::optional<std::string>& value,
                   StringRule rule) {
        if (value)
            string(wire, meaning, *value, rule);
    }

    template <class E, std::size_t N>
    void enumeration(const char* wire, const char*, const E& value,
                     const std::array<std::string_view, N>& names) {
        key(wire);
        quoted(names[std::min<std::size_t>(static_cast<std::size_t>(value), N - 1)]);
    }

    template <std::size_t N>
    void optNameIndex(const char* wire, const char*, const std::optional<int>& value,
                      const std::array<std::string_view, N>& names) {
        if (!value)
            return;
        key(wire);
        quoted(names[static_cast<std::size_t>(std::clamp(*value, 0, static_cast<int>(N) - 1))]);
    }

    template <class T>
    void intList(const char* wire, const char*, const std::vector<T>& value, std::int64_t lo,
                 std::int64_t hi, std::size_t) {
        if (value.empty())
            return;
        key(wire);
        numbers(value, lo, hi);
    }

    void versions(const char* wire, const char*, const std::vector<int>& value) {
        key(wire);
        if (value.size() == 1) {
            number(value.front());
            return;
        }
        numbers(value, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
    }

    template <class S>
    void structList(const char* wire, const char*, const std::vector<S>& value, std::size_t,
                    bool tuple_on_wire) {
        if (value.empty())
            return;
        key(wire);
        m_out.push_back('[');
        for (std::size_t i = 0; i < value.size(); ++i) {
            if (i > 0)
                m_out.push_back(',');
            TextWriter nested(m_out, tuple_on_wire);
            Fields<S>::visit(nested, const_cast<S&>(value[i]));  // the writer only reads
            nested.finish();
        }
        m_out.push_back(']');
    }

  private:
    static std::int64_t fixedValue(double value, double scale, std::int64_t lo, std::int64_t hi) {
        double scaled = std::isnan(value) ? 0.0 : std::round(value * scale);
        scaled = std::clamp(scaled, static_cast<double>(lo), static_cast<double>(hi));
        return static_cast<std::int64_t>(scaled);
    }

    /// The separator and, in an object, the quoted name and colon.
    void key(const char* wire) {
        if (!m_first)
            m_out.push_back(',');
        m_first = false;
        if (!m_tuple) {
            m_out.push_back('"');
            m_out.append(wire);
            m_out.append("\":");
        }
    }

    /// An array of integers, each clamped to [lo, hi].
    template <class T>
    void numbers(const std::vector<T>& values, std::int64_t lo, std::int64_t hi) {
        m_out.push_back('[');
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (i > 0)
                m_out.push_back(',');
            number(std::clamp<std::int64_t>(static_cast<std::int64_t>(values[i]), lo, hi));
        }
        m_out.push_back(']');
    }

    void number(std::int64_t value) {
        std::array<char, 24> digits{};
        const auto r = std::to_chars(digits.data(), digits.data() + digits.size(), value);
        m_out.append(digits.data(), r.ptr);
    }

    /// A JSON string: printable ASCII as it is; anything else escaped as the JSON library's
    /// dump escapes it (invalid UTF-8 replaced), so that the text is the same either way.
    void quoted(std::string_view text) {
        const bool plain = std::all_of(text.begin(), text.end(), [](char c) {
            return c >= 0x20 && c < 0x7f && c != '"' && c != '\\';
        });
        if (plain) {
            m_out.push_back('"');
            m_out.append(text);
            m_out.push_back('"');
            return;
        }
        m_out.append(nlohmann::ordered_json(std::string(text))
                         .dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
    }

    std::string& m_out;
    bool m_tuple;
    bool m_first = true;
};

}  // namespace feint::protocol::detail
