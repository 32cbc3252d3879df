// Running a scenario in one process: the monolithic shell (all four step nodes over the
// in-memory transport, polled in kStepOrder), and how a run's outcome is described.
#pragma once

#include <cstdint>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "rovercosim/logger/summary.hpp"
#include "rovercosim/runtime/run_setup.hpp"
#include "rovercosim/runtime/step_node.hpp"

namespace rovercosim::runtime {

/// How a run ended and what it measured.
struct RunOutcome {
  bool completed = false;
  bool interrupted = false;    ///< ended by the user (Ctrl-C, SIGTERM), not by a failure
  std::string failed_node;     ///< role that failed, when aborted
  std::string reason;          ///< what went wrong, when aborted
  std::uint64_t steps = 0;     ///< steps integrated
  double wall_time_s = 0.0;
  logger::RunSummary summary;
  std::uint64_t rejected_samples = 0;
  std::vector<Rejection> first_rejections;
  std::uint64_t late_commands = 0;
  std::uint64_t deadline_misses = 0;
  /// Distributed: times a node joined the domain again (a participant that did not match or
  /// get its configuration in time, docs/distributed.md); 0 in a healthy run.
  std::uint64_t rejoins = 0;
  /// Distributed: the longest time, while running, that two or more roles were silent at once
  /// as the coordinator heard them (s; heartbeats come every 0.1 s). A failed node's own silence
  /// does not count unless another one shares it: a shared stall (docs/distributed.md).
  double shared_silence_max_s = 0.0;
  /// Distributed: seconds from the coordinator's start to START (every role matched and
  /// ready): discovery and, under DDS Security, the handshakes.
  double ready_s = 0.0;
  std::string mode = "monolithic";
  std::string vendors = "memory";
};

/// Adds a node's report into the outcome (rejections, late commands, deadline misses).
void addReport(RunOutcome& outcome, const NodeReport& report);

struct RunOptions {
  /// What the logger feeds: the recorders (recorders.hpp), a progress line (progress.hpp).
  std::vector<std::unique_ptr<logger::StepSink>> sinks;
  bool realtime = false;       ///< pace the plant to the wall clock
  const std::atomic<bool>* stop = nullptr;  ///< set (e.g. by a signal handler): the run ends as interrupted
};

/// Runs the scenario with all components in this process. Deterministic: the same setup gives
/// the same trajectory bit for bit.
RunOutcome runMonolithic(const RunSetup& setup, RunOptions options);

}  // namespace rovercosim::runtime
