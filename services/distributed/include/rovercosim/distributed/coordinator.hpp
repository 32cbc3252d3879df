// The coordinator of a distributed run (SPEC.md §3): publishes the scenario (durable
// RunConfig), waits until every role is ready and matched, starts the run, watches the
// heartbeats, and ends it as completed or aborted naming the node and the step. It runs no
// model: it only talks on the configuration and status topics.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rovercosim/services/messages.hpp"
#include "rovercosim/services/nodes.hpp"
#include "rovercosim/services/runner.hpp"

namespace rovercosim::services {

/// "coordinator", "plant", "terrain", "controller" or "logger".
std::string roleName(Role role);
/// Inverse of roleName; throws std::invalid_argument naming `field` and the allowed names.
Role roleFromName(std::string_view name, std::string_view field = "role");

/// What a node tells the coordinator about itself, as JSON in NodeStatus.message.
struct NodeReport {
  std::string error;                    ///< why the node failed (state kFailed)
  std::uint64_t rejected = 0;           ///< samples rejected so far
  std::vector<Rejection> first_rejections;
  std::uint64_t late_commands = 0;      ///< plant: steps that held a late command
  std::uint64_t deadline_misses = 0;    ///< plant: real-time steps finished after their deadline
  bool summary_written = false;         ///< logger: summary.json written for the RunResult
};
/// NodeReport as compact JSON text.
std::string encodeNodeReport(const NodeReport& report);
/// Parses a NodeStatus.message; text that is not a report becomes `error` (nodes of other makers).
NodeReport decodeNodeReport(const std::string& text);

/// The outcome fields a coordinator decides (everything but the logger's summary), as JSON:
/// RunResult.summary_json. The logger fills in its summary and writes summary.json from it.
std::string outcomeToJson(const RunOutcome& outcome);
/// Reads outcomeToJson text into `outcome` (summary untouched). Throws std::invalid_argument.
void outcomeFromJson(const std::string& text, RunOutcome& outcome);

/// Settings of the coordinator process.
struct CoordinatorOptions {
  std::string vendor = "fastdds";   ///< its own DDS vendor
  int domain_id = 0;                ///< DDS domain of the run, [0, 232]
  double ready_timeout_s = 60.0;    ///< all four roles ready and matched within this
  double heartbeat_timeout_s = 1.0; ///< a role silent this long is lost: the run aborts
  double stall_timeout_s = 20.0;    ///< the plant's step not advancing this long: abort
  std::string out_dir;              ///< writes out_dir/result.json when not empty
  bool progress = false;            ///< print progress on stderr (terminals only)
};

/// Runs one distributed run from the coordinator's side and returns how it ended (without the
/// logger's summary, which the logger writes into its summary.json). Blocks until the end.
RunOutcome runCoordinator(const RunSetup& setup, const CoordinatorOptions& options);

}  // namespace rovercosim::services
