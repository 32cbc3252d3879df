// The standard plots of a run (docs/telemetry.md), drawn with gnuplot: normal force per wheel, eta,
// slip and drawbar pull vs simulation time, and, across several recordings, steady-state
// drawbar pull vs eta. Axes are labelled with SI units. The settling and the steady window are
// shaded, and the y axis is set by the data after settling: the settling transient (wheels
// dropped onto the soil) is several times larger than anything after it and would flatten it.
#pragma once

#include <string>
#include <vector>

#include "rovercosim/logger/build_info.hpp"
#include "rovercosim/logger/step_record.hpp"
#include "rovercosim/logger/summary.hpp"

namespace rovercosim::logger {

/// How long the rover takes to roll steadily once settling ends and the wheels are released:
/// in the scenarios of scenarios/ the drawbar pull swings between about -200 and 760 N for the
/// first 0.25 s and is within 0.5 % of the value it settles to after 0.5 s. Shaded, and left out
/// of the y ranges like the settling.
inline constexpr double kReleaseTransient_s = 0.5;

/// One recording to plot: a legend label, its steps and its steady-state summary.
struct PlotInput {
  std::string label;                           ///< legend text (e.g. scenario or file name)
  const std::vector<StepRecord>* steps = nullptr;  ///< not null, ascending time
  RunSummary summary;                          ///< drawbar pull vs eta; its steady window is shaded
  double settle_s = 0.0;  ///< settling ends here [s] (scenario settle_s): shaded, left out of the y ranges
};

/// Output formats and size of the plots.
struct PlotParams {
  bool png = true;             ///< write NAME.png (pngcairo)
  bool svg = true;             ///< write NAME.svg
  int width_px = 1000;         ///< image width [px]; 200 .. 8000
  int height_px = 600;         ///< image height [px]; 200 .. 8000
  std::size_t max_points = 4000;  ///< per recording and curve; longer series are decimated; >= 10
  std::string commit = buildCommit();  ///< named in every title
  double release_s = kReleaseTransient_s;  ///< y ranges start this long after settle_s [s]; 0 .. 60
  /// Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

/// The spans of a run that its time plots shade [s].
struct RunSpans {
  double first_s = 0.0;     ///< the first step
  double settle_s = 0.0;    ///< settling ends (the scenario's settle_s)
  double settled_s = 0.0;   ///< the release after it ends; the y ranges start here
  double steady_start_s = 0.0, steady_end_s = 0.0;  ///< the summary's steady window
  std::vector<SteadyWindow> windows;  ///< its further named windows (shaded and labelled by name)
};

/// gnuplot commands that shade the settling (grey), the release (light grey) and the steady
/// window (green) of every run behind the next plots, each distinct span once and each kind
/// labelled once (several runs' labels would overprint). Empty spans are left out.
std::string gnuplotRunShading(const std::vector<RunSpans>& runs);

/// Columns of the per-step table (columns.hpp) the standard plots draw, by name.
std::vector<std::string> standardPlotColumns();

/// The gnuplot script of the standard plots and the images it writes into `out_dir`.
struct PlotScript {
  std::string text;
  std::vector<std::string> outputs;
};

/// The script writeStandardPlots runs (public so that tests can check what the plots show):
/// input i's curves read `data_files[i]` (time, then standardPlotColumns() in order), and
/// drawbar_vs_nfd reads `steady_file` (eta, drawbar pull, label per input). Wheel pairs (FL FR,
/// ...) share a colour, left solid and right dashed, or are one curve "front (L=R)" where the
/// two agree within 0.3 % of the figure's y span (about a line's width) once settled.
PlotScript standardPlotScript(const std::vector<PlotInput>& inputs, const std::vector<std::string>& data_files,
                              const std::string& steady_file, const std::string& out_dir, const PlotParams& params);

/// Writes normal_forces, nfd, slip, drawbar_pull (and, with two or more inputs,
/// drawbar_vs_nfd) into `out_dir` in the chosen formats; returns the files written.
/// Throws std::runtime_error when gnuplot is missing or fails (its message included), and
/// std::invalid_argument for no inputs or bad params.
std::vector<std::string> writeStandardPlots(const std::vector<PlotInput>& inputs, const std::string& out_dir,
                                            const PlotParams& params = {});

}  // namespace rovercosim::logger
