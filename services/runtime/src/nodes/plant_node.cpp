#include "rovercosim/services/nodes.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <fstream>
#include <optional>
#include <thread>

#include "rovercosim/controller/controllers.hpp"

namespace rovercosim::services {
namespace {

using Clock = std::chrono::steady_clock;

// ---- sample checks -------------------------------------------------------------------------

template <std::size_t N>
std::string firstNonFinite(const char* name, const std::array<double, N>& a) {
  for (std::size_t i = 0; i < N; ++i) {
    if (!std::isfinite(a[i])) return std::string(name) + "[" + std::to_string(i) + "] is not finite";
  }
  return {};
}

std::string firstNonFinite(const char* name, double v) {
  return std::isfinite(v) ? std::string{} : std::string(name) + " is not finite";
}

template <class... Fields>
std::string checkAll(const Fields&... fields) {
  std::string reason;
  ((reason.empty() ? (void)(reason = firstNonFinite(fields.first, fields.second)) : (void)0), ...);
  return reason;
}

template <class T>
std::pair<const char*, const T&> F(const char* name, const T& v) { return {name, v}; }

std::string runIdReason(std::uint64_t got, std::uint64_t want) {
  return "foreign run id " + std::to_string(got) + " (this run is " + std::to_string(want) + ")";
}

// ---- conversions between topic structs and the component libraries ------------------------

void toMessage(const plant::WheelKinematicsOutput& k, WheelKinematics& m) {
  m.position_x_m = k.position_x_m;
  m.position_y_m = k.position_y_m;
  m.heading_rad = k.heading_rad;
  m.v_lon_m_s = k.v_lon_m_s;
  m.v_lat_m_s = k.v_lat_m_s;
  m.omega_rad_s = k.omega_rad_s;
  m.sinkage_m = k.sinkage_m;
  m.sinkage_rate_m_s = k.sinkage_rate_m_s;
}

void toMessage(const plant::SensorOutput& s, SensorReadings& m) {
  m.leg_normal_N = s.leg_normal_N;
  m.leg_tangential_N = s.leg_tangential_N;
  m.leg_lateral_N = s.leg_lateral_N;
  m.wheel_speed_rad_s = s.wheel_speed_rad_s;
  m.bogie_angle_rad = s.bogie_angle_rad;
  m.bogie_torque_Nm = s.bogie_torque_Nm;
  m.body_position_m = s.body_position_m;
  m.body_orientation_wxyz = s.body_orientation_wxyz;
  m.body_velocity_m_s = s.body_velocity_m_s;
  m.body_angular_velocity_rad_s = s.body_angular_velocity_rad_s;
  m.winch_tension_N = s.winch_tension_N;
  m.payload_position_m = s.payload_position_m;
}

void fromMessage(const WheelContacts& m, std::array<plant::WheelContactInput, plant::kNumWheels>& c) {
  for (int i = 0; i < plant::kNumWheels; ++i) {
    c[i].force_lon_N = m.force_lon_N[i];
    c[i].force_lat_N = m.force_lat_N[i];
    c[i].force_normal_N = m.force_normal_N[i];
    c[i].resisting_torque_Nm = m.resisting_torque_Nm[i];
    std::copy_n(m.jacobian.begin() + i * kJacobianSize, kJacobianSize, c[i].jacobian.begin());
  }
}

void fromMessage(const ActuatorCommands& m, plant::PlantCommands& c) {
  c.wheel_speed_rad_s = m.wheel_speed_rad_s;
  c.bogie_torque_Nm = m.bogie_torque_Nm;
  c.payload_position_m = m.payload_position_m;
}

controller::ControllerInput controllerInput(const SensorReadings& s) {
  controller::ControllerInput in;
  in.time_s = s.time_s;
  in.leg_normal_N = s.leg_normal_N;
  in.leg_tangential_N = s.leg_tangential_N;
  in.bogie_angle_rad = s.bogie_angle_rad;
  in.wheel_speed_rad_s = s.wheel_speed_rad_s;
  in.winch_tension_N = s.winch_tension_N;
  // Pitch (nose up positive) of the body x axis out of the ground plane.
  const auto& q = s.body_orientation_wxyz;
  const double xz = 2.0 * (q[1] * q[3] - q[0] * q[2]);
  in.body_pitch_rad = std::asin(std::clamp(xz, -1.0, 1.0));
  return in;
}

// Drains a reader into `out` (samples of this run, checked), reporting the rest.
template <class T, class Accept>
bool drain(Reader<T>& reader, std::uint64_t run_id, RejectionLog& log, Accept&& accept) {
  bool any = false;
  T sample;
  while (reader.take(sample)) {
    any = true;
    std::string reason = sample.run_id == run_id ? checkSample(sample, run_id) : runIdReason(sample.run_id, run_id);
    if (reason.empty()) reason = accept(sample);
    if (!reason.empty()) log.add(TopicTraits<T>::name, sample.step, std::move(reason));
  }
  return any;
}

std::string staleReason(std::uint64_t got, std::uint64_t want) {
  return "step " + std::to_string(got) + " out of order (expected " + std::to_string(want) + ")";
}

}  // namespace

std::string checkSample(const WheelKinematics& s, std::uint64_t run_id) {
  if (s.run_id != run_id) return runIdReason(s.run_id, run_id);
  return checkAll(F("time_s", s.time_s), F("position_x_m", s.position_x_m), F("position_y_m", s.position_y_m),
                  F("heading_rad", s.heading_rad), F("v_lon_m_s", s.v_lon_m_s), F("v_lat_m_s", s.v_lat_m_s),
                  F("omega_rad_s", s.omega_rad_s), F("sinkage_m", s.sinkage_m),
                  F("sinkage_rate_m_s", s.sinkage_rate_m_s));
}

std::string checkSample(const WheelContacts& s, std::uint64_t run_id) {
  if (s.run_id != run_id) return runIdReason(s.run_id, run_id);
  return checkAll(F("time_s", s.time_s), F("force_lon_N", s.force_lon_N), F("force_lat_N", s.force_lat_N),
                  F("force_normal_N", s.force_normal_N), F("resisting_torque_Nm", s.resisting_torque_Nm),
                  F("slip", s.slip), F("sinkage_m", s.sinkage_m), F("jacobian", s.jacobian));
}

std::string checkSample(const SensorReadings& s, std::uint64_t run_id) {
  if (s.run_id != run_id) return runIdReason(s.run_id, run_id);
  return checkAll(F("time_s", s.time_s), F("leg_normal_N", s.leg_normal_N), F("leg_tangential_N", s.leg_tangential_N),
                  F("leg_lateral_N", s.leg_lateral_N), F("wheel_speed_rad_s", s.wheel_speed_rad_s),
                  F("bogie_angle_rad", s.bogie_angle_rad), F("bogie_torque_Nm", s.bogie_torque_Nm),
                  F("body_position_m", s.body_position_m), F("body_orientation_wxyz", s.body_orientation_wxyz),
                  F("body_velocity_m_s", s.body_velocity_m_s),
                  F("body_angular_velocity_rad_s", s.body_angular_velocity_rad_s),
                  F("winch_tension_N", s.winch_tension_N), F("payload_position_m", s.payload_position_m));
}

std::string checkSample(const ActuatorCommands& s, std::uint64_t run_id) {
  if (s.run_id != run_id) return runIdReason(s.run_id, run_id);
  return checkAll(F("wheel_speed_rad_s", s.wheel_speed_rad_s), F("bogie_torque_Nm", s.bogie_torque_Nm),
                  F("payload_position_m", s.payload_position_m));
}

void RejectionLog::add(std::string_view topic, std::uint64_t step, std::string reason) {
  ++count_;
  if (first_.size() < 20) first_.push_back({std::string(topic), step, std::move(reason)});
}

// ================================================================================ plant ====

struct PlantNode::Impl {
  Impl(const RunSetup& s, Transport& t)
      : setup(s),
        model(s.plant),
        state(plant::initialState(model)),
        kin_writer(t.writer<WheelKinematics>()),
        sens_writer(t.writer<SensorReadings>()),
        contacts_reader(t.reader<WheelContacts>()),
        commands_reader(t.reader<ActuatorCommands>()) {
    held.run_id = s.run_id;
  }

  enum class Phase { kPublish, kWaiting, kDone, kFailed };

  const RunSetup& setup;
  plant::PlantModel model;
  plant::PlantWorkspace ws;
  plant::PlantState state;
  std::unique_ptr<Writer<WheelKinematics>> kin_writer;
  std::unique_ptr<Writer<SensorReadings>> sens_writer;
  std::unique_ptr<Reader<WheelContacts>> contacts_reader;
  std::unique_ptr<Reader<ActuatorCommands>> commands_reader;
  Phase phase = Phase::kPublish;
  std::uint64_t k = 0;
  std::optional<WheelContacts> contacts;
  std::optional<ActuatorCommands> command;  // newest usable command for step k
  ActuatorCommands held;                    // last command applied (held when one is late)
  RejectionLog rejections;
  std::string error;
  std::uint64_t late = 0, misses = 0;
  bool realtime = false;
  Clock::time_point t0{}, published_at{};
  plant::WheelKinematicsOutput kin_out;
  plant::SensorOutput sens_out;
  WheelKinematics kin_msg;
  SensorReadings sens_msg;
  std::array<plant::WheelContactInput, plant::kNumWheels> contact_in{};
  plant::PlantCommands cmd_in;

  bool acceptsLateCommands() const { return setup.external_controller || realtime; }

  Clock::time_point commandDeadline() const {
    if (realtime) return t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>((k + 1) * setup.dt_s));
    return published_at + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(setup.command_timeout_s));
  }

  bool publish() {
    if (realtime) {
      if (k == 0) t0 = Clock::now();
      const auto due = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(k * setup.dt_s));
      if (Clock::now() < due) return false;
    }
    plant::computeWheelKinematics(model, ws, state, kin_out);
    plant::computeSensors(model, ws, state, sens_out);
    kin_msg.run_id = sens_msg.run_id = setup.run_id;
    kin_msg.step = sens_msg.step = k;
    kin_msg.time_s = sens_msg.time_s = state.time_s;
    toMessage(kin_out, kin_msg);
    toMessage(sens_out, sens_msg);
    kin_writer->write(kin_msg);
    sens_writer->write(sens_msg);
    published_at = Clock::now();
    phase = Phase::kWaiting;
    return true;
  }

  bool collect() {
    bool any = drain(*contacts_reader, setup.run_id, rejections, [&](const WheelContacts& c) -> std::string {
      if (c.step != k) return staleReason(c.step, k);
      contacts = c;
      return {};
    });
    any |= drain(*commands_reader, setup.run_id, rejections, [&](const ActuatorCommands& c) -> std::string {
      if (acceptsLateCommands() ? c.step > k : c.step != k) return staleReason(c.step, k);
      if (!command || c.step >= command->step) command = c;
      return {};
    });
    return any;
  }

  bool poll() {
    switch (phase) {
      case Phase::kDone:
      case Phase::kFailed:
        return false;
      case Phase::kPublish:
        return publish();
      case Phase::kWaiting:
        break;
    }
    bool progressed = collect();
    if (!contacts) return progressed;
    const bool have_current = command && command->step == k;
    if (!have_current) {
      if (!acceptsLateCommands() || Clock::now() < commandDeadline()) return progressed;
      ++late;  // use the newest earlier command, or hold the last one
    }
    if (command) held = *command;
    fromMessage(*contacts, contact_in);
    fromMessage(held, cmd_in);
    if (state.time_s < setup.settle_s) {
      // Settling: wheels held, actuators off, whatever is commanded.
      cmd_in.wheel_speed_rad_s.fill(0.0);
      cmd_in.bogie_torque_Nm.fill(0.0);
      cmd_in.payload_position_m = setup.plant.rover.payload_initial_x_m;
    }
    const plant::StepStatus status = plant::step(model, ws, state, contact_in, cmd_in, setup.dt_s);
    if (!status.ok()) {
      error = "plant step " + std::to_string(k) + ": " + status.describe();
      phase = Phase::kFailed;
      return true;
    }
    if (realtime && Clock::now() > commandDeadline()) ++misses;
    contacts.reset();
    if (command && command->step == k) command.reset();
    ++k;
    phase = k >= setup.total_steps ? Phase::kDone : Phase::kPublish;
    return true;
  }

  void waitForInput(std::chrono::nanoseconds timeout) {
    if (phase == Phase::kPublish && realtime) {
      const auto due = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(k * setup.dt_s));
      std::this_thread::sleep_until(std::min(due, Clock::now() + timeout));
      return;
    }
    if (phase != Phase::kWaiting) return;
    if (!contacts) {
      contacts_reader->waitForData(timeout);
    } else if (acceptsLateCommands()) {
      const auto left = commandDeadline() - Clock::now();
      if (left > Clock::duration::zero()) {
        commands_reader->waitForData(std::min<std::chrono::nanoseconds>(timeout, left));
      }
    } else {
      commands_reader->waitForData(timeout);
    }
  }
};

PlantNode::PlantNode(const RunSetup& setup, Transport& transport) : impl_(std::make_unique<Impl>(setup, transport)) {}
PlantNode::~PlantNode() = default;
bool PlantNode::poll() { return impl_->poll(); }
void PlantNode::waitForInput(std::chrono::nanoseconds timeout) { impl_->waitForInput(timeout); }
bool PlantNode::done() const { return impl_->phase == Impl::Phase::kDone; }
bool PlantNode::failed() const { return impl_->phase == Impl::Phase::kFailed; }
const std::string& PlantNode::error() const { return impl_->error; }
std::uint64_t PlantNode::step() const { return impl_->k; }
const RejectionLog& PlantNode::rejections() const { return impl_->rejections; }
std::uint64_t PlantNode::lateCommands() const { return impl_->late; }
void PlantNode::setRealtime(bool on) { impl_->realtime = on; }
std::uint64_t PlantNode::deadlineMisses() const { return impl_->misses; }
bool PlantNode::matched() const {
  // Kinematics go to terrain and logger, sensors to controller and logger.
  return impl_->kin_writer->matchedReaders() >= 2 && impl_->sens_writer->matchedReaders() >= 2 &&
         impl_->contacts_reader->matchedWriters() >= 1 && impl_->commands_reader->matchedWriters() >= 1;
}

// ============================================================================== terrain ====

struct TerrainNode::Impl {
  Impl(const RunSetup& s, Transport& t)
      : setup(s),
        model(s.terrain),
        state(model.initialState()),
        reader(t.reader<WheelKinematics>()),
        writer(t.writer<WheelContacts>()) {}

  const RunSetup& setup;
  terrain::TerrainModel model;
  terrain::TerrainState state;
  std::unique_ptr<Reader<WheelKinematics>> reader;
  std::unique_ptr<Writer<WheelContacts>> writer;
  std::uint64_t k = 0;
  bool settled = false;
  RejectionLog rejections;
  std::array<terrain::TerrainWheelInput, terrain::kTerrainWheels> in{};
  std::array<terrain::TerrainWheelOutput, terrain::kTerrainWheels> out{};
  WheelContacts msg;

  bool poll() {
    return drain(*reader, setup.run_id, rejections, [&](const WheelKinematics& m) -> std::string {
      if (m.step != k) return staleReason(m.step, k);
      for (int i = 0; i < terrain::kTerrainWheels; ++i) {
        in[i] = {m.position_x_m[i], m.position_y_m[i], m.v_lon_m_s[i], m.v_lat_m_s[i],
                 m.omega_rad_s[i], m.sinkage_m[i], m.sinkage_rate_m_s[i]};
      }
      // Soil history starts with the run, not with the placing: the settling (wheels held)
      // may let the rover creep across a cell border, and that creep is not a pass. Recorded
      // as one, it made the rear wheels surge when they re-entered those cells seconds later.
      if (!settled && m.time_s >= setup.settle_s) {
        state = model.initialState();
        settled = true;
      }
      model.step(state, in, out);
      msg.run_id = setup.run_id;
      msg.step = m.step;
      msg.time_s = m.time_s;
      for (int i = 0; i < terrain::kTerrainWheels; ++i) {
        msg.force_lon_N[i] = out[i].force_lon_N;
        msg.force_lat_N[i] = out[i].force_lat_N;
        msg.force_normal_N[i] = out[i].force_normal_N;
        msg.resisting_torque_Nm[i] = out[i].resisting_torque_Nm;
        msg.slip[i] = out[i].slip;
        msg.sinkage_m[i] = out[i].sinkage_m;
        msg.passes[i] = out[i].passes;
        std::copy(out[i].jacobian.begin(), out[i].jacobian.end(), msg.jacobian.begin() + i * kJacobianSize);
      }
      writer->write(msg);
      ++k;
      return {};
    });
  }
};

TerrainNode::TerrainNode(const RunSetup& setup, Transport& transport) : impl_(std::make_unique<Impl>(setup, transport)) {}
TerrainNode::~TerrainNode() = default;
bool TerrainNode::poll() { return impl_->poll(); }
void TerrainNode::waitForInput(std::chrono::nanoseconds timeout) { impl_->reader->waitForData(timeout); }
std::uint64_t TerrainNode::step() const { return impl_->k; }
const RejectionLog& TerrainNode::rejections() const { return impl_->rejections; }
bool TerrainNode::matched() const {
  return impl_->reader->matchedWriters() >= 1 && impl_->writer->matchedReaders() >= 2;
}

// =========================================================================== controller ====

struct ControllerNode::Impl {
  Impl(const RunSetup& s, Transport& t)
      : setup(s),
        controller(controller::makeController(s.controller)),
        reader(t.reader<SensorReadings>()),
        writer(t.writer<ActuatorCommands>()) {}

  const RunSetup& setup;
  std::unique_ptr<controller::Controller> controller;
  std::unique_ptr<Reader<SensorReadings>> reader;
  std::unique_ptr<Writer<ActuatorCommands>> writer;
  std::uint64_t k = 0;
  RejectionLog rejections;
  ActuatorCommands msg;
  std::chrono::nanoseconds delay{0};

  bool poll() {
    return drain(*reader, setup.run_id, rejections, [&](const SensorReadings& s) -> std::string {
      if (s.step != k) return staleReason(s.step, k);
      if (delay.count() > 0) std::this_thread::sleep_for(delay);
      msg = ActuatorCommands{};
      msg.run_id = setup.run_id;
      msg.step = s.step;
      msg.payload_position_m = setup.plant.rover.payload_initial_x_m;
      if (s.time_s >= setup.settle_s) {  // the controller starts when the rover has settled
        const controller::ControllerOutput out = controller->step(controllerInput(s));
        msg.wheel_speed_rad_s = out.wheel_speed_rad_s;
        msg.bogie_torque_Nm = out.bogie_torque_Nm;
        msg.payload_position_m = out.payload_position_m;
      }
      writer->write(msg);
      ++k;
      return {};
    });
  }
};

ControllerNode::ControllerNode(const RunSetup& setup, Transport& transport) : impl_(std::make_unique<Impl>(setup, transport)) {}
ControllerNode::~ControllerNode() = default;
bool ControllerNode::poll() { return impl_->poll(); }
void ControllerNode::waitForInput(std::chrono::nanoseconds timeout) { impl_->reader->waitForData(timeout); }
std::uint64_t ControllerNode::step() const { return impl_->k; }
const RejectionLog& ControllerNode::rejections() const { return impl_->rejections; }
bool ControllerNode::matched() const {
  return impl_->reader->matchedWriters() >= 1 && impl_->writer->matchedReaders() >= 2;
}
void ControllerNode::setAnswerDelay(std::chrono::nanoseconds delay) { impl_->delay = delay; }

// =============================================================================== logger ====

struct LoggerNode::Impl {
  Impl(const RunSetup& s, Transport& t)
      : setup(s),
        kin(t.reader<WheelKinematics>()),
        contacts(t.reader<WheelContacts>()),
        sensors(t.reader<SensorReadings>()),
        commands(t.reader<ActuatorCommands>()),
        summary(s.summary) {}

  const RunSetup& setup;
  std::unique_ptr<Reader<WheelKinematics>> kin;
  std::unique_ptr<Reader<WheelContacts>> contacts;
  std::unique_ptr<Reader<SensorReadings>> sensors;
  std::unique_ptr<Reader<ActuatorCommands>> commands;
  std::deque<WheelKinematics> kin_q;
  std::deque<WheelContacts> contacts_q;
  std::deque<SensorReadings> sensors_q;
  std::deque<ActuatorCommands> commands_q;
  std::optional<ActuatorCommands> last_command;
  std::vector<std::unique_ptr<StepSink>> sinks;
  logger::SummaryAccumulator summary;
  std::uint64_t r = 0;  // next step to record
  RejectionLog rejections;
  logger::StepRecord record;
  bool closed = false;

  // Next step expected per topic. Kinematics, contacts and sensors come once per step, in
  // order; commands of an external controller may skip steps but never go back. Anything else
  // (a duplicate, a stale or a future step from a rogue writer) would break the join by step.
  std::uint64_t next_kin = 0, next_contacts = 0, next_sensors = 0, next_commands = 0;

  template <class T>
  bool take(Reader<T>& reader, std::deque<T>& q, std::uint64_t& next, bool may_skip) {
    return drain(reader, setup.run_id, rejections, [&](const T& s) -> std::string {
      if (may_skip ? s.step < next : s.step != next) return staleReason(s.step, next);
      next = s.step + 1;
      q.push_back(s);
      return {};
    });
  }

  // Drops queued samples of steps already recorded (duplicates or late arrivals).
  template <class T>
  static void dropBefore(std::deque<T>& q, std::uint64_t step) {
    while (!q.empty() && q.front().step < step) q.pop_front();
  }

  bool poll() {
    bool any = take(*kin, kin_q, next_kin, false);
    any |= take(*contacts, contacts_q, next_contacts, false);
    any |= take(*sensors, sensors_q, next_sensors, false);
    any |= take(*commands, commands_q, next_commands, setup.external_controller);
    while (r < setup.total_steps) {
      dropBefore(kin_q, r);
      dropBefore(contacts_q, r);
      dropBefore(sensors_q, r);
      if (kin_q.empty() || contacts_q.empty() || sensors_q.empty()) break;
      if (kin_q.front().step != r || contacts_q.front().step != r || sensors_q.front().step != r) break;
      // Commands: exactly step r from an in-run controller; the newest one up to r from an
      // external controller, which runs at its own rate.
      while (!commands_q.empty() && commands_q.front().step <= r) {
        last_command = commands_q.front();
        commands_q.pop_front();
      }
      if (!setup.external_controller && (!last_command || last_command->step != r)) break;
      record.kinematics = kin_q.front();
      record.contacts = contacts_q.front();
      record.sensors = sensors_q.front();
      record.commands = last_command ? *last_command : ActuatorCommands{};
      kin_q.pop_front();
      contacts_q.pop_front();
      sensors_q.pop_front();
      summary.add(record);
      for (auto& sink : sinks) sink->onStep(record);
      ++r;
      any = true;
    }
    return any;
  }

  void waitForInput(std::chrono::nanoseconds timeout) {
    // Whichever topic the next record still misses.
    if (kin_q.empty()) kin->waitForData(timeout);
    else if (contacts_q.empty()) contacts->waitForData(timeout);
    else if (sensors_q.empty()) sensors->waitForData(timeout);
    else commands->waitForData(timeout);
  }
};

LoggerNode::LoggerNode(const RunSetup& setup, Transport& transport) : impl_(std::make_unique<Impl>(setup, transport)) {}
LoggerNode::~LoggerNode() { close(); }
void LoggerNode::addSink(std::unique_ptr<StepSink> sink) { impl_->sinks.push_back(std::move(sink)); }
bool LoggerNode::poll() { return impl_->poll(); }
void LoggerNode::waitForInput(std::chrono::nanoseconds timeout) { impl_->waitForInput(timeout); }
std::uint64_t LoggerNode::stepsRecorded() const { return impl_->r; }
bool LoggerNode::complete() const { return impl_->r >= impl_->setup.total_steps; }
logger::RunSummary LoggerNode::summary() const { return impl_->summary.finish(); }
const RejectionLog& LoggerNode::rejections() const { return impl_->rejections; }
bool LoggerNode::matched() const {
  return impl_->kin->matchedWriters() >= 1 && impl_->contacts->matchedWriters() >= 1 &&
         impl_->sensors->matchedWriters() >= 1 && impl_->commands->matchedWriters() >= 1;
}
void LoggerNode::close() {
  if (impl_->closed) return;
  impl_->closed = true;
  for (auto& sink : impl_->sinks) sink->close();
}

// ============================================================================== CSV sink ====

namespace {
class CsvSink final : public StepSink {
 public:
  explicit CsvSink(const std::string& path) : out_(path) {
    if (!out_) throw std::invalid_argument(path + ": cannot write the CSV time series");
    out_.rdbuf()->pubsetbuf(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    logger::writeCsvHeader(out_);
  }
  void onStep(const logger::StepRecord& r) override { logger::writeCsvRow(out_, r); }
  void close() override { out_.close(); }

 private:
  std::array<char, 1 << 16> buffer_{};
  std::ofstream out_;
};
}  // namespace

std::unique_ptr<StepSink> makeCsvSink(const std::string& path) { return std::make_unique<CsvSink>(path); }

}  // namespace rovercosim::services
