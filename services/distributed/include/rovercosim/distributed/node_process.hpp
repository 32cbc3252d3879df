// The distributed shell: one process per node over DDS (SPEC.md §1, §3). The same node
// classes as the monolithic runner run here, each in its own process, so the trajectory is the
// same bit for bit. `runNodeProcess` is the body of `rovercosim node --role R`; the launcher
// (`rovercosim run --mode distributed`) starts the coordinator and the four nodes as children.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <string>

#include "rovercosim/services/coordinator.hpp"
#include "rovercosim/services/messages.hpp"

namespace rovercosim::services {

/// Settings of one node process (plant, terrain, controller or logger).
struct NodeProcessOptions {
  Role role = Role::kPlant;
  std::string vendor = "fastdds";        ///< "fastdds" or "cyclonedds"
  int domain_id = 0;                     ///< DDS domain of the run, [0, 232]
  std::string out_dir = "out";           ///< logger: where recordings and summary.json go
  bool csv = true;                       ///< logger: write DIR/timeseries.csv
  bool realtime = false;                 ///< plant: pace steps to the wall clock
  std::chrono::milliseconds answer_delay{0};  ///< controller: deliberate delay per answer (tests)
  double coordinator_timeout_s = 5.0;    ///< coordinator silent this long after config: give up
};

/// Runs one node until the run ends. Exit code: 0 when the run completed, 1 otherwise.
int runNodeProcess(const NodeProcessOptions& options);

/// Set by SIGINT/SIGTERM/SIGHUP once installStopHandlers() ran: loops end cleanly.
std::atomic<bool>& stopRequested();
/// Installs the handlers that set stopRequested().
void installStopHandlers();

/// Settings of the launcher.
struct LaunchOptions {
  std::string scenario_path;     ///< empty: built-in defaults
  std::string dds = "fastdds";   ///< "fastdds", "cyclonedds" or "mixed"
  std::string out_dir = "out";
  bool realtime = false;
  bool csv = true;
  int domain_id = 0;             ///< 0: pick a free one in [1, 40] (transport::DomainLock)
  std::chrono::milliseconds controller_delay{0};  ///< passed to the controller (tests)
  bool external_controller = false;  ///< controller.mode "external": no controller child, another process plays it
  double heartbeat_timeout_s = 1.0;
};

/// DDS vendor of each role for `dds` ("fastdds", "cyclonedds" or "mixed": plant and controller
/// on Fast DDS, terrain and logger on Cyclone DDS, coordinator on Fast DDS), indexed by Role.
/// Throws std::invalid_argument for another value.
std::array<std::string, 5> vendorsForRoles(const std::string& dds);

/// Starts the coordinator and the four nodes as child processes of this executable
/// (`rovercosim node ...`, own process group, killed with us), waits for the end, cleans up,
/// makes sure out_dir/summary.json exists. Returns the exit code (0 completed, 1 aborted,
/// 130 interrupted).
int launchDistributed(const LaunchOptions& options);

}  // namespace rovercosim::services
