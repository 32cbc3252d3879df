// The standard plots: one data file per recording (the columns the figures ask for, by name),
// one gnuplot script for every figure, the temporaries removed afterwards. The script is made
// from the recordings themselves (y ranges after settling, which wheel pairs agree), not only
// from the decimated data files.
#include "rovercosim/logger/plots.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "rovercosim/logger/columns.hpp"
#include "rovercosim/logger/gnuplot.hpp"

namespace rovercosim::logger {
namespace fs = std::filesystem;

void PlotParams::validate() const {
  if (width_px < 200 || width_px > 8000) {
    throw std::invalid_argument("PlotParams.width_px = " + std::to_string(width_px) + " outside [200, 8000]");
  }
  if (height_px < 200 || height_px > 8000) {
    throw std::invalid_argument("PlotParams.height_px = " + std::to_string(height_px) + " outside [200, 8000]");
  }
  if (max_points < 10) {
    throw std::invalid_argument("PlotParams.max_points = " + std::to_string(max_points) + " below 10");
  }
  if (!png && !svg) throw std::invalid_argument("PlotParams: neither png nor svg chosen");
  if (!(release_s >= 0.0 && release_s <= 60.0)) {
    throw std::invalid_argument("PlotParams.release_s = " + std::to_string(release_s) + " outside [0, 60]");
  }
}

namespace {

/// A time-history figure: one line per column (per recording).
struct Figure {
  const char* name;
  const char* title;
  const char* ylabel;
  std::vector<std::pair<std::string, std::string>> lines;  ///< {column, legend}
  bool wheel_pairs = false;  ///< lines are the wheels FL FR ML MR RL RR: left and right of each axle
};

std::vector<std::pair<std::string, std::string>> perWheel(const char* suffix) {
  std::vector<std::pair<std::string, std::string>> lines;
  for (auto w : kWheelNames) lines.push_back({std::string(w) + "_" + suffix, std::string(w)});
  return lines;
}

const std::vector<Figure>& figures() {
  static const std::vector<Figure> f = {
      {"normal_forces", "Wheel normal forces", "Normal force F_N [N]", perWheel("normal_N"), true},
      {"nfd", "Normal force dispersion η (population form)", "η [N]", {{"nfd_N", "η"}}},
      {"slip", "Wheel longitudinal slip", "Slip s [1]", perWheel("slip"), true},
      {"drawbar_pull", "Drawbar pull (sum over the six wheels)", "Drawbar pull F_DP [N]", {{"total_drawbar_N", "total"}}},
  };
  return f;
}

// kWheelNames holds each axle's left wheel, then its right one.
constexpr const char* kAxleNames[kWheelCount / 2] = {"front", "middle", "rear"};

/// Indices in stepColumns() of the figure's columns.
std::vector<std::size_t> columnsOf(const Figure& f) {
  std::vector<std::size_t> cols;
  for (const auto& line : f.lines) cols.push_back(requireColumn(line.first, "standard plots"));
  return cols;
}

// Columns of a data file: time, then every figure's columns in figure order.
std::vector<std::size_t> dataColumns() {
  std::vector<std::size_t> cols = {requireColumn("time_s", "standard plots")};
  for (const Figure& f : figures()) {
    const std::vector<std::size_t> c = columnsOf(f);
    cols.insert(cols.end(), c.begin(), c.end());
  }
  return cols;
}

void writeData(const fs::path& path, const std::vector<StepRecord>& steps, std::size_t max_points) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot write plot data");
  out.precision(10);
  const auto& columns = stepColumns();
  const std::vector<std::size_t> cols = dataColumns();
  const std::size_t stride = steps.size() > max_points ? (steps.size() + max_points - 1) / max_points : 1;
  for (std::size_t i = 0; i < steps.size(); i += stride) {
    for (std::size_t k = 0; k < cols.size(); ++k) out << (k ? " " : "") << columns[cols[k]].value(steps[i]);
    out << '\n';
  }
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

double timeOf(const StepRecord& r) { return r.kinematics.time_s; }

/// Where the y axes start reading recording `in`: after its settling and the release that
/// follows it (`release_s`); for a recording that ends sooner, after settling, or from its first step.
double settledFrom(const PlotInput& in, double release_s) {
  const double end = timeOf(in.steps->back());
  if (end >= in.settle_s + release_s) return in.settle_s + release_s;
  if (end >= in.settle_s) return in.settle_s;
  return -std::numeric_limits<double>::infinity();
}

/// The figure's values over every recording once settled: what its y axis shows.
ValueRange settledRange(const Figure& f, const std::vector<PlotInput>& inputs, double release_s) {
  const auto& columns = stepColumns();
  const std::vector<std::size_t> cols = columnsOf(f);
  ValueRange r;
  for (const PlotInput& in : inputs) {
    const double from = settledFrom(in, release_s);
    for (const StepRecord& step : *in.steps) {
      if (timeOf(step) < from) continue;
      for (std::size_t c : cols) r.add(columns[c].value(step));
    }
  }
  return r;
}

/// Columns `left` and `right` (indices in stepColumns()) within `tolerance` at every step from
/// `from_s` on (before it they are drawn off the y range anyway).
bool sidesAgree(const std::vector<StepRecord>& steps, std::size_t left, std::size_t right, double tolerance,
                double from_s) {
  const auto& columns = stepColumns();
  for (const StepRecord& step : steps) {
    if (timeOf(step) < from_s) continue;
    if (!(std::fabs(columns[left].value(step) - columns[right].value(step)) <= tolerance)) return false;
  }
  return true;
}

/// The plot clauses of one figure for recording `i`, whose columns start at data column `column`.
std::string curves(const Figure& f, const std::vector<PlotInput>& inputs, std::size_t i, const std::string& data,
                   int column, double tolerance, double release_s) {
  const bool many = inputs.size() > 1;
  const std::string prefix = many ? inputs[i].label + " " : "";
  std::ostringstream body;
  const auto clause = [&](std::size_t l, const std::string& legend, std::size_t colour, int dash) {
    body << (body.tellp() > 0 ? ", " : "") << data << " using 1:" << column + static_cast<int>(l) << " with lines lw 1.5 "
         << gnuplotLineStyle(colour, dash) << " title " << gnuplotQuoted(prefix + legend);
  };
  if (!f.wheel_pairs) {
    for (std::size_t l = 0; l < f.lines.size(); ++l) clause(l, f.lines[l].second, i * f.lines.size() + l, 1);
    return body.str();
  }
  // One colour per axle (per recording), left solid and right dashed; one curve when they agree.
  const std::vector<std::size_t> cols = columnsOf(f);
  for (std::size_t a = 0; a < f.lines.size() / 2; ++a) {
    const std::size_t colour = i * (f.lines.size() / 2) + a;
    if (sidesAgree(*inputs[i].steps, cols[2 * a], cols[2 * a + 1], tolerance, settledFrom(inputs[i], release_s))) {
      clause(2 * a, std::string(kAxleNames[a]) + " (L=R)", colour, 1);
    } else {
      clause(2 * a, f.lines[2 * a].second, colour, 1);
      clause(2 * a + 1, f.lines[2 * a + 1].second, colour, 2);
    }
  }
  return body.str();
}

/// What recording `in` shades.
RunSpans spansOf(const PlotInput& in, double release_s) {
  RunSpans r{timeOf(in.steps->front()), in.settle_s, settledFrom(in, release_s), in.summary.steady_start_s,
             in.summary.steady_end_s, {}};
  for (const WindowSummary& w : in.summary.windows) {
    r.windows.push_back({w.name, w.stats.steady_start_s, w.stats.steady_end_s});
  }
  return r;
}

/// "FIGURE: scenario (commit C)"; several recordings are counted (the legend names them: their
/// names in the title would run off the image).
std::string titleOf(const std::string& figure, const std::vector<PlotInput>& inputs, const PlotParams& params) {
  const std::string what = inputs.size() == 1 ? inputs[0].label : std::to_string(inputs.size()) + " recordings";
  return figure + ": " + what + " (commit " + params.commit + ")";
}

}  // namespace

std::string gnuplotRunShading(const std::vector<RunSpans>& runs) {
  enum Kind { kSettling, kRelease };
  std::set<std::tuple<double, double, Kind>> spans;
  // Steady windows, the main one and the further named ones (e.g. one per torque level).
  std::set<std::tuple<double, double, std::string>> windows;
  for (const RunSpans& r : runs) {
    if (r.settle_s > r.first_s) spans.insert({r.first_s, r.settle_s, kSettling});
    if (r.settled_s > r.settle_s) spans.insert({std::max(r.settle_s, r.first_s), r.settled_s, kRelease});
    windows.insert({r.steady_start_s, r.steady_end_s, "steady window"});
    for (const SteadyWindow& w : r.windows) windows.insert({w.start_s, w.end_s, w.name});
  }
  std::string s;
  std::set<Kind> labelled;
  for (const auto& [from, to, kind] : spans) {
    const bool first = labelled.insert(kind).second;
    if (kind == kSettling) s += gnuplotShade(from, to, "#7f7f7f", first ? "settling" : "");
    if (kind == kRelease) s += gnuplotShade(from, to, "#bfbfbf", first ? "release" : "", 0.90);
  }
  std::set<std::string> said;  // each name once: several runs' labels would overprint
  for (const auto& [from, to, name] : windows) {
    if (to > from) s += gnuplotShade(from, to, "#2ca02c", said.insert(name).second ? name : "");
  }
  return s;
}

std::vector<std::string> standardPlotColumns() {
  std::vector<std::string> names = {"time_s"};
  for (const Figure& f : figures()) {
    for (const auto& line : f.lines) names.push_back(line.first);
  }
  return names;
}

PlotScript standardPlotScript(const std::vector<PlotInput>& inputs, const std::vector<std::string>& data_files,
                              const std::string& steady_file, const std::string& out_dir, const PlotParams& params) {
  const fs::path dir(out_dir);
  PlotScript script;
  std::ostringstream s;
  s << "set encoding utf8\nset grid\nset key outside right top\n";
  const auto emit = [&](const std::string& name, const std::string& title, const std::string& ylabel,
                        const std::string& prelude, const std::string& body) {
    for (const bool png : {true, false}) {
      if ((png && !params.png) || (!png && !params.svg)) continue;
      const fs::path file = dir / (name + (png ? ".png" : ".svg"));
      s << (png ? "set terminal pngcairo noenhanced size " : "set terminal svg noenhanced size ") << params.width_px
        << ',' << params.height_px << "\nset output " << gnuplotQuoted(file.string()) << "\n"
        << prelude << "set title " << gnuplotQuoted(titleOf(title, inputs, params)) << "\nset ylabel "
        << gnuplotQuoted(ylabel) << "\n"
        << "plot " << body << "\nset output\n";
      script.outputs.push_back(file.string());
    }
  };
  std::vector<RunSpans> spans;
  for (const PlotInput& in : inputs) spans.push_back(spansOf(in, params.release_s));
  const std::string shades = gnuplotRunShading(spans);
  int column = 2;  // column 1 of every data file is the time
  for (const Figure& f : figures()) {
    const ValueRange range = settledRange(f, inputs, params.release_s);
    // Lines closer than 0.3 % of the y span (about a line's width) are one line to the eye.
    const double tolerance = range.empty() ? 0.0 : 3e-3 * (range.hi - range.lo);
    std::string body;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      body += (i ? ", " : "") + curves(f, inputs, i, gnuplotQuoted(data_files.at(i)), column, tolerance, params.release_s);
    }
    column += static_cast<int>(f.lines.size());
    emit(f.name, f.title, f.ylabel,
         "unset object\nunset label\nset xlabel 'Simulation time t [s]'\nset yrange " + gnuplotRange(range) + "\n" + shades,
         body);
  }
  if (inputs.size() > 1) {
    const std::string q = gnuplotQuoted(steady_file);
    emit("drawbar_vs_nfd", "Steady-state drawbar pull vs normal force dispersion", "Drawbar pull F_DP [N]",
         "unset object\nunset label\nset yrange [*:*]\nset xlabel 'Normal force dispersion η [N]'\n",
         q + " using 1:2 with linespoints pointtype 7 " + gnuplotLineStyle(0) + " title 'recordings', " + q +
             " using 1:2:3 with labels offset 1,1 notitle");
  }
  script.text = s.str();
  return script;
}

std::vector<std::string> writeStandardPlots(const std::vector<PlotInput>& inputs, const std::string& out_dir,
                                            const PlotParams& params) {
  params.validate();
  if (inputs.empty()) throw std::invalid_argument("writeStandardPlots: no recordings given");
  for (const auto& in : inputs) {
    if (in.steps == nullptr || in.steps->empty()) {
      throw std::invalid_argument("writeStandardPlots: recording '" + in.label + "' has no steps");
    }
  }
  if (findGnuplot().empty()) throw std::runtime_error("gnuplot not found on PATH (apt-get install gnuplot-nox)");
  fs::create_directories(out_dir);
  const fs::path dir(out_dir);
  const std::string tag = ".plot_" + std::to_string(::getpid());
  std::vector<fs::path> temporaries;
  std::vector<std::string> data;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const fs::path p = dir / (tag + "_" + std::to_string(i) + ".dat");
    temporaries.push_back(p);
    writeData(p, *inputs[i].steps, params.max_points);
    data.push_back(p.string());
  }
  const fs::path steady = dir / (tag + "_steady.dat");
  if (inputs.size() > 1) {
    temporaries.push_back(steady);
    std::ofstream out(steady);
    out.precision(10);
    for (const auto& in : inputs) {
      // A data file quotes strings with "; a " inside the label becomes '.
      std::string label = in.label;
      std::replace(label.begin(), label.end(), '"', '\'');
      out << in.summary.nfd_N << ' ' << in.summary.drawbar_pull_N << " \"" << label << "\"\n";
    }
  }
  const PlotScript plot = standardPlotScript(inputs, data, steady.string(), out_dir, params);
  const fs::path script = dir / (tag + ".gp");
  temporaries.push_back(script);
  {
    std::ofstream out(script);
    out << plot.text;
    if (!out) throw std::runtime_error(script.string() + ": cannot write gnuplot script");
  }
  std::string failure;
  try {
    runGnuplot(script.string());
  } catch (const std::runtime_error& e) {
    failure = e.what();
  }
  std::error_code ec;
  for (const auto& t : temporaries) fs::remove(t, ec);
  if (!failure.empty()) throw std::runtime_error(failure);
  for (const auto& f : plot.outputs) {
    if (!fs::exists(f) || fs::file_size(f) == 0) throw std::runtime_error("gnuplot wrote no " + f);
  }
  return plot.outputs;
}

}  // namespace rovercosim::logger
