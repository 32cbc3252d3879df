// Shortest round-trip text of a double, byte for byte what std::to_chars(first, last, value)
// writes, at about a third of libstdc++'s cost: the digits come from Dragonbox (libfmt's
// fmt::detail::dragonbox), the layout follows to_chars' rule (fixed unless scientific is
// strictly shorter). The CSV recorder formats ~130 doubles per step. Private to the logger.
#pragma once

#include <cstddef>

namespace rovercosim::logger::detail {

/// Longest text formatShortest writes: "-2.2250738585072014e-308".
constexpr std::size_t kMaxShortestChars = 24;

/// Writes `value` at `first` (room for kMaxShortestChars) as std::to_chars(first, last, value)
/// does; returns the end.
char* formatShortest(char* first, double value);

}  // namespace rovercosim::logger::detail
