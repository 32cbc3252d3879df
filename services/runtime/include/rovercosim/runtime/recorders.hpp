// What a run records into its output directory, in every shell: the logger sinks (per-step
// CSV, MCAP telemetry) and the files written after the run (plots). The monolithic runner and
// the distributed logger node both call these, so their outputs are the same.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rovercosim/logger/step_record.hpp"
#include "rovercosim/logger/telemetry.hpp"
#include "rovercosim/runtime/run_setup.hpp"

namespace rovercosim::runtime {

/// Which recorders a run uses, and what its run header says about it.
struct RecorderOptions {
  bool csv = true;    ///< DIR/timeseries.csv
  bool mcap = true;   ///< DIR/telemetry.mcap
  bool plots = true;  ///< standard plots after the run (DIR/plots/*.png, *.svg; needs mcap)
  bool scene = true;  ///< the 3D scene in the recording (foxglove.SceneUpdate, FrameTransforms)
  /// CSV and MCAP fed from a writer thread of their own (logger::AsyncStepSink), overlapping
  /// the step; false: on the logger's thread, within the step. The bytes are the same.
  bool writer_thread = true;
  std::string vendors = "memory";  ///< recorded in the run header
  std::string mode = "monolithic"; ///< recorded in the run header
};

/// File name of the per-step CSV inside a run's output directory.
inline constexpr const char* kTimeseriesFileName = "timeseries.csv";
/// File name of the MCAP recording inside a run's output directory.
inline constexpr const char* kTelemetryFileName = "telemetry.mcap";
/// Sub-directory of a run's output directory holding the standard plots.
inline constexpr const char* kPlotsDirName = "plots";

/// The rover and ground of a run as its 3D scene draws them (logger/scene.hpp).
logger::SceneGeometry sceneGeometryOf(const RunSetup& setup);

/// What a recording's run header says of a run.
logger::RunHeaderInfo runHeaderOf(const RunSetup& setup, const std::string& vendors, const std::string& mode);

/// The sinks the logger feeds for a run writing into `out_dir`.
std::vector<std::unique_ptr<logger::StepSink>> makeRecorders(const RunSetup& setup, const std::string& out_dir,
                                                     const RecorderOptions& options);

/// Files made after the run from what was recorded (plots). Never throws: problems are
/// reported on stderr, the run's result stands.
void writeRunOutputs(const RunSetup& setup, const std::string& out_dir, const RecorderOptions& options);

}  // namespace rovercosim::runtime
