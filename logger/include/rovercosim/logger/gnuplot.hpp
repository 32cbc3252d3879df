// The one gnuplot driver: every plot of the project (the standard run plots, the study report's
// figures) is a gnuplot script run through here.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace rovercosim::logger {

/// Path of the gnuplot executable found on PATH, empty if there is none.
std::string findGnuplot();

/// gnuplot single-quoted string: '' escapes a quote.
std::string gnuplotQuoted(const std::string& text);

/// The line colours of every plot, as gnuplot '#rrggbb': twelve colours a reader tells apart
/// (Tableau 10, black, gold), so a figure of ten curves never repeats one.
const std::vector<std::string>& plotPalette();

/// gnuplot line options of curve `index` of a figure: palette colour `index`, dash type
/// `dash`; past the palette's end the colours repeat with the dash type moved on by 2, so
/// no two curves look alike and dash types 1 and 2 (solid, dashed) can tell pairs apart.
std::string gnuplotLineStyle(std::size_t index, int dash = 1);

/// The smallest and largest of the values added (NaN and infinities are ignored).
struct ValueRange {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v);
  bool empty() const { return lo > hi; }
};

/// gnuplot range "[lo:hi]" of `r` widened by `margin` of its span on each side, and to at least
/// 2 * `margin` of its magnitude so that a nearly constant series reads as constant rather than
/// as its ripple magnified (a series of zeros: [-1:1]); "[*:*]" (autoscale) when `r` is empty.
std::string gnuplotRange(const ValueRange& r, double margin = 0.05);

/// gnuplot commands that shade the time span [from_s, to_s] of the next plots in `rgb`
/// (transparent, behind the curves) and write `text` (if any) at its left, `label_y` of the way up.
/// `unset object; unset label` removes them again.
std::string gnuplotShade(double from_s, double to_s, const std::string& rgb, const std::string& text,
                         double label_y = 0.96);

/// Runs gnuplot on the script file `script_path`. Throws std::runtime_error when gnuplot is
/// missing or fails, with what gnuplot printed.
void runGnuplot(const std::string& script_path);

}  // namespace rovercosim::logger
