// One node per process over DDS: the body of `rovercosim node --role R`. The node is the very
// StepNode the monolithic runner uses, so the trajectory is the same bit for bit.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <string>

#include "rovercosim/live/live_server.hpp"
#include "rovercosim/messages/topics.hpp"
#include "rovercosim/runtime/run_setup.hpp"

namespace rovercosim::distributed {

/// Settings of one node process (plant, terrain, controller or logger).
struct NodeProcessOptions {
  messages::Role role = messages::Role::kPlant;
  std::string vendor = "fastdds";        ///< "fastdds" or "cyclonedds"
  int domain_id = 0;                     ///< DDS domain of the run, [0, 232]
  std::string out_dir = "out";           ///< logger: where recordings and summary.json go
  bool csv = true;                       ///< logger: write DIR/timeseries.csv
  bool realtime = false;                 ///< plant: pace steps to the wall clock
  std::string live;                      ///< logger: Foxglove live view at HOST:PORT ("": none)
  double live_rate_hz = 30.0;            ///< logger: live frames per second at most
  bool progress = false;                 ///< logger: the run's status line on stderr (terminals only)
  bool quiet = false;                    ///< stderr: waiting notes and abnormal ends only (the launcher's nodes)
  std::chrono::milliseconds answer_delay{0};  ///< controller: deliberate delay per answer (tests)
  double coordinator_timeout_s = 5.0;    ///< coordinator silent this long after config: give up
  /// No run configuration this long after joining, or endpoints still not matched this long
  /// after the configuration came: leave the domain and join again with a new participant
  /// (new handshakes with every peer), at most `max_rejoins` times in all. Works around
  /// participants whose discovery or secure handshakes never complete (docs/distributed.md).
  double rejoin_after_s = 30.0;
  int max_rejoins = 3;
};

/// The live view of a run (`--live`): a Foxglove WebSocket server fed by the logger, its address
/// said on stderr. Throws std::invalid_argument naming `option` for a bad address,
/// std::runtime_error when it cannot listen.
std::unique_ptr<live::LiveServer> startLiveView(const std::string& address, double rate_hz, const runtime::RunSetup& setup,
                                                const std::string& vendors, const std::string& mode,
                                                const std::string& option = "--live");

/// Runs one node until the run ends. Exit code: 0 when the run completed, 1 otherwise.
int runNodeProcess(const NodeProcessOptions& options);

/// Set by SIGINT/SIGTERM/SIGHUP once installStopHandlers() ran: loops end cleanly.
std::atomic<bool>& stopRequested();
/// Installs the handlers that set stopRequested().
void installStopHandlers();
/// The signal that set stopRequested(), 0 if none.
int stopSignal();
/// A signal for people: "the user (SIGINT, Ctrl-C)", "SIGTERM", ...
std::string signalText(int sig);

}  // namespace rovercosim::distributed
