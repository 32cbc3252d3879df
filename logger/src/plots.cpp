// gnuplot driver for the standard plots: data go to temporary files next to the plots, one
// script draws every figure, the temporaries are removed afterwards.
#include "rovercosim/logger/plots.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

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

namespace {

// gnuplot single-quoted string: '' escapes a quote.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

const char* const kWheel[6] = {"FL", "FR", "ML", "MR", "RL", "RR"};

// Columns: 1 t, 2-7 normal N, 8 eta N, 9-14 slip, 15 total drawbar pull N.
void writeData(const fs::path& path, const std::vector<StepRecord>& steps, std::size_t max_points) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot write plot data");
  out.precision(10);
  const std::size_t stride = steps.size() > max_points ? (steps.size() + max_points - 1) / max_points : 1;
  for (std::size_t i = 0; i < steps.size(); i += stride) {
    const StepRecord& r = steps[i];
    out << r.kinematics.time_s;
    for (double v : r.contacts.force_normal_N) out << ' ' << v;
    out << ' ' << normalForceDispersion(r.contacts.force_normal_N, false);
    double total = 0.0;
    for (double v : r.contacts.slip) out << ' ' << v;
    for (double v : r.contacts.force_lon_N) total += v;
    out << ' ' << total << '\n';
  }
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

// POSIX shell single-quoted word.
std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'' ? std::string("'\\''") : std::string(1, c));
  return out + "'";
}

}  // namespace

std::vector<std::string> writeStandardPlots(const std::vector<PlotInput>& inputs, const std::string& out_dir,
                                            const PlotParams& params) {
  params.validate();
  if (inputs.empty()) throw std::invalid_argument("writeStandardPlots: no recordings given");
  for (const auto& in : inputs) {
    if (in.steps == nullptr || in.steps->empty()) {
      throw std::invalid_argument("writeStandardPlots: recording '" + in.label + "' has no steps");
    }
  }
  const std::string gnuplot = findGnuplot();
  if (gnuplot.empty()) throw std::runtime_error("gnuplot not found on PATH (apt-get install gnuplot-nox)");
  fs::create_directories(out_dir);
  const fs::path dir(out_dir);
  const std::string tag = ".plot_" + std::to_string(::getpid());
  std::vector<fs::path> temporaries;
  std::vector<std::string> data;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const fs::path p = dir / (tag + "_" + std::to_string(i) + ".dat");
    temporaries.push_back(p);
    writeData(p, *inputs[i].steps, params.max_points);
    data.push_back(quoted(p.string()));
  }
  const bool many = inputs.size() > 1;
  const auto label = [&](std::size_t i, const std::string& what) {
    return quoted(many ? inputs[i].label + " " + what : what);
  };
  std::ostringstream s;
  s << "set encoding utf8\nset grid\nset key outside right top\n"
    << "set xlabel 'Simulation time t [s]'\n";
  struct Figure {
    std::string name, title, ylabel;
    std::string body;  // plot command arguments
  };
  std::vector<Figure> figures;
  {
    std::ostringstream b;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      for (int w = 0; w < 6; ++w) {
        if (i + w > 0) b << ", ";
        b << data[i] << " using 1:" << (2 + w) << " with lines title " << label(i, kWheel[w]);
      }
    }
    figures.push_back({"normal_forces", "Wheel normal forces", "Normal force F_N [N]", b.str()});
  }
  {
    std::ostringstream b;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      if (i > 0) b << ", ";
      b << data[i] << " using 1:8 with lines title " << label(i, "η");
    }
    figures.push_back({"nfd", "Normal force dispersion η (population form)", "η [N]", b.str()});
  }
  {
    std::ostringstream b;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      for (int w = 0; w < 6; ++w) {
        if (i + w > 0) b << ", ";
        b << data[i] << " using 1:" << (9 + w) << " with lines title " << label(i, kWheel[w]);
      }
    }
    figures.push_back({"slip", "Wheel longitudinal slip", "Slip s [1]", b.str()});
  }
  {
    std::ostringstream b;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      if (i > 0) b << ", ";
      b << data[i] << " using 1:15 with lines title " << label(i, "total");
    }
    figures.push_back({"drawbar_pull", "Drawbar pull (sum over the six wheels)", "Drawbar pull F_DP [N]", b.str()});
  }
  std::vector<std::string> written;
  const auto emit = [&](const Figure& f, const std::string& prelude) {
    for (int fmt = 0; fmt < 2; ++fmt) {
      if ((fmt == 0 && !params.png) || (fmt == 1 && !params.svg)) continue;
      const fs::path file = dir / (f.name + (fmt == 0 ? ".png" : ".svg"));
      s << (fmt == 0 ? "set terminal pngcairo noenhanced size " : "set terminal svg noenhanced size ")
        << params.width_px << ',' << params.height_px << "\n"
        << "set output " << quoted(file.string()) << "\n"
        << prelude << "set title " << quoted(f.title) << "\nset ylabel " << quoted(f.ylabel) << "\n"
        << "plot " << f.body << "\nset output\n";
      written.push_back(file.string());
    }
  };
  for (const auto& f : figures) emit(f, "");
  if (many) {
    const fs::path p = dir / (tag + "_steady.dat");
    temporaries.push_back(p);
    std::ofstream out(p);
    out.precision(10);
    for (const auto& in : inputs) {
      out << in.summary.nfd_N << ' ' << in.summary.drawbar_pull_N << ' ' << quoted(in.label) << '\n';
    }
    out.close();
    Figure f{"drawbar_vs_nfd", "Steady-state drawbar pull vs normal force dispersion", "Drawbar pull F_DP [N]",
             quoted(p.string()) + " using 1:2 with linespoints pointtype 7 title 'recordings', " + quoted(p.string()) +
                 " using 1:2:3 with labels offset 1,1 notitle"};
    emit(f, "set xlabel 'Normal force dispersion η [N]'\n");
  }
  const fs::path script = dir / (tag + ".gp");
  const fs::path errors = dir / (tag + ".err");
  temporaries.push_back(script);
  temporaries.push_back(errors);
  {
    std::ofstream out(script);
    out << s.str();
    if (!out) throw std::runtime_error(script.string() + ": cannot write gnuplot script");
  }
  const std::string command =
      shellQuoted(gnuplot) + " " + shellQuoted(script.string()) + " 2> " + shellQuoted(errors.string());
  const int rc = std::system(command.c_str());
  std::string message;
  {
    std::ifstream err(errors);
    std::ostringstream e;
    e << err.rdbuf();
    message = e.str();
  }
  std::error_code ec;
  for (const auto& t : temporaries) fs::remove(t, ec);
  if (rc != 0) throw std::runtime_error("gnuplot failed (status " + std::to_string(rc) + "): " + message);
  for (const auto& f : written) {
    if (!fs::exists(f) || fs::file_size(f) == 0) throw std::runtime_error("gnuplot wrote no " + f + ": " + message);
  }
  return written;
}

}  // namespace rovercosim::logger
