// What a run records into its output directory, in every shell: the logger sinks (per-step
// CSV, MCAP telemetry) and the files written after the run (plots). The monolithic runner and
// the distributed logger node both call these, so their outputs are the same.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rovercosim/services/nodes.hpp"
#include "rovercosim/services/run_setup.hpp"

namespace rovercosim::services {

struct RecorderOptions {
  bool csv = true;    ///< DIR/timeseries.csv
  bool mcap = true;   ///< DIR/telemetry.mcap
  bool plots = true;  ///< standard plots after the run
  std::string vendors = "memory";  ///< recorded in the run header
};

/// The sinks the logger feeds for a run writing into `out_dir`.
std::vector<std::unique_ptr<StepSink>> makeRecorders(const RunSetup& setup, const std::string& out_dir,
                                                     const RecorderOptions& options);

/// Files made after the run from what was recorded (plots). Never throws: problems are
/// reported on stderr, the run's result stands.
void writeRunOutputs(const RunSetup& setup, const std::string& out_dir, const RecorderOptions& options);

}  // namespace rovercosim::services
