// The standard plots of a run (docs/telemetry.md), drawn with gnuplot: normal force per wheel, eta,
// slip and drawbar pull vs simulation time, and, across several recordings, steady-state
// drawbar pull vs eta. Axes are labelled with SI units.
#pragma once

#include <string>
#include <vector>

#include "rovercosim/logger/step_record.hpp"
#include "rovercosim/logger/summary.hpp"

namespace rovercosim::logger {

/// One recording to plot: a legend label, its steps and its steady-state summary.
struct PlotInput {
  std::string label;                           ///< legend text (e.g. scenario or file name)
  const std::vector<StepRecord>* steps = nullptr;  ///< not null, ascending time
  RunSummary summary;                          ///< for drawbar pull vs eta
};

/// Output formats and size of the plots.
struct PlotParams {
  bool png = true;             ///< write NAME.png (pngcairo)
  bool svg = true;             ///< write NAME.svg
  int width_px = 1000;         ///< image width [px]; 200 .. 8000
  int height_px = 600;         ///< image height [px]; 200 .. 8000
  std::size_t max_points = 4000;  ///< per recording and curve; longer series are decimated; >= 10
  /// Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

/// Columns of the per-step table (columns.hpp) the standard plots draw, by name.
std::vector<std::string> standardPlotColumns();

/// Writes normal_forces, nfd, slip, drawbar_pull (and, with two or more inputs,
/// drawbar_vs_nfd) into `out_dir` in the chosen formats; returns the files written.
/// Throws std::runtime_error when gnuplot is missing or fails (its message included), and
/// std::invalid_argument for no inputs or bad params.
std::vector<std::string> writeStandardPlots(const std::vector<PlotInput>& inputs, const std::string& out_dir,
                                            const PlotParams& params = {});

}  // namespace rovercosim::logger
