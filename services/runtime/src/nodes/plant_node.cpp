// The plant node: publishes wheel kinematics and sensor readings for state x_k, waits for the
// terrain's contacts(k) and the controller's commands(k), integrates to x_{k+1}, publishes again.
#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

#include "node_io.hpp"
#include "nodes.hpp"
#include "rovercosim/plant/plant.hpp"

namespace rovercosim::runtime::detail {
namespace {

using Clock = std::chrono::steady_clock;
using messages::ActuatorCommands;
using messages::SensorReadings;
using messages::WheelContacts;
using messages::WheelKinematics;

// ---- conversions between the topic structs and the plant library (the plant never sees topics)

void toMessage(const PerWheel<WheelState>& k, WheelKinematics& m) {
  for (int i = 0; i < kWheelCount; ++i) messages::setWheel(m, i, k[i]);
}

void toMessage(const plant::SensorOutput& s, SensorReadings& m) {
  static_assert(messages::fieldsInCommon<SensorReadings, plant::SensorOutput, SensorReadings>() ==
                    ::rovercosim::detail::memberCount<plant::SensorOutput>(),
                "every sensor reading of the plant goes on the topic under its name");
  messages::copyFieldsByName<SensorReadings>(s, m);
}

void fromMessage(const WheelContacts& m, PerWheel<WheelContact>& c) {
  for (int i = 0; i < kWheelCount; ++i) c[i] = messages::wheelOf(m, i);
}

void fromMessage(const ActuatorCommands& m, plant::PlantCommands& c) {
  static_assert(messages::fieldsInCommon<ActuatorCommands, ActuatorCommands, plant::PlantCommands>() ==
                    ::rovercosim::detail::memberCount<plant::PlantCommands>(),
                "every command the plant takes comes from the topic under its name");
  messages::copyFieldsByName<ActuatorCommands>(m, c);
}

Clock::duration seconds(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

class PlantNode final : public StepNode {
 public:
  PlantNode(const RunSetup& s, transport::Transport& t, bool realtime)
      : setup_(s),
        model_(s.plant),
        state_(plant::initialState(model_)),
        kin_writer_(t.writer<WheelKinematics>()),
        sens_writer_(t.writer<SensorReadings>()),
        contacts_reader_(t.reader<WheelContacts>()),
        commands_reader_(t.reader<ActuatorCommands>()),
        realtime_(realtime) {
    held_.run_id = s.run_id;
  }

  Role role() const override { return Role::kPlant; }
  std::uint64_t step() const override { return k_; }
  bool finished() const override { return phase_ == Phase::kDone; }
  bool failed() const override { return phase_ == Phase::kFailed; }

  NodeReport report() const override {
    NodeReport r = rejectionReport(rejections_);
    r.late_commands = late_;
    r.deadline_misses = misses_;
    r.error = error_;
    return r;
  }

  std::string unmatched() const override {
    return joinNonEmpty({missingReaders(*kin_writer_, {Role::kTerrain, Role::kLogger}, setup_),
                         missingReaders(*sens_writer_, {Role::kController, Role::kLogger}, setup_),
                         missingWriters(*contacts_reader_, {Role::kTerrain}, setup_),
                         missingWriters(*commands_reader_, {Role::kController}, setup_)});
  }

  std::string waitingFor() const override {
    if (phase_ != Phase::kWaiting) return "";
    if (!contacts_) return waitingText<WheelContacts>(k_, Role::kTerrain);
    if (!(command_ && command_->step == k_)) return waitingText<ActuatorCommands>(k_, Role::kController);
    return "";
  }

  bool poll() override {
    switch (phase_) {
      case Phase::kDone:
      case Phase::kFailed:
        return false;
      case Phase::kPublish:
        return publish();
      case Phase::kWaiting:
        break;
    }
    const bool progressed = collect();
    if (!readyToStep()) return failOnUnusableInput() || progressed;
    integrate();
    if (phase_ == Phase::kPublish) publish();  // x_{k+1} out at once: the peers wait for it
    return true;
  }

  void waitForInput(std::chrono::nanoseconds timeout) override {
    if (unusable_since_) timeout = std::min<std::chrono::nanoseconds>(timeout, std::chrono::milliseconds(100));
    if (phase_ == Phase::kPublish && realtime_) {
      std::this_thread::sleep_until(std::min(dueTime(), Clock::now() + timeout));
      return;
    }
    if (phase_ != Phase::kWaiting) return;
    if (!contacts_) {
      contacts_reader_->waitForData(timeout);
    } else if (acceptsLateCommands()) {
      const auto left = commandDeadline() - Clock::now();
      if (left > Clock::duration::zero()) {
        commands_reader_->waitForData(std::min<std::chrono::nanoseconds>(timeout, left));
      }
    } else {
      commands_reader_->waitForData(timeout);
    }
  }

 private:
  enum class Phase { kPublish, kWaiting, kDone, kFailed };

  bool acceptsLateCommands() const { return setup_.external_controller || realtime_; }
  /// Real time: when step k is due on the wall clock.
  Clock::time_point dueTime() const { return t0_ + seconds(static_cast<double>(k_) * setup_.dt_s); }
  /// Until when the plant waits for commands(k) before it holds the last one.
  Clock::time_point commandDeadline() const {
    if (realtime_) return t0_ + seconds(static_cast<double>(k_ + 1) * setup_.dt_s);
    return published_at_ + seconds(setup_.command_timeout_s);
  }

  bool publish() {
    if (realtime_) {
      if (k_ == 0) t0_ = Clock::now();
      if (Clock::now() < dueTime()) return false;
    }
    plant::computeWheelKinematics(model_, ws_, state_, kin_out_);
    plant::computeSensors(model_, ws_, state_, sens_out_);
    kin_msg_.run_id = sens_msg_.run_id = setup_.run_id;
    kin_msg_.step = sens_msg_.step = k_;
    kin_msg_.time_s = sens_msg_.time_s = state_.time_s;
    toMessage(kin_out_, kin_msg_);
    toMessage(sens_out_, sens_msg_);
    kin_writer_->write(kin_msg_);
    sens_writer_->write(sens_msg_);
    published_at_ = Clock::now();
    phase_ = Phase::kWaiting;
    return true;
  }

  bool collect() {
    // A sample of this run for the step the plant waits for that it cannot use (a NaN): if no
    // usable one follows within kUnusableWait, the peer is broken, not a stray writer.
    const auto unusable = [&](const auto& sample, const std::string& reason) {
      if (sample.step != k_ || unusable_since_) return;
      unusable_since_ = Clock::now();
      unusable_reason_ = std::string(messages::TopicTraits<std::decay_t<decltype(sample)>>::name) + " step " +
                         std::to_string(sample.step) + ": " + reason;
    };
    bool any = drain(*contacts_reader_, setup_.run_id, rejections_, [&](const WheelContacts& c) -> std::string {
      if (c.step != k_) return staleReason(c.step, k_);
      contacts_ = c;
      return {};
    }, unusable);
    any |= drain(*commands_reader_, setup_.run_id, rejections_, [&](const ActuatorCommands& c) -> std::string {
      if (acceptsLateCommands() ? c.step > k_ : c.step != k_) return staleReason(c.step, k_);
      if (!command_ || c.step >= command_->step) command_ = c;
      return {};
    }, unusable);
    return any;
  }

  /// Fails the step when its input came only unusable for kUnusableWait (clear message instead
  /// of a stall).
  bool failOnUnusableInput() {
    if (!unusable_since_ || Clock::now() - *unusable_since_ < kUnusableWait) return false;
    error_ = "no usable input for " +
             std::to_string(std::chrono::duration_cast<std::chrono::seconds>(kUnusableWait).count()) +
             " s, only " + unusable_reason_;
    phase_ = Phase::kFailed;
    return true;
  }

  /// Contacts(k) are there, and commands(k) too or, where late ones are allowed, their time is up.
  bool readyToStep() {
    if (!contacts_) return false;
    if (command_ && command_->step == k_) return true;
    if (!acceptsLateCommands() || Clock::now() < commandDeadline()) return false;
    ++late_;  // use the newest earlier command, or hold the last one
    return true;
  }

  void integrate() {
    if (command_) held_ = *command_;
    fromMessage(*contacts_, contact_in_);
    fromMessage(held_, cmd_in_);
    if (state_.time_s < setup_.settle_s) {
      // Settling: wheels held, actuators off, whatever is commanded.
      cmd_in_.wheel_speed_rad_s.fill(0.0);
      cmd_in_.bogie_torque_Nm.fill(0.0);
      cmd_in_.payload_position_m = setup_.plant.rover.payload_initial_x_m;
    }
    const plant::StepStatus status = plant::step(model_, ws_, state_, contact_in_, cmd_in_, setup_.dt_s);
    if (!status.ok()) {
      error_ = "plant step " + std::to_string(k_) + ": " + status.describe();
      phase_ = Phase::kFailed;
      return;
    }
    if (realtime_ && Clock::now() > commandDeadline()) ++misses_;
    contacts_.reset();
    if (command_ && command_->step == k_) command_.reset();
    unusable_since_.reset();
    ++k_;
    phase_ = k_ >= setup_.total_steps ? Phase::kDone : Phase::kPublish;
  }

  const RunSetup& setup_;
  plant::PlantModel model_;
  plant::PlantWorkspace ws_;
  plant::PlantState state_;
  std::unique_ptr<transport::Writer<WheelKinematics>> kin_writer_;
  std::unique_ptr<transport::Writer<SensorReadings>> sens_writer_;
  std::unique_ptr<transport::Reader<WheelContacts>> contacts_reader_;
  std::unique_ptr<transport::Reader<ActuatorCommands>> commands_reader_;
  const bool realtime_;
  Phase phase_ = Phase::kPublish;
  std::uint64_t k_ = 0;
  std::optional<WheelContacts> contacts_;
  std::optional<ActuatorCommands> command_;  // newest usable command for step k
  ActuatorCommands held_;                    // last command applied (held when one is late)
  RejectionLog rejections_;
  std::string error_;
  std::uint64_t late_ = 0, misses_ = 0;
  static constexpr auto kUnusableWait = std::chrono::seconds(2);
  std::optional<Clock::time_point> unusable_since_;  ///< first unusable sample for step k
  std::string unusable_reason_;
  Clock::time_point t0_{}, published_at_{};
  PerWheel<WheelState> kin_out_;
  plant::SensorOutput sens_out_;
  WheelKinematics kin_msg_;
  SensorReadings sens_msg_;
  PerWheel<WheelContact> contact_in_{};
  plant::PlantCommands cmd_in_;
};

}  // namespace

std::unique_ptr<StepNode> makePlantNode(const RunSetup& setup, transport::Transport& t, bool realtime) {
  return std::make_unique<PlantNode>(setup, t, realtime);
}

}  // namespace rovercosim::runtime::detail
