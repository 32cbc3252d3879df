// CRC32 (IEEE, reflected polynomial 0xEDB88320) with slicing-by-8 tables: the logger CRCs every
// byte of the recording, so the bytewise loop would dominate write time. Combining two CRCs is
// multiplication by x^(8 * length) modulo the polynomial (as zlib's crc32_combine).
#include <array>

#include "rovercosim/logger/mcap_format.hpp"

namespace rovercosim::logger {
namespace {

using Tables = std::array<std::array<std::uint32_t, 256>, 8>;

constexpr Tables makeTables() {
  Tables t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
    t[0][i] = c;
  }
  for (std::uint32_t i = 0; i < 256; ++i) {
    for (int s = 1; s < 8; ++s) t[s][i] = (t[s - 1][i] >> 8) ^ t[0][t[s - 1][i] & 0xFFu];
  }
  return t;
}

constexpr Tables kTables = makeTables();

constexpr std::uint32_t kPoly = 0xEDB88320u;

/// a * b modulo the polynomial, both reflected (bit 31 is x^0).
constexpr std::uint32_t multModP(std::uint32_t a, std::uint32_t b) {
  std::uint32_t product = 0;
  for (std::uint32_t m = 1u << 31; m != 0; m >>= 1) {
    if ((a & m) != 0) product ^= b;
    b = (b & 1u) ? (b >> 1) ^ kPoly : b >> 1;
  }
  return product;
}

/// kX2n[k] = x^(2^k) modulo the polynomial, for k up to 3 + 63: bit 63 of a byte count.
using X2nTable = std::array<std::uint32_t, 3 + 64>;

constexpr X2nTable makeX2n() {
  X2nTable t{};
  t[0] = 1u << 30;  // x^1
  for (std::size_t k = 1; k < t.size(); ++k) t[k] = multModP(t[k - 1], t[k - 1]);
  return t;
}

constexpr X2nTable kX2n = makeX2n();


}  // namespace

std::uint32_t crc32Update(std::uint32_t crc, std::span<const std::uint8_t> bytes) {
  std::uint32_t c = ~crc;
  const std::uint8_t* p = bytes.data();
  std::size_t n = bytes.size();
  while (n >= 8) {
    const std::uint32_t lo = c ^ (static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
                                  (static_cast<std::uint32_t>(p[2]) << 16) |
                                  (static_cast<std::uint32_t>(p[3]) << 24));
    c = kTables[7][lo & 0xFFu] ^ kTables[6][(lo >> 8) & 0xFFu] ^ kTables[5][(lo >> 16) & 0xFFu] ^
        kTables[4][lo >> 24] ^ kTables[3][p[4]] ^ kTables[2][p[5]] ^ kTables[1][p[6]] ^
        kTables[0][p[7]];
    p += 8;
    n -= 8;
  }
  while (n-- > 0) c = kTables[0][(c ^ *p++) & 0xFFu] ^ (c >> 8);
  return ~c;
}

std::uint32_t crc32Combine(std::uint32_t crc_a, std::uint32_t crc_b, std::uint64_t length_b) {
  // x^(8 * length_b) from the bits of length_b: bit j contributes x^(2^(j + 3)).
  std::uint32_t shift = 1u << 31;  // x^0
  for (std::size_t k = 3; length_b != 0; length_b >>= 1, ++k) {
    if ((length_b & 1u) != 0) shift = multModP(kX2n[k], shift);
  }
  return multModP(shift, crc_a) ^ crc_b;
}

}  // namespace rovercosim::logger
