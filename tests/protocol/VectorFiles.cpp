#include "TestPaths.h"

#include "VectorFiles.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace feint::protocol::test {

nlohmann::json loadVectors(const std::string& file) {
    const std::string path = std::string(FEINT_SOURCE_DIR) + "/protocol/vectors/" + file;
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error("cannot open " + path);
    std::stringstream text;
    text << in.rdbuf();
    return nlohmann::json::parse(text.str());
}

std::string base64Decode(const std::string& text) {
    static const std::string kAlphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::uint32_t buffer = 0;
    int bits = 0;
    for (const char c : text) {
        if (c == '=')
            break;
        const auto value = kAlphabet.find(c);
        if (value == std::string::npos)
            throw std::runtime_error("not base64");
        buffer = (buffer << 6) | static_cast<std::uint32_t>(value);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<char>((buffer >> bits) & 0xff));
        }
    }
    return out;
}

bool sameMeaning(const nlohmann::json& a, const nlohmann::json& b, double tolerance) {
    if (a.is_number() && b.is_number()) {
        const double x = a.get<double>();
        const double y = b.get<double>();
        return std::fabs(x - y) <= tolerance * std::max(1.0, std::fabs(y));
    }
    if (a.type() != b.type())
        return false;
    if (a.is_array()) {
        if (a.size() != b.size())
            return false;
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (!sameMeaning(a[i], b[i], tolerance))
                return false;
        }
        return true;
    }
    if (a.is_object()) {
        if (a.size() != b.size())
            return false;
        for (const auto& item : a.items()) {
            if (!b.contains(item.key()) || !sameMeaning(item.value(), b[item.key()], tolerance))
                return false;
        }
        return true;
    }
    return a == b;
}

}  // namespace feint::protocol::test
