// The logger node: joins the four step topics by step index and feeds its sinks (recorders,
// the summary) in step order.
#include <optional>

#include "node_io.hpp"
#include "nodes.hpp"
#include "rovercosim/transport/ring_queue.hpp"

namespace rovercosim::runtime::detail {
namespace {

using messages::ActuatorCommands;
using messages::SensorReadings;
using messages::WheelContacts;
using messages::WheelKinematics;

/// One step topic's reader and the samples taken from it, not yet recorded.
template <class T> struct Inbox {
  std::unique_ptr<transport::Reader<T>> reader;
  transport::RingQueue<T> queue;
  std::uint64_t next = 0;  ///< next step expected

  /// Takes what arrived. Kinematics, contacts and sensors come once per step, in order;
  /// commands of an external controller may skip steps but never go back. Anything else (a
  /// duplicate, a stale or a future step from a rogue writer) would break the join by step.
  bool take(std::uint64_t run_id, RejectionLog& log, bool may_skip) {
    return drain(*reader, run_id, log, [&](const T& s) -> std::string {
      if (may_skip ? s.step < next : s.step != next) return staleReason(s.step, next);
      next = s.step + 1;
      queue.push_back(s);
      return {};
    });
  }
  /// The front sample is of step `step` (after dropping older ones: duplicates, late arrivals).
  bool frontIs(std::uint64_t step) {
    while (!queue.empty() && queue.front().step < step) queue.pop_front();
    return !queue.empty() && queue.front().step == step;
  }
  T pop() {
    T s = std::move(queue.front());
    queue.pop_front();
    return s;
  }
};

class LoggerNode final : public StepNode {
 public:
  LoggerNode(const RunSetup& s, transport::Transport& t, std::vector<std::unique_ptr<logger::StepSink>> sinks)
      : setup_(s), sinks_(std::move(sinks)) {
    kin_.reader = t.reader<WheelKinematics>();
    contacts_.reader = t.reader<WheelContacts>();
    sensors_.reader = t.reader<SensorReadings>();
    commands_.reader = t.reader<ActuatorCommands>();
  }
  ~LoggerNode() override { close(); }

  Role role() const override { return Role::kLogger; }
  std::uint64_t step() const override { return r_; }
  bool finished() const override { return r_ >= setup_.total_steps; }
  NodeReport report() const override { return rejectionReport(rejections_); }
  std::string unmatched() const override {
    return joinNonEmpty({missingWriters(*kin_.reader, {Role::kPlant}, setup_),
                         missingWriters(*contacts_.reader, {Role::kTerrain}, setup_),
                         missingWriters(*sensors_.reader, {Role::kPlant}, setup_),
                         missingWriters(*commands_.reader, {Role::kController}, setup_)});
  }

  std::string waitingFor() const override {
    if (finished()) return "";
    // Samples arrive in step order: a topic whose next expected step is not past r_ has not
    // delivered step r_ yet.
    return joinNonEmpty({kin_.next > r_ ? "" : waitingText<WheelKinematics>(r_, Role::kPlant),
                         contacts_.next > r_ ? "" : waitingText<WheelContacts>(r_, Role::kTerrain),
                         sensors_.next > r_ ? "" : waitingText<SensorReadings>(r_, Role::kPlant),
                         setup_.external_controller || commands_.next > r_
                             ? ""
                             : waitingText<ActuatorCommands>(r_, Role::kController)});
  }

  void close() override {
    if (closed_) return;
    closed_ = true;
    for (auto& sink : sinks_) sink->close();
  }

  bool poll() override {
    bool any = kin_.take(setup_.run_id, rejections_, false);
    any |= contacts_.take(setup_.run_id, rejections_, false);
    any |= sensors_.take(setup_.run_id, rejections_, false);
    any |= commands_.take(setup_.run_id, rejections_, setup_.external_controller);
    while (r_ < setup_.total_steps && recordNext()) any = true;
    return any;
  }

  void waitForInput(std::chrono::nanoseconds timeout) override {
    // Whichever topic the next record still misses.
    if (kin_.queue.empty()) kin_.reader->waitForData(timeout);
    else if (contacts_.queue.empty()) contacts_.reader->waitForData(timeout);
    else if (sensors_.queue.empty()) sensors_.reader->waitForData(timeout);
    else commands_.reader->waitForData(timeout);
  }

 private:
  /// Records step r_ if all of it is there.
  bool recordNext() {
    const bool k = kin_.frontIs(r_), c = contacts_.frontIs(r_), s = sensors_.frontIs(r_);
    if (!(k && c && s)) return false;
    // Commands: exactly step r from an in-run controller; the newest one up to r from an
    // external controller, which runs at its own rate.
    while (!commands_.queue.empty() && commands_.queue.front().step <= r_) last_command_ = commands_.pop();
    if (!setup_.external_controller && (!last_command_ || last_command_->step != r_)) return false;
    record_.kinematics = kin_.pop();
    record_.contacts = contacts_.pop();
    record_.sensors = sensors_.pop();
    record_.commands = last_command_ ? *last_command_ : ActuatorCommands{};
    for (auto& sink : sinks_) sink->onStep(record_);
    ++r_;
    return true;
  }

  const RunSetup& setup_;
  Inbox<WheelKinematics> kin_;
  Inbox<WheelContacts> contacts_;
  Inbox<SensorReadings> sensors_;
  Inbox<ActuatorCommands> commands_;
  std::optional<ActuatorCommands> last_command_;
  std::vector<std::unique_ptr<logger::StepSink>> sinks_;
  std::uint64_t r_ = 0;  // next step to record
  RejectionLog rejections_;
  logger::StepRecord record_;
  bool closed_ = false;
};

}  // namespace

std::unique_ptr<StepNode> makeLoggerNode(const RunSetup& setup, transport::Transport& t,
                                         std::vector<std::unique_ptr<logger::StepSink>> sinks) {
  return std::make_unique<LoggerNode>(setup, t, std::move(sinks));
}

}  // namespace rovercosim::runtime::detail
