// One node interface for the four components of the step protocol (plant, terrain, controller,
// logger), as Chrono's co-simulation has one base node and ros2_control one SystemInterface.
// A node only talks through the Transport interface, so the same code runs in one process over
// the in-memory transport (monolithic, runner.hpp) and in one process per node over DDS
// (services/distributed): the trajectory is the same bit for bit. Both shells loop over nodes
// with this interface and nothing else.
//
// A node's poll() does whatever its inputs allow and returns whether it did anything; it never
// blocks. Inputs are taken at one seam per step: no callback writes into a node's state.
#pragma once

#include <chrono>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rovercosim/logger/step_record.hpp"
#include "rovercosim/messages/topics.hpp"
#include "rovercosim/runtime/run_setup.hpp"
#include "rovercosim/transport/transport.hpp"

namespace rovercosim::runtime {

using messages::Role;

/// A sample that was not used, and why.
struct Rejection {
  std::string topic;   ///< topic it came on (the source: the node that publishes it)
  std::uint64_t step = 0;
  std::string reason;
};

/// Keeps the first rejections (for reports) and counts all of them.
class RejectionLog {
 public:
  void add(std::string_view topic, std::uint64_t step, std::string reason);
  std::uint64_t count() const { return count_; }
  const std::vector<Rejection>& first() const { return first_; }

 private:
  std::uint64_t count_ = 0;
  std::vector<Rejection> first_;
};

/// What a node says about itself: the distributed shell sends it with every heartbeat (as
/// JSON in NodeStatus.message), the monolithic runner adds them up into the run's outcome.
struct NodeReport {
  std::string error;                    ///< why the node failed (failed() true)
  std::uint64_t rejected = 0;           ///< samples rejected so far
  std::vector<Rejection> first_rejections;
  std::uint64_t late_commands = 0;      ///< plant: steps that held a late command
  std::uint64_t deadline_misses = 0;    ///< plant: real-time steps finished after their deadline
  bool summary_written = false;         ///< logger of a distributed run: summary.json written
  std::uint64_t rejoins = 0;            ///< distributed: times the process joined the domain again
  bool coordinator_lost = false;        ///< distributed: the node left because the coordinator fell silent
};

/// A component of the step protocol.
class StepNode {
 public:
  virtual ~StepNode() = default;
  /// Which component this is.
  virtual Role role() const = 0;
  /// Does what the inputs allow (never blocks); true if it did anything.
  virtual bool poll() = 0;
  /// Blocks until an input may be there (distributed shells), at most `timeout`.
  virtual void waitForInput(std::chrono::nanoseconds timeout) = 0;
  /// The node's step: the next it will handle (the plant: the state index k).
  virtual std::uint64_t step() const = 0;
  /// Its part of the run is done (all total_steps handled).
  virtual bool finished() const = 0;
  /// It stopped on an error (report().error says which).
  virtual bool failed() const { return false; }
  /// Counters and the error, for the coordinator and the run's outcome.
  virtual NodeReport report() const = 0;
  /// The step endpoints that do not see their peers yet, for people ("" when all do), e.g.
  /// "rovercosim/wheel_contacts: 0 of 1 writers (terrain)".
  virtual std::string unmatched() const = 0;
  /// What the node's next step still waits for, for people ("" when nothing), e.g. "step 42 of
  /// rovercosim/wheel_contacts (terrain)": said when a run ends before the node finished.
  virtual std::string waitingFor() const { return {}; }
  /// Every step endpoint of this node sees its peers; before that, volatile samples may be lost.
  bool matched() const { return unmatched().empty(); }
  /// The run is over: flush and close what the node writes. Idempotent.
  virtual void close() {}
};

/// Readiness by role: "" when the matched endpoints' tags (transport.hpp, one per endpoint)
/// include each role of `need`; else the topic and the roles missing, for people. A role counts
/// as there when an endpoint is tagged with its name, or, for a role another program plays in
/// this run (`setup.external_terrain`, `setup.external_controller`), when an untagged endpoint
/// is left for it: an outside reader, untagged or tagged "observer", never stands in for one
/// of the run's own nodes.
std::string missingRoles(std::string_view topic, const std::vector<std::string>& tags, std::initializer_list<Role> need,
                         const RunSetup& setup, const char* end_kind);

/// A writer's missing readers, by role (missingRoles).
template <class T>
std::string missingReaders(const transport::Writer<T>& w, std::initializer_list<Role> need, const RunSetup& setup) {
  return missingRoles(messages::TopicTraits<T>::name, w.matchedReaderTags(), need, setup, "readers");
}

/// A reader's missing writers, by role (missingRoles).
template <class T>
std::string missingWriters(const transport::Reader<T>& r, std::initializer_list<Role> need, const RunSetup& setup) {
  return missingRoles(messages::TopicTraits<T>::name, r.matchedWriterTags(), need, setup, "writers");
}

/// The non-empty parts joined with "; ".
std::string joinNonEmpty(std::initializer_list<std::string> parts);

/// The order in which one process polls the nodes it holds so that one pass is one step:
/// the plant publishes x_k, terrain and controller answer, the logger records step k.
inline constexpr Role kStepOrder[] = {Role::kPlant, Role::kTerrain, Role::kController, Role::kLogger};

/// What makes one node differ from the scenario's defaults.
struct NodeOptions {
  bool realtime = false;                     ///< plant: pace steps to the wall clock, hold late commands
  std::chrono::nanoseconds answer_delay{0};  ///< controller: sleep this long before each answer (tests)
  std::vector<std::unique_ptr<logger::StepSink>> sinks;  ///< logger: what it feeds, in order
};

/// The node of `role` (plant, terrain, controller or logger) on `transport`. `setup` and
/// `transport` must outlive it. Throws std::invalid_argument for the coordinator role.
std::unique_ptr<StepNode> makeStepNode(Role role, const RunSetup& setup, transport::Transport& transport,
                                       NodeOptions options = {});

}  // namespace rovercosim::runtime
