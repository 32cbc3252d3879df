// The standard plots: one data file per recording (the columns the figures ask for, by name),
// one gnuplot script for every figure, the temporaries removed afterwards.
#include "rovercosim/logger/plots.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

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
}

namespace {

/// A time-history figure: one line per column (per recording).
struct Figure {
  const char* name;
  const char* title;
  const char* ylabel;
  std::vector<std::pair<std::string, std::string>> lines;  ///< {column, legend}
};

std::vector<std::pair<std::string, std::string>> perWheel(const char* suffix) {
  std::vector<std::pair<std::string, std::string>> lines;
  for (auto w : kWheelNames) lines.push_back({std::string(w) + "_" + suffix, std::string(w)});
  return lines;
}

const std::vector<Figure>& figures() {
  static const std::vector<Figure> f = {
      {"normal_forces", "Wheel normal forces", "Normal force F_N [N]", perWheel("normal_N")},
      {"nfd", "Normal force dispersion η (population form)", "η [N]", {{"nfd_N", "η"}}},
      {"slip", "Wheel longitudinal slip", "Slip s [1]", perWheel("slip")},
      {"drawbar_pull", "Drawbar pull (sum over the six wheels)", "Drawbar pull F_DP [N]", {{"total_drawbar_N", "total"}}},
  };
  return f;
}

// Columns of a data file: time, then every figure's columns in figure order.
std::vector<std::size_t> dataColumns() {
  std::vector<std::size_t> cols = {requireColumn("time_s", "standard plots")};
  for (const Figure& f : figures()) {
    for (const auto& line : f.lines) cols.push_back(requireColumn(line.first, "standard plots"));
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

}  // namespace

std::vector<std::string> standardPlotColumns() {
  std::vector<std::string> names = {"time_s"};
  for (const Figure& f : figures()) {
    for (const auto& line : f.lines) names.push_back(line.first);
  }
  return names;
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
    data.push_back(gnuplotQuoted(p.string()));
  }
  const bool many = inputs.size() > 1;
  std::ostringstream s;
  s << "set encoding utf8\nset grid\nset key outside right top\n"
    << "set xlabel 'Simulation time t [s]'\n";
  std::vector<std::string> written;
  const auto emit = [&](const std::string& name, const std::string& title, const std::string& ylabel,
                        const std::string& prelude, const std::string& body) {
    for (const bool png : {true, false}) {
      if ((png && !params.png) || (!png && !params.svg)) continue;
      const fs::path file = dir / (name + (png ? ".png" : ".svg"));
      s << (png ? "set terminal pngcairo noenhanced size " : "set terminal svg noenhanced size ") << params.width_px
        << ',' << params.height_px << "\nset output " << gnuplotQuoted(file.string()) << "\n"
        << prelude << "set title " << gnuplotQuoted(title) << "\nset ylabel " << gnuplotQuoted(ylabel) << "\n"
        << "plot " << body << "\nset output\n";
      written.push_back(file.string());
    }
  };
  int column = 2;  // column 1 of every data file is the time
  for (const Figure& f : figures()) {
    std::ostringstream body;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      for (std::size_t l = 0; l < f.lines.size(); ++l) {
        if (i + l > 0) body << ", ";
        const std::string& legend = f.lines[l].second;
        body << data[i] << " using 1:" << (column + static_cast<int>(l)) << " with lines title "
             << gnuplotQuoted(many ? inputs[i].label + " " + legend : legend);
      }
    }
    column += static_cast<int>(f.lines.size());
    emit(f.name, f.title, f.ylabel, "", body.str());
  }
  if (many) {
    const fs::path p = dir / (tag + "_steady.dat");
    temporaries.push_back(p);
    std::ofstream out(p);
    out.precision(10);
    for (const auto& in : inputs) {
      out << in.summary.nfd_N << ' ' << in.summary.drawbar_pull_N << ' ' << gnuplotQuoted(in.label) << '\n';
    }
    out.close();
    const std::string q = gnuplotQuoted(p.string());
    emit("drawbar_vs_nfd", "Steady-state drawbar pull vs normal force dispersion", "Drawbar pull F_DP [N]",
         "set xlabel 'Normal force dispersion η [N]'\n",
         q + " using 1:2 with linespoints pointtype 7 title 'recordings', " + q + " using 1:2:3 with labels offset 1,1 notitle");
  }
  const fs::path script = dir / (tag + ".gp");
  temporaries.push_back(script);
  {
    std::ofstream out(script);
    out << s.str();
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
  for (const auto& f : written) {
    if (!fs::exists(f) || fs::file_size(f) == 0) throw std::runtime_error("gnuplot wrote no " + f);
  }
  return written;
}

}  // namespace rovercosim::logger
