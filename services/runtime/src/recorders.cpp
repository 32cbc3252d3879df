#include "rovercosim/runtime/recorders.hpp"

#include <filesystem>
#include <iostream>

#include "rovercosim/logger/async_sink.hpp"
#include "rovercosim/logger/columns.hpp"
#include "rovercosim/logger/gnuplot.hpp"
#include "rovercosim/logger/plots.hpp"
#include "rovercosim/logger/telemetry.hpp"

namespace rovercosim::runtime {
namespace {

namespace fs = std::filesystem;

}  // namespace

logger::RunHeaderInfo runHeaderOf(const RunSetup& setup, const std::string& vendors, const std::string& mode) {
  logger::RunHeaderInfo h;
  h.run_id = setup.run_id;
  h.scenario_name = setup.scenario_name;
  h.scenario_json = setup.scenario_json;
  h.vendors = vendors;
  h.mode = mode;
  h.total_steps = setup.total_steps;
  h.settle_s = setup.settle_s;
  h.summary = setup.summary;
  return h;
}

logger::SceneGeometry sceneGeometryOf(const RunSetup& setup) {
  const plant::RoverParams& r = setup.plant.rover;
  logger::SceneGeometry g;
  g.slope_rad = setup.plant.slope_rad;
  g.wheel_radius_m = r.wheel_radius_m;
  g.wheel_width_m = r.wheel_width_m;
  g.body_size_m = {r.body_box_length_m, r.body_box_width_m, r.body_box_height_m};
  // Layout heights are measured from the ground; the body frame sits at body_origin_height_m.
  const double z0 = r.body_origin_height_m;
  g.bogie_pivot_m = {{{r.side_pivot_x_m, -r.side_pivot_y_m, r.side_pivot_height_m - z0},
                      {r.side_pivot_x_m, r.side_pivot_y_m, r.side_pivot_height_m - z0},
                      {r.rear_wheel_x_m, 0.0, r.rear_pivot_height_m - z0}}};
  g.nominal_normal_force_N = r.totalMassKg() * setup.plant.gravity_m_s2 / 6.0;
  return g;
}

std::vector<std::unique_ptr<logger::StepSink>> makeRecorders(const RunSetup& setup, const std::string& out_dir,
                                                             const RecorderOptions& options) {
  std::vector<std::unique_ptr<logger::StepSink>> sinks;
  if (options.csv) sinks.push_back(std::make_unique<logger::CsvRecorder>((fs::path(out_dir) / kTimeseriesFileName).string()));
  if (options.mcap) {
    std::optional<logger::SceneGeometry> scene;
    if (options.scene) scene = sceneGeometryOf(setup);
    sinks.push_back(std::make_unique<logger::McapRecorder>((fs::path(out_dir) / kTelemetryFileName).string(),
                                                           runHeaderOf(setup, options.vendors, options.mode),
                                                           logger::McapWriterParams{}, scene));
  }
  if (options.writer_thread && !sinks.empty()) {
    std::vector<std::unique_ptr<logger::StepSink>> async;
    async.push_back(std::make_unique<logger::AsyncStepSink>(std::move(sinks)));
    return async;
  }
  return sinks;
}

namespace {
/// Largest recording the end-of-run plots are drawn from (about 300 simulated seconds at 1 ms).
constexpr std::uintmax_t kMaxPlottedRecordingBytes = 1024ull * 1024 * 1024;
}  // namespace

void writeRunOutputs(const RunSetup& setup, const std::string& out_dir, const RecorderOptions& options) {
  if (!options.plots) return;
  try {
    const fs::path recording = fs::path(out_dir) / kTelemetryFileName;
    if (!options.mcap || !fs::exists(recording)) {
      std::cerr << "plots: skipped, they are drawn from " << recording.string() << " (not recorded)\n";
      return;
    }
    if (logger::findGnuplot().empty()) {
      std::cerr << "plots: skipped, gnuplot not found on PATH (apt-get install gnuplot-nox)\n";
      return;
    }
    // The plots read the whole recording back into memory (about twice its size): a long
    // run's would not fit (docs/NOTES.md, "Soak and memory").
    if (const auto bytes = fs::file_size(recording); bytes > kMaxPlottedRecordingBytes) {
      std::cerr << "plots: skipped, " << recording.string() << " is " << bytes / (1024 * 1024)
                << " MiB; they are drawn for recordings up to " << kMaxPlottedRecordingBytes / (1024 * 1024)
                << " MiB (reading one back takes about twice its size in memory)\n";
      return;
    }
    const logger::Recording rec = logger::readRecording(recording.string());
    if (rec.steps.empty()) {
      std::cerr << "plots: skipped, " << recording.string() << " holds no complete step\n";
      return;
    }
    logger::PlotInput input;
    input.label = setup.scenario_name;
    input.steps = &rec.steps;
    input.summary = logger::summarizeRecording(rec, logger::summaryConfigOf(rec));
    input.settle_s = setup.settle_s;
    const auto files = logger::writeStandardPlots({input}, (fs::path(out_dir) / kPlotsDirName).string());
    std::cerr << "plots: wrote " << files.size() << " files into " << (fs::path(out_dir) / kPlotsDirName).string()
              << '\n';
  } catch (const std::exception& e) {
    std::cerr << "plots: not written: " << e.what() << '\n';
  }
}

}  // namespace rovercosim::runtime
