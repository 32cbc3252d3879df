// formatShortest writes what std::to_chars(double) writes (the CSV's text must not change),
// character for character: random bit patterns, values at the scale of the recorded signals,
// integers (exact below 2^53, exact digits above), powers of ten around the fixed/scientific
// switch, and the edges (zeros, subnormals, extremes, infinities, NaN).
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "shortest_double.hpp"

namespace rovercosim::logger::detail {
namespace {

std::string viaToChars(double v) {
  char buf[64];
  return {buf, std::to_chars(buf, buf + sizeof buf, v).ptr};
}

std::string viaFormatShortest(double v) {
  char buf[kMaxShortestChars];
  return {buf, formatShortest(buf, v)};
}

::testing::AssertionResult sameText(double v) {
  const std::string want = viaToChars(v), got = viaFormatShortest(v);
  if (want == got) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << std::bit_cast<std::uint64_t>(v) << ": to_chars " << want << ", formatShortest "
                                       << got;
}

TEST(ShortestDouble, RandomBitPatterns) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 1'000'000; ++i) ASSERT_TRUE(sameText(std::bit_cast<double>(rng())));
}

TEST(ShortestDouble, ValuesAtTheScaleOfSignals) {
  std::mt19937_64 rng(12);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 1'000'000; ++i) {
    const double v = normal(rng) * std::pow(10.0, static_cast<int>(rng() % 24) - 12);
    ASSERT_TRUE(sameText(v));
    double back = 0.0;
    const std::string text = viaFormatShortest(v);
    std::from_chars(text.data(), text.data() + text.size(), back);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(v)) << text;
  }
}

TEST(ShortestDouble, Integers) {
  std::mt19937_64 rng(13);
  for (int i = 0; i < 300'000; ++i) {
    const auto n = static_cast<std::int64_t>(rng() >> (rng() % 64));
    ASSERT_TRUE(sameText(static_cast<double>(n)));
    ASSERT_TRUE(sameText(-static_cast<double>(n)));
  }
  for (double v : {0x1p53 - 1, 0x1p53, 0x1p53 + 2, 0x1p63, 0x1p64, 1e22, 1e23, 123456789012345678.0}) {
    EXPECT_TRUE(sameText(v));
  }
}

TEST(ShortestDouble, PowersOfTenAndTheirNeighbours) {
  for (int e = -325; e <= 308; ++e) {
    for (int m = 1; m < 100; ++m) {
      const double v = m * std::pow(10.0, e);
      ASSERT_TRUE(sameText(v));
      ASSERT_TRUE(sameText(std::nextafter(v, 0.0)));
      ASSERT_TRUE(sameText(std::nextafter(v, HUGE_VAL)));
    }
  }
}

TEST(ShortestDouble, Edges) {
  using L = std::numeric_limits<double>;
  for (double v : {0.0, -0.0, 1.0, -1.0, 0.1, 0.5, 1e-5, 1e-4, 1e-3, 1e15, 1e16, 1e17, L::min(), L::denorm_min(),
                   -L::denorm_min(), L::max(), -L::max(), L::epsilon(), L::infinity(), -L::infinity(), L::quiet_NaN(),
                   -L::quiet_NaN()}) {
    EXPECT_TRUE(sameText(v));
  }
  EXPECT_EQ(viaFormatShortest(-2.2250738585072014e-308).size(), kMaxShortestChars);  // the longest
}

}  // namespace
}  // namespace rovercosim::logger::detail
