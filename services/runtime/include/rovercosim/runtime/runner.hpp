// Running a scenario: the monolithic shell (all four nodes in one process over the in-memory
// transport, polled in a fixed order) and what every shell writes at the end (summary.json).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rovercosim/services/nodes.hpp"
#include "rovercosim/services/run_setup.hpp"

namespace rovercosim::services {

/// How a run ended and what it measured.
struct RunOutcome {
  bool completed = false;
  std::string failed_node;     ///< role that failed, when aborted
  std::string reason;          ///< what went wrong, when aborted
  std::uint64_t steps = 0;     ///< steps integrated
  double wall_time_s = 0.0;
  logger::RunSummary summary;
  std::uint64_t rejected_samples = 0;
  std::vector<Rejection> first_rejections;
  std::uint64_t late_commands = 0;
  std::uint64_t deadline_misses = 0;
  std::string mode = "monolithic";
  std::string vendors = "memory";
};

/// Called now and then during a run with (steps done, total steps).
using ProgressFn = std::function<void(std::uint64_t, std::uint64_t)>;

struct RunOptions {
  std::string csv_path;        ///< per-step CSV time series; empty: none
  ProgressFn progress;         ///< may be empty
  std::vector<std::unique_ptr<StepSink>> sinks;  ///< extra recorders (e.g. MCAP)
  bool realtime = false;       ///< pace the plant to the wall clock (PlantNode::setRealtime)
};

/// Runs the scenario with all components in this process. Deterministic: the same setup gives
/// the same trajectory bit for bit.
RunOutcome runMonolithic(const RunSetup& setup, RunOptions options);

/// summary.json of a run (SPEC.md §5 keys plus detail). Wheel order FL FR ML MR RL RR.
nlohmann::json summaryJson(const RunSetup& setup, const RunOutcome& outcome);

/// A progress printer for terminals (carriage-return updates, quiet when not a terminal).
ProgressFn terminalProgress(const std::string& label);

}  // namespace rovercosim::services
