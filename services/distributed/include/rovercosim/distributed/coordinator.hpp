// The coordinator of a distributed run: publishes the scenario (durable RunConfig), waits until
// every role is ready and matched, starts the run, watches the heartbeats, and ends it as
// completed or aborted naming the node and the step. It runs no model: it only talks on the
// configuration and status topics.
#pragma once

#include <string>

#include "rovercosim/runtime/run_setup.hpp"
#include "rovercosim/runtime/runner.hpp"

namespace rovercosim::distributed {

/// Settings of the coordinator process.
struct CoordinatorOptions {
  std::string vendor = "fastdds";   ///< its own DDS vendor
  int domain_id = 0;                ///< DDS domain of the run, [0, 232]
  double ready_timeout_s = 60.0;    ///< all four roles ready and matched within this
  double heartbeat_timeout_s = 1.0; ///< a role silent this long is lost: the run aborts
  double stall_timeout_s = 20.0;    ///< the plant's step (once the plant is done, the logger's) not advancing this long: abort
  std::string out_dir;              ///< writes out_dir/result.json when not empty
};

/// Runs one distributed run from the coordinator's side and returns how it ended (without the
/// logger's summary, which the logger writes into its summary.json). Blocks until the end.
runtime::RunOutcome runCoordinator(const runtime::RunSetup& setup, const CoordinatorOptions& options);

}  // namespace rovercosim::distributed
