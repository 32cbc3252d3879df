// Periodic NodeStatus publisher of one process (internal to the distributed library). Runs in its
// own small thread so a node keeps reporting while it builds its models or blocks in a write;
// the main loop stores its state and step and, now and then, its report, and beats itself
// every reportEverySteps() steps, so a step thread that keeps a loaded machine's cores busy
// cannot starve its own heartbeats.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "rovercosim/transport/dds_options.hpp"
#include "rovercosim/transport/transport.hpp"

namespace rovercosim::distributed::detail {

using messages::NodeState;
using messages::NodeStatus;
using messages::Role;

/// The DDS options of a process of `role` (from the environment), its endpoints tagged with the
/// role's name: a node's peers count roles, not endpoints (transport.hpp, kEndpointTagPrefix).
transport::DdsOptions taggedOptions(Role role);

/// The participant the heartbeats of a process of `role` need of their own, or null when its
/// data participant will do. A Fast DDS participant with shared memory (ROVERCOSIM_FASTDDS_SHM=1)
/// stalls every send for a second or more when a peer stops or dies holding a port's lock
/// (docs/distributed.md, "Shared memory"), so its heartbeats and the status they carry go
/// through a second participant on UDP only. Without shared memory no data writer can hold the
/// participant's one send lock for long (UDP never waits for a peer; keep-last writers never
/// wait for acknowledgements), and one participant serves both. Nor under DDS Security
/// (`data.secure()`): a second participant per process doubles the participants and about
/// quadruples the handshakes, and with two CPU hogs no secure run got ready in time.
std::unique_ptr<transport::Transport> ownStatusTransport(const transport::Transport& data, const std::string& vendor,
                                                         int domain_id, Role role);

class Heartbeat {
 public:
  /// Publishes on `transport` as `role`, every `period` and whenever something changed.
  Heartbeat(transport::Transport& transport, Role role, std::chrono::milliseconds period = std::chrono::milliseconds(100));
  ~Heartbeat();
  Heartbeat(const Heartbeat&) = delete;
  Heartbeat& operator=(const Heartbeat&) = delete;

  void setRunId(std::uint64_t run_id);
  /// Cheap: an atomic store (hot loop), and a beat from the calling thread when the step crosses
  /// a multiple of reportEverySteps().
  void setStep(std::uint64_t step) {
    // One thread stores the step: a load and a store, no read-modify-write in the step loop.
    const std::uint64_t before = step_.load(std::memory_order_relaxed);
    step_.store(step, std::memory_order_relaxed);
    if (report_every_ != 0 && before / report_every_ != step / report_every_) beat();
  }
  /// Also beat whenever the step crosses a multiple of `steps` (0: only periodically). The
  /// logger's beats are the plant's window (messages::kLoggerWindowSteps); everyone's keep the
  /// step a coordinator names for a failed node fresh.
  void reportEverySteps(std::uint64_t steps) { report_every_ = steps; }
  /// New state, with the report that goes with it; published at once.
  void setState(NodeState state, std::string report);
  /// New report (same state); published with the next beat.
  void setReport(std::string report);
  /// Publishes soon, from the heartbeat thread (e.g. after a state change others wait for).
  void kick();
  /// Publishes now, from the calling thread.
  void beat();
  /// Stops the thread (after a last beat).
  void stop();

 private:
  void loop();
  /// Takes the next status (step, sequence) and writes it; the caller holds write_mutex_.
  void publish();

  std::unique_ptr<transport::Writer<NodeStatus>> writer_;
  std::chrono::milliseconds period_;
  NodeStatus status_;
  std::atomic<std::uint64_t> step_{0};
  std::uint64_t report_every_ = 0;
  std::mutex mutex_;  // guards status_ and the flags
  std::mutex write_mutex_;  // one beat at a time, in sequence order, from either thread
  std::condition_variable cv_;
  bool kicked_ = false;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace rovercosim::distributed::detail
