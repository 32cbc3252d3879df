// MCAP recorder and recording reader (see telemetry.hpp). The protobuf types of
// telemetry.proto (idl/telemetry.proto.in and the printed step topics) appear only in this file: callers see the domain structs.
#include "rovercosim/logger/telemetry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "proto_codec.hpp"
#include "rovercosim/logger/columns.hpp"
#include "rovercosim/logger/mcap_protobuf.hpp"
#include "telemetry.pb.h"

#ifndef ROVERCOSIM_VERSION
#define ROVERCOSIM_VERSION "unknown"
#endif

namespace rovercosim::logger {
namespace {

namespace pb = rovercosim::telemetry;
namespace msg = rovercosim::messages;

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

// One codec per recorded topic, resolved once (the descriptors live as long as the program).
template <class Topic, class Proto> const detail::ProtoCodec<Topic>& codec() {
  static const detail::ProtoCodec<Topic> c(Proto::descriptor());
  return c;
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
  for (const SteadyWindow& w : h.summary.windows) {
    pb::SteadyWindow* pw = m.add_windows();
    pw->set_name(w.name);
    pw->set_start_s(w.start_s);
    pw->set_end_s(w.end_s);
  }
  m.set_settle_s(h.settle_s);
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
  for (const pb::SteadyWindow& w : m.windows()) h.summary.windows.push_back({w.name(), w.start_s(), w.end_s()});
  h.settle_s = m.settle_s();
  return h;
}

template <class Proto> ProtobufSchema schemaOf() {
  return {Proto::descriptor()->full_name(), buildFileDescriptorSet(*Proto::descriptor())};
}

}  // namespace

std::string softwareVersion() { return ROVERCOSIM_VERSION; }

std::vector<TelemetryChannel> telemetryChannels(bool scene) {
  std::vector<TelemetryChannel> c = {{std::string(kTopicRunHeader), schemaOf<pb::RunHeader>()},
                                     {std::string(kTopicWheelKinematics), schemaOf<pb::WheelKinematics>()},
                                     {std::string(kTopicWheelContacts), schemaOf<pb::WheelContacts>()},
                                     {std::string(kTopicSensorReadings), schemaOf<pb::SensorReadings>()},
                                     {std::string(kTopicActuatorCommands), schemaOf<pb::ActuatorCommands>()}};
  if (scene) {
    c.push_back({std::string(kTopicScene), sceneUpdateSchema()});
    c.push_back({std::string(kTopicTransforms), frameTransformsSchema()});
  }
  return c;
}

std::string encodeRunHeader(const RunHeaderInfo& header) {
  RunHeaderInfo h = header;
  if (h.start_time_unix_ns == 0) h.start_time_unix_ns = wallNowNs();
  if (h.software_version.empty()) h.software_version = softwareVersion();
  return toProto(h).SerializeAsString();
}

void encodeStep(const StepRecord& r, std::array<std::string, 4>& out) {
  codec<msg::WheelKinematics, pb::WheelKinematics>().serialize(r.kinematics, out[0]);
  codec<msg::WheelContacts, pb::WheelContacts>().serialize(r.contacts, out[1]);
  codec<msg::SensorReadings, pb::SensorReadings>().serialize(r.sensors, out[2]);
  codec<msg::ActuatorCommands, pb::ActuatorCommands>().serialize(r.commands, out[3]);
}

std::uint64_t sceneEverySteps(double dt_s) {
  return dt_s > 0.0 ? std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(0.05 / dt_s))) : 1;
}

McapRecorder::McapRecorder(const std::string& path, const RunHeaderInfo& header, McapWriterParams params,
                           std::optional<SceneGeometry> scene)
    : writer_(path, "", "rovercosim " + softwareVersion(), params) {
  const auto channels = telemetryChannels(scene.has_value());
  std::vector<std::uint16_t> ids;
  for (const TelemetryChannel& c : channels) {
    ids.push_back(writer_.addChannel(writer_.addSchema(c.schema.name, "protobuf", c.schema.descriptor_set), c.topic,
                                     "protobuf"));
  }
  for (std::size_t i = 0; i < ch_step_.size(); ++i) ch_step_[i] = ids[1 + i];
  if (scene) {
    scene_.emplace(*scene);
    ch_scene_ = ids[5];
    ch_tf_ = ids[6];
    scene_every_ = sceneEverySteps(header.summary.dt_s);
  }
  writer_.write(ids[0], 0, 0, wallNowNs(), encodeRunHeader(header));
  // The header is what makes a cut file interpretable: commit it at once.
  writer_.flush();
}

void McapRecorder::onStep(const StepRecord& r) {
  const std::uint64_t wall = wallNowNs();
  encodeStep(r, payloads_);
  const auto seq = static_cast<std::uint32_t>(r.kinematics.step);
  writer_.write(ch_step_[0], seq, toNs(r.kinematics.time_s), wall, payloads_[0]);
  writer_.write(ch_step_[1], seq, toNs(r.contacts.time_s), wall, payloads_[1]);
  writer_.write(ch_step_[2], seq, toNs(r.sensors.time_s), wall, payloads_[2]);
  // Commands carry no time: they belong to the step they are applied from, t_k.
  writer_.write(ch_step_[3], seq, toNs(r.kinematics.time_s), wall, payloads_[3]);
  if (scene_ && r.kinematics.step % scene_every_ == 0) {
    writer_.write(ch_tf_, seq, toNs(r.kinematics.time_s), wall, scene_->frameTransforms(r));
    writer_.write(ch_scene_, seq, toNs(r.kinematics.time_s), wall, scene_->sceneUpdate(r));
  }
}

void McapRecorder::close() { writer_.close(); }

namespace {

enum class ChannelKind { kNone, kHeader, kKinematics, kContacts, kSensors, kCommands };

/// What each channel of a recording carries; throws naming the file when one of ours is not
/// protobuf.
std::map<std::uint16_t, ChannelKind> channelKinds(const McapReadResult& file, const std::string& path) {
  std::map<std::uint16_t, ChannelKind> kind;
  for (const auto& [id, ch] : file.channels) {
    ChannelKind k = ChannelKind::kNone;
    if (ch.topic == kTopicRunHeader) k = ChannelKind::kHeader;
    if (ch.topic == kTopicWheelKinematics) k = ChannelKind::kKinematics;
    if (ch.topic == kTopicWheelContacts) k = ChannelKind::kContacts;
    if (ch.topic == kTopicSensorReadings) k = ChannelKind::kSensors;
    if (ch.topic == kTopicActuatorCommands) k = ChannelKind::kCommands;
    if (k != ChannelKind::kNone && ch.message_encoding != "protobuf") {
      throw std::invalid_argument(path + ": channel " + ch.topic + " has encoding " + ch.message_encoding +
                                  ", expected protobuf");
    }
    kind[id] = k;
  }
  return kind;
}

/// Gathers the four step topics' samples by step: a step is complete when all four arrived.
class StepAssembler {
 public:
  /// Decodes one step topic's message; throws std::invalid_argument when it does not decode.
  void add(ChannelKind kind, const std::string& data) {
    if (kind == ChannelKind::kKinematics) decode(data, kin_, &StepRecord::kinematics, 1u);
    if (kind == ChannelKind::kContacts) decode(data, con_, &StepRecord::contacts, 2u);
    if (kind == ChannelKind::kSensors) decode(data, sen_, &StepRecord::sensors, 4u);
    if (kind == ChannelKind::kCommands) decode(data, cmd_, &StepRecord::commands, 8u);
  }
  /// The complete steps in ascending order into `rec.steps`, the others counted as partial.
  void finish(Recording& rec) {
    rec.steps.reserve(by_step_.size());
    for (auto& [step, p] : by_step_) {
      if (p.have == 15u) {
        rec.steps.push_back(p.r);
      } else {
        ++rec.partial_steps;
      }
    }
  }

 private:
  struct Partial {
    StepRecord r;
    unsigned have = 0;  // bit per topic
  };
  template <class Topic, class Proto>
  void decode(const std::string& data, Proto& scratch, Topic StepRecord::*slot, unsigned bit) {
    if (!scratch.ParseFromString(data)) throw std::invalid_argument("undecodable payload");
    Topic sample;
    codec<Topic, Proto>().fromProto(scratch, sample);
    Partial& partial = by_step_[sample.step];
    partial.r.*slot = sample;
    partial.have |= bit;
  }

  std::map<std::uint64_t, Partial> by_step_;
  pb::WheelKinematics kin_;  // scratch messages, reused
  pb::WheelContacts con_;
  pb::SensorReadings sen_;
  pb::ActuatorCommands cmd_;
};

}  // namespace

Recording readRecording(const std::string& path) {
  Recording rec;
  try {
    rec.file = readMcapFile(path);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": not an MCAP file (" + e.what() + ")");
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(path + ": cannot read (" + e.what() + ")");
  }
  const std::map<std::uint16_t, ChannelKind> kind = channelKinds(rec.file, path);
  StepAssembler steps;
  bool any_known = false;
  bool first_time = true;
  for (const McapMessage& m : rec.file.messages) {
    const auto it = kind.find(m.channel_id);
    if (it == kind.end()) continue;
    ++rec.messages_per_topic[rec.file.channels.at(m.channel_id).topic];  // the scene's too
    if (it->second == ChannelKind::kNone) continue;
    any_known = true;
    if (m.publish_time_ns != 0) {
      rec.first_publish_time_ns = rec.first_publish_time_ns == 0 ? m.publish_time_ns
                                                                 : std::min(rec.first_publish_time_ns, m.publish_time_ns);
      rec.last_publish_time_ns = std::max(rec.last_publish_time_ns, m.publish_time_ns);
    }
    try {
      if (it->second == ChannelKind::kHeader) {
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
      steps.add(it->second, m.data);
    } catch (const std::invalid_argument& e) {
      rec.file.problems.push_back("message on " + rec.file.channels.at(m.channel_id).topic + " (sequence " +
                                  std::to_string(m.sequence) + "): " + e.what());
    }
  }
  if (!any_known && !rec.file.truncated) {
    throw std::invalid_argument(path + ": holds no rovercosim telemetry channels");
  }
  steps.finish(rec);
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

RecordingSpan recordingSpan(const Recording& recording) {
  RecordingSpan span;
  if (recording.steps.empty()) return span;
  span.steps = recording.steps.size();
  span.first_step_s = recording.steps.front().kinematics.time_s;
  span.last_step_s = recording.steps.back().kinematics.time_s;
  span.dt_s = summaryConfigOf(recording).dt_s;
  // To the nanosecond, the resolution of MCAP log times: step times summed from dt drift by
  // ~1e-12 s, and an 8 s run should cover 8 s, not 8.000000000001.
  const auto ns = [](double t) { return std::round(t * 1e9) / 1e9; };
  span.start_s = ns(span.first_step_s);
  span.end_s = ns(span.last_step_s + span.dt_s);
  return span;
}

RunSummary summarizeRecording(const Recording& recording, const SummaryConfig& config) {
  SummaryAccumulator acc(config);
  for (const StepRecord& r : recording.steps) acc.onStep(r);
  RunSummary s = acc.finish();
  // The runner reports the time reached after the last step, steps * dt.
  s.sim_time_s = static_cast<double>(s.steps) * config.dt_s;
  return s;
}

}  // namespace rovercosim::logger
