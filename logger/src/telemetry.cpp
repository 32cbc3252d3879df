// MCAP recorder and recording reader (see telemetry.hpp). The protobuf types of
// idl/telemetry.proto appear only in this file: callers see the domain structs.
#include "rovercosim/logger/telemetry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "rovercosim/logger/mcap_protobuf.hpp"
#include "telemetry.pb.h"

#ifndef ROVERCOSIM_VERSION
#define ROVERCOSIM_VERSION "unknown"
#endif

namespace rovercosim::logger {
namespace {

namespace pb = rovercosim::telemetry;
namespace sv = rovercosim::services;

template <class Array>
void put(google::protobuf::RepeatedField<double>* field, const Array& a) {
  field->Clear();
  field->Reserve(static_cast<int>(a.size()));
  for (double v : a) field->AddAlreadyReserved(v);
}

// Copies a repeated field into a fixed array; a size mismatch is a damaged/foreign message.
template <class T, std::size_t N, class Field>
void get(std::array<T, N>& out, const Field& field, const char* name) {
  if (static_cast<std::size_t>(field.size()) != N) {
    throw std::invalid_argument(std::string(name) + " has " + std::to_string(field.size()) +
                                " values, expected " + std::to_string(N));
  }
  std::copy(field.begin(), field.end(), out.begin());
}

std::uint64_t wallNowNs() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

// Simulation time to MCAP log time; negative or non-finite times clamp to 0.
std::uint64_t toNs(double time_s) {
  if (!(time_s > 0.0) || !std::isfinite(time_s)) return 0;
  return static_cast<std::uint64_t>(std::llround(time_s * 1e9));
}

void toProto(const sv::WheelKinematics& s, pb::WheelKinematics& m) {
  m.set_run_id(s.run_id);
  m.set_step(s.step);
  m.set_time_s(s.time_s);
  put(m.mutable_position_x_m(), s.position_x_m);
  put(m.mutable_position_y_m(), s.position_y_m);
  put(m.mutable_heading_rad(), s.heading_rad);
  put(m.mutable_v_lon_m_s(), s.v_lon_m_s);
  put(m.mutable_v_lat_m_s(), s.v_lat_m_s);
  put(m.mutable_omega_rad_s(), s.omega_rad_s);
  put(m.mutable_sinkage_m(), s.sinkage_m);
  put(m.mutable_sinkage_rate_m_s(), s.sinkage_rate_m_s);
}

void fromProto(const pb::WheelKinematics& m, sv::WheelKinematics& s) {
  s.run_id = m.run_id();
  s.step = m.step();
  s.time_s = m.time_s();
  get(s.position_x_m, m.position_x_m(), "position_x_m");
  get(s.position_y_m, m.position_y_m(), "position_y_m");
  get(s.heading_rad, m.heading_rad(), "heading_rad");
  get(s.v_lon_m_s, m.v_lon_m_s(), "v_lon_m_s");
  get(s.v_lat_m_s, m.v_lat_m_s(), "v_lat_m_s");
  get(s.omega_rad_s, m.omega_rad_s(), "omega_rad_s");
  get(s.sinkage_m, m.sinkage_m(), "sinkage_m");
  get(s.sinkage_rate_m_s, m.sinkage_rate_m_s(), "sinkage_rate_m_s");
}

void toProto(const sv::WheelContacts& s, pb::WheelContacts& m) {
  m.set_run_id(s.run_id);
  m.set_step(s.step);
  m.set_time_s(s.time_s);
  put(m.mutable_force_lon_n(), s.force_lon_N);
  put(m.mutable_force_lat_n(), s.force_lat_N);
  put(m.mutable_force_normal_n(), s.force_normal_N);
  put(m.mutable_resisting_torque_nm(), s.resisting_torque_Nm);
  put(m.mutable_slip(), s.slip);
  put(m.mutable_sinkage_m(), s.sinkage_m);
  m.mutable_passes()->Clear();
  for (std::int32_t p : s.passes) m.add_passes(p);
  put(m.mutable_jacobian(), s.jacobian);
}

void fromProto(const pb::WheelContacts& m, sv::WheelContacts& s) {
  s.run_id = m.run_id();
  s.step = m.step();
  s.time_s = m.time_s();
  get(s.force_lon_N, m.force_lon_n(), "force_lon_N");
  get(s.force_lat_N, m.force_lat_n(), "force_lat_N");
  get(s.force_normal_N, m.force_normal_n(), "force_normal_N");
  get(s.resisting_torque_Nm, m.resisting_torque_nm(), "resisting_torque_Nm");
  get(s.slip, m.slip(), "slip");
  get(s.sinkage_m, m.sinkage_m(), "sinkage_m");
  get(s.passes, m.passes(), "passes");
  get(s.jacobian, m.jacobian(), "jacobian");
}

void toProto(const sv::SensorReadings& s, pb::SensorReadings& m) {
  m.set_run_id(s.run_id);
  m.set_step(s.step);
  m.set_time_s(s.time_s);
  put(m.mutable_leg_normal_n(), s.leg_normal_N);
  put(m.mutable_leg_tangential_n(), s.leg_tangential_N);
  put(m.mutable_leg_lateral_n(), s.leg_lateral_N);
  put(m.mutable_wheel_speed_rad_s(), s.wheel_speed_rad_s);
  put(m.mutable_bogie_angle_rad(), s.bogie_angle_rad);
  put(m.mutable_bogie_torque_nm(), s.bogie_torque_Nm);
  put(m.mutable_body_position_m(), s.body_position_m);
  put(m.mutable_body_orientation_wxyz(), s.body_orientation_wxyz);
  put(m.mutable_body_velocity_m_s(), s.body_velocity_m_s);
  put(m.mutable_body_angular_velocity_rad_s(), s.body_angular_velocity_rad_s);
  m.set_winch_tension_n(s.winch_tension_N);
  m.set_payload_position_m(s.payload_position_m);
}

void fromProto(const pb::SensorReadings& m, sv::SensorReadings& s) {
  s.run_id = m.run_id();
  s.step = m.step();
  s.time_s = m.time_s();
  get(s.leg_normal_N, m.leg_normal_n(), "leg_normal_N");
  get(s.leg_tangential_N, m.leg_tangential_n(), "leg_tangential_N");
  get(s.leg_lateral_N, m.leg_lateral_n(), "leg_lateral_N");
  get(s.wheel_speed_rad_s, m.wheel_speed_rad_s(), "wheel_speed_rad_s");
  get(s.bogie_angle_rad, m.bogie_angle_rad(), "bogie_angle_rad");
  get(s.bogie_torque_Nm, m.bogie_torque_nm(), "bogie_torque_Nm");
  get(s.body_position_m, m.body_position_m(), "body_position_m");
  get(s.body_orientation_wxyz, m.body_orientation_wxyz(), "body_orientation_wxyz");
  get(s.body_velocity_m_s, m.body_velocity_m_s(), "body_velocity_m_s");
  get(s.body_angular_velocity_rad_s, m.body_angular_velocity_rad_s(), "body_angular_velocity_rad_s");
  s.winch_tension_N = m.winch_tension_n();
  s.payload_position_m = m.payload_position_m();
}

void toProto(const sv::ActuatorCommands& s, pb::ActuatorCommands& m) {
  m.set_run_id(s.run_id);
  m.set_step(s.step);
  put(m.mutable_wheel_speed_rad_s(), s.wheel_speed_rad_s);
  put(m.mutable_bogie_torque_nm(), s.bogie_torque_Nm);
  m.set_payload_position_m(s.payload_position_m);
}

void fromProto(const pb::ActuatorCommands& m, sv::ActuatorCommands& s) {
  s.run_id = m.run_id();
  s.step = m.step();
  get(s.wheel_speed_rad_s, m.wheel_speed_rad_s(), "wheel_speed_rad_s");
  get(s.bogie_torque_Nm, m.bogie_torque_nm(), "bogie_torque_Nm");
  s.payload_position_m = m.payload_position_m();
}

pb::RunHeader toProto(const RunHeaderInfo& h) {
  pb::RunHeader m;
  m.set_run_id(h.run_id);
  m.set_scenario_name(h.scenario_name);
  m.set_scenario_json(h.scenario_json);
  m.set_software_version(h.software_version);
  m.set_vendors(h.vendors);
  m.set_mode(h.mode);
  m.set_start_time_unix_ns(h.start_time_unix_ns);
  m.set_dt_s(h.summary.dt_s);
  m.set_total_steps(h.total_steps);
  m.set_steady_start_s(h.summary.steady_start_s);
  m.set_steady_end_s(h.summary.steady_end_s);
  m.set_wheel_radius_m(h.summary.wheel_radius_m);
  return m;
}

RunHeaderInfo fromProto(const pb::RunHeader& m) {
  RunHeaderInfo h;
  h.run_id = m.run_id();
  h.scenario_name = m.scenario_name();
  h.scenario_json = m.scenario_json();
  h.software_version = m.software_version();
  h.vendors = m.vendors();
  h.mode = m.mode();
  h.start_time_unix_ns = m.start_time_unix_ns();
  h.total_steps = m.total_steps();
  h.summary.dt_s = m.dt_s();
  h.summary.steady_start_s = m.steady_start_s();
  h.summary.steady_end_s = m.steady_end_s();
  h.summary.wheel_radius_m = m.wheel_radius_m();
  return h;
}

template <class Proto>
std::uint16_t addChannelFor(McapWriter& w, std::string_view topic) {
  const auto* d = Proto::descriptor();
  const auto schema = w.addSchema(d->full_name(), "protobuf", buildFileDescriptorSet(*d));
  return w.addChannel(schema, std::string(topic), "protobuf");
}

}  // namespace

std::string softwareVersion() { return ROVERCOSIM_VERSION; }

McapRecorder::McapRecorder(const std::string& path, const RunHeaderInfo& header, McapWriterParams params)
    : writer_(path, "", "rovercosim " + softwareVersion(), params) {
  const auto ch_header = addChannelFor<pb::RunHeader>(writer_, kTopicRunHeader);
  ch_kinematics_ = addChannelFor<pb::WheelKinematics>(writer_, kTopicWheelKinematics);
  ch_contacts_ = addChannelFor<pb::WheelContacts>(writer_, kTopicWheelContacts);
  ch_sensors_ = addChannelFor<pb::SensorReadings>(writer_, kTopicSensorReadings);
  ch_commands_ = addChannelFor<pb::ActuatorCommands>(writer_, kTopicActuatorCommands);
  RunHeaderInfo h = header;
  if (h.start_time_unix_ns == 0) h.start_time_unix_ns = wallNowNs();
  if (h.software_version.empty()) h.software_version = softwareVersion();
  writer_.write(ch_header, 0, 0, wallNowNs(), toProto(h).SerializeAsString());
  // The header is what makes a cut file interpretable: commit it at once.
  writer_.flush();
}

void McapRecorder::onStep(const StepRecord& r) {
  // Protobuf messages are thread_local scratch: no allocation per step once warmed up.
  thread_local pb::WheelKinematics kin;
  thread_local pb::WheelContacts con;
  thread_local pb::SensorReadings sen;
  thread_local pb::ActuatorCommands cmd;
  const std::uint64_t wall = wallNowNs();
  const auto seq = static_cast<std::uint32_t>(r.kinematics.step);
  const std::uint64_t t = toNs(r.kinematics.time_s);
  toProto(r.kinematics, kin);
  kin.SerializeToString(&scratch_);
  writer_.write(ch_kinematics_, seq, t, wall, scratch_);
  toProto(r.contacts, con);
  con.SerializeToString(&scratch_);
  writer_.write(ch_contacts_, static_cast<std::uint32_t>(r.contacts.step), toNs(r.contacts.time_s), wall, scratch_);
  toProto(r.sensors, sen);
  sen.SerializeToString(&scratch_);
  writer_.write(ch_sensors_, static_cast<std::uint32_t>(r.sensors.step), toNs(r.sensors.time_s), wall, scratch_);
  toProto(r.commands, cmd);
  cmd.SerializeToString(&scratch_);
  // Commands carry no time: they belong to the step they are applied from, t_k.
  writer_.write(ch_commands_, static_cast<std::uint32_t>(r.commands.step), t, wall, scratch_);
}

void McapRecorder::close() { writer_.close(); }

Recording readRecording(const std::string& path) {
  Recording rec;
  try {
    rec.file = readMcapFile(path);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": not an MCAP file (" + e.what() + ")");
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(path + ": cannot read (" + e.what() + ")");
  }
  enum Kind { kNone, kHeader, kKin, kCon, kSen, kCmd };
  std::map<std::uint16_t, Kind> kind;
  for (const auto& [id, ch] : rec.file.channels) {
    Kind k = kNone;
    if (ch.topic == kTopicRunHeader) k = kHeader;
    if (ch.topic == kTopicWheelKinematics) k = kKin;
    if (ch.topic == kTopicWheelContacts) k = kCon;
    if (ch.topic == kTopicSensorReadings) k = kSen;
    if (ch.topic == kTopicActuatorCommands) k = kCmd;
    if (k != kNone && ch.message_encoding != "protobuf") {
      throw std::invalid_argument(path + ": channel " + ch.topic + " has encoding " + ch.message_encoding +
                                  ", expected protobuf");
    }
    kind[id] = k;
  }
  struct Partial {
    StepRecord r;
    unsigned have = 0;  // bit per topic
  };
  std::map<std::uint64_t, Partial> by_step;
  pb::WheelKinematics kin;
  pb::WheelContacts con;
  pb::SensorReadings sen;
  pb::ActuatorCommands cmd;
  bool any_known = false;
  bool first_time = true;
  for (const McapMessage& m : rec.file.messages) {
    const auto it = kind.find(m.channel_id);
    if (it == kind.end() || it->second == kNone) continue;
    any_known = true;
    ++rec.messages_per_topic[rec.file.channels.at(m.channel_id).topic];
    const auto fail = [&](const std::string& why) {
      rec.file.problems.push_back("message on " + rec.file.channels.at(m.channel_id).topic + " (sequence " +
                                  std::to_string(m.sequence) + "): " + why);
    };
    try {
      if (it->second == kHeader) {
        pb::RunHeader h;
        if (!h.ParseFromString(m.data)) throw std::invalid_argument("undecodable RunHeader");
        rec.header = fromProto(h);
        rec.has_header = true;
        continue;
      }
      if (first_time) rec.first_log_time_ns = m.log_time_ns;
      first_time = false;
      rec.first_log_time_ns = std::min(rec.first_log_time_ns, m.log_time_ns);
      rec.last_log_time_ns = std::max(rec.last_log_time_ns, m.log_time_ns);
      std::uint64_t step = 0;
      unsigned bit = 0;
      StepRecord tmp;
      switch (it->second) {
        case kKin:
          if (!kin.ParseFromString(m.data)) throw std::invalid_argument("undecodable payload");
          fromProto(kin, tmp.kinematics);
          step = tmp.kinematics.step, bit = 1;
          by_step[step].r.kinematics = tmp.kinematics;
          break;
        case kCon:
          if (!con.ParseFromString(m.data)) throw std::invalid_argument("undecodable payload");
          fromProto(con, tmp.contacts);
          step = tmp.contacts.step, bit = 2;
          by_step[step].r.contacts = tmp.contacts;
          break;
        case kSen:
          if (!sen.ParseFromString(m.data)) throw std::invalid_argument("undecodable payload");
          fromProto(sen, tmp.sensors);
          step = tmp.sensors.step, bit = 4;
          by_step[step].r.sensors = tmp.sensors;
          break;
        case kCmd:
          if (!cmd.ParseFromString(m.data)) throw std::invalid_argument("undecodable payload");
          fromProto(cmd, tmp.commands);
          step = tmp.commands.step, bit = 8;
          by_step[step].r.commands = tmp.commands;
          break;
        default:
          break;
      }
      by_step[step].have |= bit;
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
  }
  if (!any_known && !rec.file.truncated) {
    throw std::invalid_argument(path + ": holds no rovercosim telemetry channels");
  }
  rec.steps.reserve(by_step.size());
  for (auto& [step, p] : by_step) {
    if (p.have == 15u) {
      rec.steps.push_back(p.r);
    } else {
      ++rec.partial_steps;
    }
  }
  rec.file.messages.clear();
  rec.file.messages.shrink_to_fit();
  return rec;
}

SummaryConfig summaryConfigOf(const Recording& recording) {
  if (recording.has_header) return recording.header.summary;
  SummaryConfig c;
  if (recording.steps.size() >= 2) {
    c.dt_s = recording.steps[1].kinematics.time_s - recording.steps[0].kinematics.time_s;
  }
  c.steady_start_s = recording.steps.empty() ? 0.0 : recording.steps.front().kinematics.time_s;
  c.steady_end_s = recording.steps.empty() ? 0.0 : recording.steps.back().kinematics.time_s;
  return c;
}

RunSummary summarizeRecording(const Recording& recording, const SummaryConfig& config) {
  SummaryAccumulator acc(config);
  for (const StepRecord& r : recording.steps) acc.add(r);
  RunSummary s = acc.finish();
  // The runner reports the time reached after the last step, steps * dt.
  s.sim_time_s = static_cast<double>(s.steps) * config.dt_s;
  return s;
}

const std::vector<std::string>& signalNames() {
  static const std::vector<std::string> names = [] {
    std::ostringstream header;
    writeCsvHeader(header);
    std::vector<std::string> out;
    std::string line = header.str();
    if (!line.empty() && line.back() == '\n') line.pop_back();
    std::istringstream in(line);
    for (std::string name; std::getline(in, name, ',');) out.push_back(name);
    return out;
  }();
  return names;
}

void signalValues(const StepRecord& r, std::vector<double>& v) {
  // Same order as writeCsvRow (a test checks both agree value by value).
  v.clear();
  v.push_back(static_cast<double>(r.kinematics.step));
  v.push_back(r.kinematics.time_s);
  const services::WheelArray* arrays[] = {&r.kinematics.position_x_m, &r.kinematics.position_y_m,
                                          &r.kinematics.v_lon_m_s,    &r.kinematics.v_lat_m_s,
                                          &r.kinematics.omega_rad_s,  &r.kinematics.sinkage_m,
                                          &r.contacts.force_normal_N, &r.contacts.force_lon_N,
                                          &r.contacts.force_lat_N,    &r.contacts.resisting_torque_Nm,
                                          &r.contacts.slip};
  for (const auto* a : arrays) v.insert(v.end(), a->begin(), a->end());
  for (int p : r.contacts.passes) v.push_back(static_cast<double>(p));
  v.insert(v.end(), r.sensors.leg_normal_N.begin(), r.sensors.leg_normal_N.end());
  v.insert(v.end(), r.commands.wheel_speed_rad_s.begin(), r.commands.wheel_speed_rad_s.end());
  for (int b = 0; b < 3; ++b) {
    v.push_back(r.sensors.bogie_angle_rad[b]);
    v.push_back(r.sensors.bogie_torque_Nm[b]);
    v.push_back(r.commands.bogie_torque_Nm[b]);
  }
  v.insert(v.end(), r.sensors.body_position_m.begin(), r.sensors.body_position_m.end());
  v.insert(v.end(), r.sensors.body_orientation_wxyz.begin(), r.sensors.body_orientation_wxyz.end());
  v.insert(v.end(), r.sensors.body_velocity_m_s.begin(), r.sensors.body_velocity_m_s.end());
  v.push_back(r.sensors.winch_tension_N);
  v.push_back(r.sensors.payload_position_m);
  v.push_back(normalForceDispersion(r.contacts.force_normal_N, false));
  v.push_back(normalForceDispersion(r.contacts.force_normal_N, true));
  double total = 0.0;
  for (double x : r.contacts.force_lon_N) total += x;
  v.push_back(total);
}

}  // namespace rovercosim::logger
