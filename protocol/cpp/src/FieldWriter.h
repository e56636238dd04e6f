#pragma once

#include "FieldRules.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

// Private to the codec: writes a message's fields, in the wire form (short names, fixed-point
// integers rounded and clamped to the wire's ranges, tuples, empty lists left out) or in the
// meaning form (snake_case names, SI units rounded to the wire's resolution, every list present).
namespace feint::protocol::detail {

/// The field list of message or element type M (MessageFields.h specialises it).
template <class M>
struct Fields;

class FieldWriter {
  public:
    FieldWriter(bool meaning, bool tuple)
        : m_out(tuple && !meaning ? nlohmann::ordered_json::array()
                                  : nlohmann::ordered_json::object()),
          m_meaning(meaning),
          m_tuple(tuple && !meaning) {}

    nlohmann::ordered_json& out() { return m_out; }
    void consume(const char*) {}
    bool failed() const { return false; }

    template <class T>
    void integer(const char* wire, const char* meaning, const T& value, std::int64_t lo,
                 std::int64_t hi) {
        put(wire, meaning, std::clamp<std::int64_t>(static_cast<std::int64_t>(value), lo, hi));
    }

    template <class T>
    void optInteger(const char* wire, const char* meaning, const std::optional<T>& value,
                    std::int64_t lo, std::int64_t hi) {
        if (value)
            integer(wire, meaning, *value, lo, hi);
    }

    template <class T>
    void fixed(const char* wire, const char* meaning, const T& value, double scale, std::int64_t lo,
               std::int64_t hi) {
        put(wire, meaning, fixedValue(static_cast<double>(value), scale, lo, hi));
    }

    template <class T>
    void optFixed(const char* wire, const char* meaning, const std::optional<T>& value,
                  double scale, std::int64_t lo, std::int64_t hi) {
        if (value)
            fixed(wire, meaning, *value, scale, lo, hi);
    }

    template <int N, class Vec>
    void fixedVec(const char* wire, const char* meaning, const Vec& value, double scale,
                  std::int64_t lo, std::int64_t hi) {
        nlohmann::ordered_json array = nlohmann::ordered_json::array();
        for (int i = 0; i < N; ++i) {
            array.push_back(fixedValue(static_cast<double>(value[i]), scale, lo, hi));
        }
        put(wire, meaning, std::move(array));
    }

    void flag(const char* wire, const char* meaning, const bool& value) {
        if (m_meaning) {
            put(wire, meaning, value);
        } else {
            put(wire, meaning, value ? 1 : 0);
        }
    }

    void string(const char* wire, const char* meaning, const std::string& value, StringRule) {
        put(wire, meaning, value);
    }

    void optString(const char* wire, const char* meaning, const std::optional<std::string>& value,
                   StringRule rule) {
        if (value)
            string(wire, meaning, *value, rule);
    }

    template <class E, std::size_t N>
    void enumeration(const char* wire, const char* meaning, const E& value,
                     const std::array<std::string_view, N>& names) {
        const auto index = std::min<std::size_t>(static_cast<std::size_t>(value), N - 1);
        put(wire, meaning, std::string(names[index]));
    }

    template <std::size_t N>
    void optNameIndex(const char* wire, const char* meaning, const std::optional<int>& value,
                      const std::array<std::string_view, N>& names) {
        if (!value)
            return;
        const auto index = static_cast<std::size_t>(std::clamp(*value, 0, static_cast<int>(N) - 1));
        put(wire, meaning, std::string(names[index]));
    }

    template <class T>
    void intList(const char* wire, const char* meaning, const std::vector<T>& value,
                 std::int64_t lo, std::int64_t hi, std::size_t) {
        if (value.empty() && !m_meaning)
            return;
        nlohmann::ordered_json array = nlohmann::ordered_json::array();
        for (const T& v : value) {
            array.push_back(std::clamp<std::int64_t>(static_cast<std::int64_t>(v), lo, hi));
        }
        put(wire, meaning, std::move(array));
    }

    void versions(const char* wire, const char* meaning, const std::vector<int>& value) {
        if (value.size() == 1 && !m_meaning) {
            put(wire, meaning, value.front());
            return;
        }
        put(wire, meaning, nlohmann::ordered_json(value));
    }

    template <class S>
    void structList(const char* wire, const char* meaning, const std::vector<S>& value, std::size_t,
                    bool tuple_on_wire) {
        if (value.empty() && !m_meaning)
            return;
        nlohmann::ordered_json array = nlohmann::ordered_json::array();
        for (const S& s : value) {
            FieldWriter nested(m_meaning, tuple_on_wire);
            Fields<S>::visit(nested, const_cast<S&>(s));  // the writer only reads
            array.push_back(std::move(nested.out()));
        }
        put(wire, meaning, std::move(array));
    }

  private:
    nlohmann::ordered_json fixedValue(double value, double scale, std::int64_t lo,
                                      std::int64_t hi) const {
        double scaled = std::isnan(value) ? 0.0 : std::round(value * scale);
        scaled = std::clamp(scaled, static_cast<double>(lo), static_cast<double>(hi));
        const auto q = static_cast<std::int64_t>(scaled);
        if (m_meaning)
            return static_cast<double>(q) / scale;
        return q;
    }

    template <class J>
    void put(const char* wire, const char* meaning, J&& value) {
        if (m_tuple) {
            m_out.push_back(std::forward<J>(value));
        } else {
            m_out[m_meaning ? meaning : wire] = std::forward<J>(value);
        }
    }

    nlohmann::ordered_json m_out;
    bool m_meaning;
    bool m_tuple;
};

}  // namespace feint::protocol::detail
