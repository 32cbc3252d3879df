#include "shortest_double.hpp"

#include <fmt/format.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace rovercosim::logger::detail {
namespace {

constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/// v < 10^8 as exactly 8 digits at p, in 32-bit arithmetic (64-bit division per digit pair
/// cost more than Dragonbox itself).
void write8Digits(char* p, std::uint32_t v) {
  const std::uint32_t hi = v / 10000, lo = v % 10000;
  std::memcpy(p, kPairs + 2 * (hi / 100), 2);
  std::memcpy(p + 2, kPairs + 2 * (hi % 100), 2);
  std::memcpy(p + 4, kPairs + 2 * (lo / 100), 2);
  std::memcpy(p + 6, kPairs + 2 * (lo % 100), 2);
}

/// Number of decimal digits of n > 0: from its bit length (log10(2) ~ 1233 / 4096), corrected.
int digitCount(std::uint64_t n) {
  static constexpr std::uint64_t kPow10[20] = {1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull,
                                               10000000ull, 100000000ull, 1000000000ull, 10000000000ull,
                                               100000000000ull, 1000000000000ull, 10000000000000ull,
                                               100000000000000ull, 1000000000000000ull, 10000000000000000ull,
                                               100000000000000000ull, 1000000000000000000ull,
                                               10000000000000000000ull};
  const int t = (64 - std::countl_zero(n)) * 1233 >> 12;
  return t + (n >= kPow10[t] ? 1 : 0);
}

/// Decimal digits of n (0 < n < 10^24; a double's shortest significand has at most 17), right
/// aligned ending at `end`; returns their count.
int writeDigitsBackwards(char* end, std::uint64_t n) {
  const int count = digitCount(n);
  write8Digits(end - 8, static_cast<std::uint32_t>(n % 100000000u));
  if ((n /= 100000000u) != 0) {
    write8Digits(end - 16, static_cast<std::uint32_t>(n % 100000000u));
    if ((n /= 100000000u) != 0) write8Digits(end - 24, static_cast<std::uint32_t>(n));
  }
  return count;
}

/// d.ddde[+-]XX: `digits` (n of them) times 10^exp10 in scientific form.
char* writeScientific(char* p, const char* digits, int n, int exp10) {
  *p++ = digits[0];
  if (n > 1) {
    *p++ = '.';
    std::memcpy(p, digits + 1, static_cast<std::size_t>(n - 1));
    p += n - 1;
  }
  *p++ = 'e';
  *p++ = exp10 < 0 ? '-' : '+';
  const int e = exp10 < 0 ? -exp10 : exp10;
  if (e >= 100) *p++ = static_cast<char>('0' + e / 100);
  *p++ = static_cast<char>('0' + e / 10 % 10);
  *p++ = static_cast<char>('0' + e % 10);
  return p;
}

/// `digits` (n of them) times 10^exponent (the decimal exponent of the last digit) in fixed form.
char* writeFixed(char* p, const char* digits, int n, int exponent) {
  if (exponent >= 0) {  // integer: the digits, then zeros
    std::memcpy(p, digits, static_cast<std::size_t>(n));
    std::memset(p + n, '0', static_cast<std::size_t>(exponent));
    return p + n + exponent;
  }
  const int integer_digits = n + exponent;
  if (integer_digits > 0) {  // ddd.ddd
    std::memcpy(p, digits, static_cast<std::size_t>(integer_digits));
    p += integer_digits;
    *p++ = '.';
    std::memcpy(p, digits + integer_digits, static_cast<std::size_t>(-exponent));
    return p - exponent;
  }
  *p++ = '0';  // 0.000ddd
  *p++ = '.';
  std::memset(p, '0', static_cast<std::size_t>(-integer_digits));
  p -= integer_digits;
  std::memcpy(p, digits, static_cast<std::size_t>(n));
  return p + n;
}

}  // namespace

char* formatShortest(char* first, double value) {
  // Zero, infinities and NaN: to_chars' own spelling ("0", "-0", "inf", "-nan", ...).
  if (value == 0.0 || !std::isfinite(value)) return std::to_chars(first, first + kMaxShortestChars, value).ptr;
  char* p = first;
  if (std::signbit(value)) {
    *p++ = '-';
    value = -value;
  }
  // Shortest digits that read back to `value` (closest to it; no trailing zeros): significand
  // times 10^exponent.
  const auto decimal = fmt::detail::dragonbox::to_decimal(value);
  char digits[24];
  const int n = writeDigitsBackwards(digits + sizeof digits, decimal.significand);
  const char* d = digits + sizeof digits - n;
  const int sci_exp = decimal.exponent + n - 1;
  const int sci_len = n + (n > 1 ? 1 : 0) + 2 + (sci_exp <= -100 || sci_exp >= 100 ? 3 : 2);
  int fixed_len = 0;
  if (decimal.exponent >= 0) {
    fixed_len = n + decimal.exponent;
  } else if (n + decimal.exponent > 0) {
    fixed_len = n + 1;
  } else {
    fixed_len = 2 - decimal.exponent;  // "0." then -exponent digits
  }
  if (fixed_len > sci_len) return writeScientific(p, d, n, sci_exp);
  // An integer the double cannot hold to the unit: in fixed form to_chars writes its exact value
  // ("53165205877497296"), not the shortest digits padded with zeros. Rare in a recording.
  if (decimal.exponent > 0 && value >= 0x1p53) return std::to_chars(p, first + kMaxShortestChars, value).ptr;
  return writeFixed(p, d, n, decimal.exponent);
}

}  // namespace rovercosim::logger::detail
