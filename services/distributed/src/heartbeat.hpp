// Periodic NodeStatus publisher of one process (internal to the distributed library). Runs in its
// own small thread so a node keeps reporting while it builds its models or blocks in a write;
// the main loop only stores its state and step (atomics) and, now and then, its report.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "rovercosim/transport/transport.hpp"

namespace rovercosim::distributed::detail {

using messages::NodeState;
using messages::NodeStatus;
using messages::Role;

class Heartbeat {
 public:
  /// Publishes on `transport` as `role`, every `period` and whenever something changed.
  Heartbeat(transport::Transport& transport, Role role, std::chrono::milliseconds period = std::chrono::milliseconds(100));
  ~Heartbeat();
  Heartbeat(const Heartbeat&) = delete;
  Heartbeat& operator=(const Heartbeat&) = delete;

  void setRunId(std::uint64_t run_id);
  /// Cheap: an atomic store (hot loop), and a beat at once when the step crosses a multiple of
  /// reportEverySteps().
  void setStep(std::uint64_t step) {
    // One thread stores the step: a load and a store, no read-modify-write in the step loop.
    const std::uint64_t before = step_.load(std::memory_order_relaxed);
    step_.store(step, std::memory_order_relaxed);
    if (report_every_ != 0 && before / report_every_ != step / report_every_) kick();
  }
  /// Also beat whenever the step crosses a multiple of `steps` (0: only periodically). The
  /// logger's beats are the plant's window (messages::kLoggerWindowSteps); everyone's keep the
  /// step a coordinator names for a failed node fresh.
  void reportEverySteps(std::uint64_t steps) { report_every_ = steps; }
  /// New state, with the report that goes with it; published at once.
  void setState(NodeState state, std::string report);
  /// New report (same state); published with the next beat.
  void setReport(std::string report);
  /// Publishes now (e.g. after a state change others wait for).
  void kick();
  /// Stops the thread (after a last beat).
  void stop();

 private:
  void loop();

  std::unique_ptr<transport::Writer<NodeStatus>> writer_;
  std::chrono::milliseconds period_;
  NodeStatus status_;
  std::atomic<std::uint64_t> step_{0};
  std::uint64_t report_every_ = 0;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool kicked_ = false;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace rovercosim::distributed::detail
