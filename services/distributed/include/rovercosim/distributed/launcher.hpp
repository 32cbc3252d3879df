// `rovercosim run --mode distributed`: the coordinator and the four nodes as child processes of
// this executable, on a DDS domain of their own.
#pragma once

#include <array>
#include <chrono>
#include <string>

namespace rovercosim::distributed {

/// Settings of the launcher.
struct LaunchOptions {
  std::string scenario_path;     ///< empty: built-in defaults
  std::string dds = "fastdds";   ///< "fastdds", "cyclonedds" or "mixed"
  std::string out_dir = "out";
  bool realtime = false;
  bool csv = true;
  std::string live;              ///< Foxglove live view at HOST:PORT, served by the logger ("": none)
  double live_rate_hz = 30.0;
  int domain_id = 0;             ///< 0: pick a free one in [1, 40] (transport::DomainLock)
  std::chrono::milliseconds controller_delay{0};  ///< passed to the controller (tests)
  bool external_controller = false;  ///< controller.mode "external": no controller child, another process plays it
  bool external_terrain = false;     ///< terrain.mode "external": no terrain child, another process plays it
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

}  // namespace rovercosim::distributed
