// What the example programs share: a Fast DDS participant with the co-simulation's QoS, on the
// topics generated from rovercosim.idl (printed by the build from the field lists of messages/).
// Like the examples themselves, it uses nothing of the project but those generated types: a real
// rover controller or test rig is written this way.
#pragma once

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

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace rovercosim::examples {

namespace dds = eprosima::fastdds::dds;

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
      if constexpr (std::is_same_v<Q, dds::DataWriterQos>) {
        // Keep-last, as the nodes' writers: a reader that does not acknowledge (a stopped
        // monitoring tool) loses its oldest samples instead of holding this writer.
        q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
        q.history().depth = 2048;
        q.resource_limits().max_samples = 2048;
        q.resource_limits().max_samples_per_instance = 2048;
      } else {
        q.history().kind = dds::KEEP_ALL_HISTORY_QOS;
      }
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
dds::DomainParticipantQos participantQos(const std::string& name) {
  dds::DomainParticipantQos q;
  dds::DomainParticipantFactory::get_instance()->get_default_participant_qos(q);
  q.name(name.c_str());
  const char* loop = std::getenv("ROVERCOSIM_DDS_LOOPBACK");
  if (loop == nullptr || std::string(loop) != "0") {
    q.transport().use_builtin_transports = false;
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    // Shared memory only when asked for, as the nodes (a stopped peer can stall it).
    const char* shm = std::getenv("ROVERCOSIM_FASTDDS_SHM");
    if (shm != nullptr && std::string(shm) == "1") {
      q.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
    }
    q.transport().user_transports.push_back(udp);
  }
  return q;
}

/// RAII owner of the participant and everything it contains.
class Participant {
 public:
  Participant(int domain, const std::string& name) {
    participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(domain, participantQos(name));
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

/// Readers on the other side of a writer, writers on the other side of a reader (matched now).
inline std::int32_t matchedReaders(dds::DataWriter* w) {
  dds::PublicationMatchedStatus s;
  w->get_publication_matched_status(s);
  return s.current_count;
}
inline std::int32_t matchedWriters(dds::DataReader* r) {
  dds::SubscriptionMatchedStatus s;
  r->get_subscription_matched_status(s);
  return s.current_count;
}

/// main()'s body: `run` under a guard that reports a DDS set-up failure as "PROGRAM: what",
/// exit status 4.
template <class Run> int guardedMain(const char* program, Run&& run) {
  try {
    return run();
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << '\n';
    return 4;
  }
}

/// NodeStatus.state values (messages::NodeState on the wire, an octet).
enum NodeState : std::uint8_t { kStarting = 0, kReady = 1, kRunning = 2, kDone = 3, kFailed = 4 };

}  // namespace rovercosim::examples
