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

// Private to the codec: writes a message's fields in the meaning form, as a JSON document
// (snake_case names, SI units rounded to the wire's resolution, every list present). The wire
// form is written as text by TextWriter.
namespace feint::protocol::detail {

/// The field list of message or element type M (MessageFields.h specialises it).
template <class M>
struct Fields;

class MeaningWriter {
  public:
    nlohmann::ordered_json& out() { return m_out; }
    void consume(const char*) {}
    bool failed() const { return false; }

    template <class T>
    void integer(const char*, const char* meaning, const T& value, std::int64_t lo,
                 std::int64_t hi) {
        put(meaning, std::clamp<std::int64_t>(static_cast<std::int64_t>(value), lo, hi));
    }

    template <class T>
    void optInteger(const char* wire, const char* meaning, const std::optional<T>& value,
                    std::int64_t lo, std::int64_t hi) {
        if (value)
            integer(wire, meaning, *value, lo, hi);
    }

    template <class T>
    void fixed(const char*, const char* meaning, const T& value, double scale, std::int64_t lo,
               std::int64_t hi) {
        put(meaning, fixedValue(static_cast<double>(value), scale, lo, hi));
    }

    template <class T>
    void optFixed(const char* wire, const char* meaning, const std::optional<T>& value,
                  double scale, std::int64_t lo, std::int64_t hi) {
        if (value)
            fixed(wire, meaning, *value, scale, lo, hi);
    }

    template <int N, class Vec>
    void fixedVec(const char*, const char* meaning, const Vec& value, double scale, std::int64_t lo,
                  std::int64_t hi) {
        nlohmann::ordered_json array = nlohmann::ordered_json::array();
        for (int i = 0; i < N; ++i) {
            array.push_back(fixedValue(static_cast<double>(value[i]), scale, lo, hi));
        }
        put(meaning, std::move(array));
    }

    void flag(const char*, const char* meaning, const bool& value) { put(meaning, value); }

    void string(const char*, const char* meaning, const std::string& value, StringRule) {
        put(meaning, value);
    }

    void optString(const char* wire, const char* meaning, const std::optional<std::string>& value,
                   StringRule rule) {
        if (value)
            string(wire, meaning, *value, rule);
    }

    template <class E, std::size_t N>
    void enumeration(const char*, const char* meaning, const E& value,
                     const std::array<std::string_view, N>& names) {
        const auto index = std::min<std::size_t>(static_cast<std::size_t>(value), N - 1);
        put(meaning, std::string(names[index]));
    }

    template <std::size_t N>
    void optNameIndex(const char*, const char* meaning, const std::optional<int>& value,
                      const std::array<std::string_view, N>& names) {
        if (!value)
            return;
        const auto index = static_cast<std::size_t>(std::clamp(*value, 0, static_cast<int>(N) - 1));
        put(meaning, std::string(names[index]));
    }

    template <class T>
    void intList(const char*, const char* meaning, const std::vector<T>& value, std::int64_t lo,
                 std::int64_t hi, std::size_t) {
        nlohmann::ordered_json array = nlohmann::ordered_json::array();
        for (const T& v : value) {
            array.push_back(std::clamp<std::int64_t>(static_cast<std::int64_t>(v), lo, hi));
        }
        put(meaning, std::move(array));
    }

    void versions(const char*, const char* meaning, const std::vector<int>& value) {
        put(meaning, nlohmann::ordered_json(value));
    }

    template <class S>
    void structList(const char*, const char* meaning, const std::vector<S>& value, std::size_t,
                    bool) {
        nlohmann::ordered_json array = nlohmann::ordered_json::array();
        for (const S& s : value) {
            MeaningWriter nested;
            Fields<S>::visit(nested, const_cast<S&>(s));  // the writer only reads
            array.push_back(std::move(nested.out()));
        }
        put(meaning, std::move(array));
    }

  private:
    static double fixedValue(double value, double scale, std::int64_t lo, std::int64_t hi) {
        double scaled = std::isnan(value) ? 0.0 : std::round(value * scale);
        scaled = std::clamp(scaled, static_cast<double>(lo), static_cast<double>(hi));
        return static_cast<double>(static_cast<std::int64_t>(scaled)) / scale;
    }

    template <class J>
    void put(const char* meaning, J&& value) {
        m_out[meaning] = std::forward<J>(value);
    }

    nlohmann::ordered_json m_out = nlohmann::ordered_json::object();
};

}  // namespace feint::protocol::detail
