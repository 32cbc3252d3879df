#include "rovercosim/services/recorders.hpp"

#include <filesystem>

namespace rovercosim::services {

std::vector<std::unique_ptr<StepSink>> makeRecorders(const RunSetup& /*setup*/, const std::string& out_dir,
                                                     const RecorderOptions& options) {
  std::vector<std::unique_ptr<StepSink>> sinks;
  if (options.csv) sinks.push_back(makeCsvSink((std::filesystem::path(out_dir) / "timeseries.csv").string()));
  return sinks;
}

void writeRunOutputs(const RunSetup& /*setup*/, const std::string& /*out_dir*/, const RecorderOptions& /*options*/) {}

}  // namespace rovercosim::services
