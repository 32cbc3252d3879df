// Example external controller: a stand-alone process that drives a co-simulation run (scenario
// controller.mode "external") through the public DDS topics only, the way a real rover
// controller would. It links nothing of the project but the Fast DDS types generated from
// idl/rovercosim.idl. See README.md.
//
//   rovercosim_external_controller --domain 7 [--rate 200] [--timeout 600] [--idle-timeout 2]
//       [--wheel-speed 0.4] [--kp 0.2] [--ki 1.0] [--torque-limit 60] [--rate-limit 100]
//       [--start-time 1.0] [--run-id ID] [--quiet]
//
// Exit status: 0 stopped by RunControl STOP or the run's RunResult, 1 RunControl ABORT,
// 2 bad command line, 3 timed out, 4 DDS set-up failed.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include <rovercosim/idl/fastdds/rovercosim.h>
#include <rovercosim/idl/fastdds/rovercosimPubSubTypes.h>

#include "control_law.hpp"

namespace {

namespace dds = eprosima::fastdds::dds;
namespace idl = rovercosim::idl;
namespace ec = rovercosim::external_controller;
using Clock = std::chrono::steady_clock;

struct Options {
  int domain = 0;
  double rate_hz = 200.0;
  double timeout_s = 600.0;
  double idle_timeout_s = 2.0;
  std::uint64_t run_id = 0;
  bool quiet = false;
  ec::LawParams law;
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "rovercosim_external_controller: " << why << "\n"
            << "usage: rovercosim_external_controller --domain ID [--rate HZ] [--timeout S] [--idle-timeout S]\n"
            << "       [--wheel-speed RAD_S] [--kp NM_PER_N] [--ki NM_PER_NS] [--torque-limit NM]\n"
            << "       [--rate-limit NM_S] [--start-time S] [--run-id ID] [--quiet]\n";
  std::exit(2);
}

double number(const char* flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v)) usage(std::string(flag) + ": not a number: " + text);
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quiet") { o.quiet = true; continue; }
    if (a == "--help" || a == "-h") usage("drives an external-controller run over the public DDS topics");
    if (i + 1 >= argc) usage(a + ": missing value");
    const char* v = argv[++i];
    if (a == "--domain") o.domain = static_cast<int>(number("--domain", v));
    else if (a == "--rate") o.rate_hz = number("--rate", v);
    else if (a == "--timeout") o.timeout_s = number("--timeout", v);
    else if (a == "--idle-timeout") o.idle_timeout_s = number("--idle-timeout", v);
    else if (a == "--run-id") o.run_id = std::strtoull(v, nullptr, 10);
    else if (a == "--wheel-speed") o.law.wheel_speed_rad_s = number("--wheel-speed", v);
    else if (a == "--kp") o.law.kp_Nm_per_N = number("--kp", v);
    else if (a == "--ki") o.law.ki_Nm_per_N_s = number("--ki", v);
    else if (a == "--torque-limit") o.law.torque_limit_Nm = number("--torque-limit", v);
    else if (a == "--rate-limit") o.law.rate_limit_Nm_s = number("--rate-limit", v);
    else if (a == "--start-time") o.law.start_time_s = number("--start-time", v);
    else usage("unknown option " + a);
  }
  if (o.domain < 0 || o.domain > 232) usage("--domain " + std::to_string(o.domain) + ": allowed 0..232");
  if (!(o.rate_hz > 0.0 && o.rate_hz <= 10000.0)) usage("--rate: allowed (0, 10000] Hz");
  if (!(o.timeout_s > 0.0)) usage("--timeout: allowed > 0 s");
  if (!(o.idle_timeout_s > 0.0)) usage("--idle-timeout: allowed > 0 s");
  try {
    ec::validate(o.law);
  } catch (const std::invalid_argument& e) {
    usage(e.what());
  }
  return o;
}

// --- QoS: must be compatible with the co-simulation's (services/transport/README.md) --------
enum class Qos { kConfiguration, kStepData, kStatus };

// Repair timing as the nodes' (services/transport/src/fastdds_transport.cpp): Fast DDS's
// default 3 s heartbeat period leaves a lost sample unrepaired for seconds. It is also our
// best reading of the rare ExternalControllerDds/cyclonedds failure (no controller status
// within 3 s while its commands arrived): a reliable reader that matched late may wait for the
// writer's next heartbeat, and the 10 Hz status writer sends too little to piggyback one.
void applyRepairTimes(dds::DataWriterQos& q) {
  q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t{0, 10'000'000};
  q.reliable_writer_qos().times.nackResponseDelay = eprosima::fastrtps::Duration_t{0, 1'000'000};
}
void applyRepairTimes(dds::DataReaderQos& q) {
  q.reliable_reader_qos().times.heartbeatResponseDelay = eprosima::fastrtps::Duration_t{0, 1'000'000};
}

template <class Q> void applyQos(Q& q, dds::DataRepresentationQosPolicy& representation, Qos kind) {
  q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  applyRepairTimes(q);
  representation.m_value.clear();
  representation.m_value.push_back(dds::XCDR_DATA_REPRESENTATION);  // plain XCDR1, like the nodes
  q.data_sharing().off();
  switch (kind) {
    case Qos::kConfiguration:
      q.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;  // late joiners get the config
      q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = 1;
      break;
    case Qos::kStepData:
      q.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      q.history().kind = dds::KEEP_ALL_HISTORY_QOS;
      break;
    case Qos::kStatus:
      q.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = 32;
      break;
  }
}

// Same network set-up as the nodes: loopback unless ROVERCOSIM_DDS_LOOPBACK=0 (then the
// factory defaults, so FASTRTPS_DEFAULT_PROFILES_FILE, e.g. a discovery server, applies).
dds::DomainParticipantQos participantQos() {
  dds::DomainParticipantQos q;
  dds::DomainParticipantFactory::get_instance()->get_default_participant_qos(q);
  q.name("rovercosim_external_controller");
  const char* loop = std::getenv("ROVERCOSIM_DDS_LOOPBACK");
  if (loop == nullptr || std::string(loop) != "0") {
    q.transport().use_builtin_transports = false;
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    const char* shm = std::getenv("ROVERCOSIM_FASTDDS_SHM");
    if (shm == nullptr || std::string(shm) != "0") {
      q.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
    }
    q.transport().user_transports.push_back(udp);
  }
  return q;
}

/// RAII owner of the participant and everything it contains.
class Participant {
 public:
  explicit Participant(int domain) {
    participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(domain, participantQos());
    if (participant_ == nullptr) throw std::runtime_error("cannot create a participant on domain " + std::to_string(domain));
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (publisher_ == nullptr || subscriber_ == nullptr) {
      destroy();  // the destructor does not run for a throwing constructor
      throw std::runtime_error("cannot create publisher/subscriber");
    }
  }
  ~Participant() { destroy(); }
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  template <class PubSub> dds::Topic* topic(const char* name) {
    dds::TypeSupport type(new PubSub());
    type.register_type(participant_);  // again for the same type: harmless
    dds::Topic* t = participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    if (t == nullptr) throw std::runtime_error(std::string("cannot create topic ") + name);
    return t;
  }
  template <class PubSub> dds::DataReader* reader(const char* name, Qos kind) {
    dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
    applyQos(q, q.type_consistency().representation, kind);
    dds::DataReader* r = subscriber_->create_datareader(topic<PubSub>(name), q);
    if (r == nullptr) throw std::runtime_error(std::string("cannot create a reader on ") + name);
    return r;
  }
  template <class PubSub> dds::DataWriter* writer(const char* name, Qos kind) {
    dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
    applyQos(q, q.representation(), kind);
    dds::DataWriter* w = publisher_->create_datawriter(topic<PubSub>(name), q);
    if (w == nullptr) throw std::runtime_error(std::string("cannot create a writer on ") + name);
    return w;
  }

 private:
  void destroy() {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
};

/// Takes the next valid sample (skipping lifecycle notifications).
template <class T> bool takeNext(dds::DataReader* r, T& sample) {
  dds::SampleInfo info;
  while (r->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    if (info.valid_data) return true;
  }
  return false;
}

constexpr std::uint8_t kRoleController = 3;  // services::Role::kController
enum NodeState : std::uint8_t { kStarting = 0, kReady = 1, kRunning = 2, kDone = 3, kFailed = 4 };

int run(const Options& o) {
  Participant p(o.domain);
  dds::DataReader* config_reader = p.reader<idl::RunConfigPubSubType>("rovercosim/run_config", Qos::kConfiguration);
  dds::DataReader* control_reader = p.reader<idl::RunControlPubSubType>("rovercosim/run_control", Qos::kConfiguration);
  dds::DataReader* result_reader = p.reader<idl::RunResultPubSubType>("rovercosim/run_result", Qos::kConfiguration);
  dds::DataReader* sensor_reader = p.reader<idl::SensorReadingsPubSubType>("rovercosim/sensor_readings", Qos::kStepData);
  dds::DataWriter* command_writer = p.writer<idl::ActuatorCommandsPubSubType>("rovercosim/actuator_commands", Qos::kStepData);
  dds::DataWriter* status_writer = p.writer<idl::NodeStatusPubSubType>("rovercosim/node_status", Qos::kStatus);

  ec::RunTracker tracker;
  tracker.run_id = o.run_id;
  tracker.fixed = o.run_id != 0;
  ec::LawState law_state;
  idl::RunConfig config;
  idl::RunControl control;
  idl::RunResult result;
  idl::SensorReadings sensors;
  idl::ActuatorCommands command;
  idl::NodeStatus status;
  status.role(kRoleController);
  status.node_name("external_controller");
  status.vendor("fastdds");
  std::uint64_t commands_sent = 0, readings_used = 0, sequence = 0;

  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.rate_hz));
  const auto t0 = Clock::now();
  auto last_reading = t0, last_status = t0 - std::chrono::seconds(1);
  for (std::uint64_t tick = 0; tracker.stop == ec::StopReason::kRunning; ++tick) {
    const auto now = Clock::now();
    while (takeNext(config_reader, config)) {
      tracker.onRunConfig(config.run_id());
    }
    while (takeNext(control_reader, control)) tracker.onRunControl(control.run_id(), control.command());
    while (takeNext(result_reader, result)) tracker.onRunResult(result.run_id());

    // Free-running: use only the newest reading of this run that arrived since the last tick.
    bool fresh = false;
    ec::LawInput in;
    while (takeNext(sensor_reader, sensors)) {
      if (!tracker.acceptReading(sensors.run_id(), sensors.step())) continue;
      fresh = true;
      in.time_s = sensors.time_s();
      in.leg_normal_N = sensors.leg_normal_N();
    }
    if (fresh) {
      last_reading = now;
      ++readings_used;
      const ec::LawOutput out = ec::lawStep(o.law, law_state, in);
      command.run_id(tracker.run_id);
      command.step(tracker.newest_step);  // echo: the step of the reading this command answers
      command.wheel_speed_rad_s(out.wheel_speed_rad_s);
      command.bogie_torque_Nm(out.bogie_torque_Nm);
      command.payload_position_m(0.0);
      command_writer->write(&command);
      ++commands_sent;
    }
    if (now - last_status >= std::chrono::milliseconds(100)) {  // heartbeat
      last_status = now;
      status.run_id(tracker.run_id);
      status.state(tracker.saw_readings ? kRunning : (tracker.run_id != 0 ? kReady : kStarting));
      status.step(tracker.newest_step);
      status.sequence(sequence++);
      status_writer->write(&status);
    }
    const std::chrono::duration<double> since_reading = now - last_reading, since_start = now - t0;
    tracker.checkTimeouts(since_reading.count(), since_start.count(), o.idle_timeout_s, o.timeout_s);
    std::this_thread::sleep_until(t0 + (tick + 1) * period);
  }
  status.state(tracker.stop == ec::StopReason::kStopCommand || tracker.stop == ec::StopReason::kRunFinished ? kDone
                                                                                                           : kFailed);
  status.message(ec::describe(tracker.stop));
  status.sequence(sequence++);
  status_writer->write(&status);
  if (!o.quiet) {
    std::cerr << "external_controller: run " << tracker.run_id << ": " << ec::describe(tracker.stop) << "; "
              << readings_used << " readings used, " << commands_sent << " commands sent, last step "
              << tracker.newest_step << ", torque " << law_state.torque_Nm << " N m\n";
  }
  return ec::exitCode(tracker.stop);
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse(argc, argv);
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::cerr << "rovercosim_external_controller: " << e.what() << '\n';
    return 4;
  }
}
