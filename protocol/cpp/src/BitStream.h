#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "Varint.h"

namespace feint::protocol::bits {

/// Writes bits most significant first into bytes, as predicted pose frames carry them
/// (protocol/README.md, "Predicted poses"): fixed-width fields and Exp-Golomb codes.
class BitWriter {
  public:
    explicit BitWriter(std::string& out) : m_out(out) {}

    /// The low `width` bits of `value` (width ≤ 32), the highest first.
    void put(std::uint32_t value, int width) {
        if (width == 0) {
            return;
        }
        const std::uint64_t low = width == 32 ? value : value & ((1u << width) - 1);
        m_bits = (m_bits << width) | low;  // m_used < 8 before: at most 39 bits held
        m_used += width;
        while (m_used >= 8) {
            m_used -= 8;
            m_out.push_back(static_cast<char>((m_bits >> m_used) & 0xffu));
        }
    }

    /// Unsigned Exp-Golomb of order 0: n zero bits, then the n + 1 bits of value + 1.
    void putUnsigned(std::uint32_t value) {
        const std::uint64_t coded = static_cast<std::uint64_t>(value) + 1;
        const int n = significantBits(coded) - 1;
        if (n < 32) {
            put(0, n);
            put(static_cast<std::uint32_t>(coded >> n), 1);  // the leading 1
            put(static_cast<std::uint32_t>(coded), n);       // the n bits under it
        } else {
            put(0, 32);  // value + 1 = 2^32: 32 zeros, a 1, 32 zeros
            put(1, 1);
            put(0, 32);
        }
    }

    /// A signed value zigzagged (0, −1, 1, −2, … as 0, 1, 2, 3, …), then Exp-Golomb.
    void putSigned(std::int32_t value) { putUnsigned(varint::zigzag(value)); }

    /// Pads the last byte with zero bits.
    void flush() {
        if (m_used > 0) {
            m_out.push_back(static_cast<char>((m_bits << (8 - m_used)) & 0xffu));
            m_bits = 0;
            m_used = 0;
        }
    }

    /// Bits putUnsigned takes for `value`.
    static int unsignedBits(std::uint32_t value) {
        return 2 * significantBits(static_cast<std::uint64_t>(value) + 1) - 1;
    }
    /// Bits putSigned takes for `value`.
    static int signedBits(std::int32_t value) { return unsignedBits(varint::zigzag(value)); }

  private:
    /// Bits of v above its leading zeros (v > 0).
    static int significantBits(std::uint64_t v) { return 64 - __builtin_clzll(v); }

    std::string& m_out;
    std::uint64_t m_bits = 0;  // the low m_used bits are not written yet
    int m_used = 0;
};

/// Reads what BitWriter wrote. Every read returns false past the end or on a code longer than
/// 32 bits; the reader is then of no further use.
class BitReader {
  public:
    BitReader(std::string_view in, std::size_t at) : m_in(in), m_at(at) {}

    bool get(int width, std::uint32_t& value) {
        std::uint32_t v = 0;
        for (int i = 0; i < width; ++i) {
            std::uint32_t bit = 0;
            if (!getBit(bit)) {
                return false;
            }
            v = (v << 1) | bit;
        }
        value = v;
        return true;
    }

    bool getUnsigned(std::uint32_t& value) {
        int zeros = 0;
        std::uint32_t bit = 0;
        for (;;) {
            if (!getBit(bit)) {
                return false;
            }
            if (bit == 1) {
                break;
            }
            if (++zeros > 31) {
                return false;  // the value would not fit 32 bits
            }
        }
        std::uint64_t coded = 1;
        for (int i = 0; i < zeros; ++i) {
            if (!getBit(bit)) {
                return false;
            }
            coded = (coded << 1) | bit;
        }
        value = static_cast<std::uint32_t>(coded - 1);
        return true;
    }

    bool getSigned(std::int64_t& value) {
        std::uint32_t z = 0;
        if (!getUnsigned(z)) {
            return false;
        }
        value = varint::unzigzag(z);
        return true;
    }

    /// Whether the bits left in the current byte are all zero and no byte follows.
    bool atPaddedEnd() const {
        if (m_bit != 0) {
            const auto byte = static_cast<std::uint8_t>(m_in[m_at]);
            if ((byte & (0xffu >> m_bit)) != 0) {
                return false;
            }
            return m_at + 1 == m_in.size();
        }
        return m_at == m_in.size();
    }

  private:
    bool getBit(std::uint32_t& bit) {
        if (m_at >= m_in.size()) {
            return false;
        }
        bit = (static_cast<std::uint8_t>(m_in[m_at]) >> (7 - m_bit)) & 1u;
        if (++m_bit == 8) {
            m_bit = 0;
            ++m_at;
        }
        return true;
    }

    std::string_view m_in;
    std::size_t m_at;
    int m_bit = 0;  // bits of m_in[m_at] already read
};

}  // namespace feint::protocol::bits
