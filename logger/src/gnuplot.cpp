#include "rovercosim/logger/gnuplot.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rovercosim::logger {
namespace fs = std::filesystem;
namespace {

// POSIX shell single-quoted word.
std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'' ? std::string("'\\''") : std::string(1, c));
  return out + "'";
}

}  // namespace

std::string findGnuplot() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::istringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return {};
}

std::string gnuplotQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

const std::vector<std::string>& plotPalette() {
  // Tableau 10 with its grey moved back, then black and navy: ordered so that the first three
  // (one per axle in the wheel plots) and any first few differ most.
  static const std::vector<std::string> colours = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                                   "#9467bd", "#8c564b", "#e377c2", "#17becf",
                                                   "#bcbd22", "#000000", "#7f7f7f", "#393b79"};
  return colours;
}

std::string gnuplotLineStyle(std::size_t index, int dash) {
  const auto& colours = plotPalette();
  const int round = static_cast<int>(index / colours.size());
  return "lc rgb '" + colours[index % colours.size()] + "' dt " + std::to_string(dash + 2 * round);
}

void ValueRange::add(double v) {
  if (!std::isfinite(v)) return;
  lo = std::min(lo, v);
  hi = std::max(hi, v);
}

std::string gnuplotRange(const ValueRange& r, double margin) {
  if (r.empty()) return "[*:*]";
  const double span = r.hi - r.lo;
  const double magnitude = std::max(std::fabs(r.lo), std::fabs(r.hi));
  const double pad = magnitude > 0.0 ? std::max(margin * span, margin * magnitude - span / 2.0) : 1.0;
  std::ostringstream s;
  s.precision(10);
  s << '[' << r.lo - pad << ':' << r.hi + pad << ']';
  return s.str();
}

std::string gnuplotShade(double from_s, double to_s, const std::string& rgb, const std::string& text,
                         double label_y) {
  std::ostringstream s;
  s.precision(10);
  s << "set object rectangle from first " << from_s << ", graph 0 to first " << to_s
    << ", graph 1 fc rgb '" << rgb << "' fs transparent solid 0.15 noborder behind\n";
  if (!text.empty()) {
    s << "set label " << gnuplotQuoted(text) << " at first " << from_s << ", graph " << label_y
      << " offset 0.5,0 left front\n";
  }
  return s.str();
}

void runGnuplot(const std::string& script_path) {
  const std::string gnuplot = findGnuplot();
  if (gnuplot.empty()) throw std::runtime_error("gnuplot not found on PATH (apt-get install gnuplot-nox)");
  const std::string errors = script_path + ".err";
  const std::string command = shellQuoted(gnuplot) + " " + shellQuoted(script_path) + " 2> " + shellQuoted(errors);
  const int rc = std::system(command.c_str());
  std::string message;
  {
    std::ifstream err(errors);
    std::ostringstream e;
    e << err.rdbuf();
    message = e.str();
  }
  std::error_code ec;
  fs::remove(errors, ec);
  if (rc != 0) throw std::runtime_error("gnuplot failed on " + script_path + " (status " + std::to_string(rc) + "): " + message);
}

}  // namespace rovercosim::logger
