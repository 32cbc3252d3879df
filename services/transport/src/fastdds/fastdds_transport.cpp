#include "rovercosim/transport/fastdds_transport.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "datagram_loss.hpp"
#include "fastdds_convert.hpp"

namespace rovercosim::transport {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

/// Longest a reliable write may block on flow control before it is reported as an error.
const eprosima::fastrtps::Duration_t kMaxBlocking{10, 0};
/// How long a writer waits for its readers' acknowledgements before it is deleted.
const eprosima::fastrtps::Duration_t kDeleteAckWait{0, 300'000'000};
/// History bound of keep-all readers (samples): what a node has received and not taken yet.
constexpr int32_t kKeepAllMaxSamples = 100000;

// Fast DDS 2.9 keeps the data representation of readers inside TypeConsistencyQos.
dds::DataRepresentationQosPolicy& representationOf(dds::DataWriterQos& qos) { return qos.representation(); }
dds::DataRepresentationQosPolicy& representationOf(dds::DataReaderQos& qos) {
  return qos.type_consistency().representation;
}

/// Writer heartbeat period while samples are unacknowledged (Fast DDS default 3 s).
const eprosima::fastrtps::Duration_t kHeartbeatPeriod{0, 10'000'000};
/// Delay before a writer repairs on a NACK / a reader answers a heartbeat (default 5 ms each).
const eprosima::fastrtps::Duration_t kRepairDelay{0, 1'000'000};
/// How long after sending a sample to a reader its NACKs for it are ignored, on step-data
/// writers (others: none, Fast DDS's default).
const eprosima::fastrtps::Duration_t kStepNackSuppression{0, 25'000'000};

// Repair timing. A Fast DDS reader asks for a lost sample only when a heartbeat announces it, and
// the run is lock-step (the next sample comes only after the answer): with the default 3 s
// period one lost datagram stalled the run for seconds and a lost status sample read as a silent
// node (heartbeat timeout 1 s), so 5 % packet loss aborted every run. 10 ms bounds the stall per
// loss like Cyclone DDS's adaptive heartbeats do; periodic heartbeats are sent only while
// something is unacknowledged, so a clean network sees few of them.
//
// No heartbeat piggybacked on data: a reader that cannot store what it gets (an outside
// reader with a full history) answers every heartbeat with a request for up to 256 samples,
// and with heartbeats on every write that made each step cost hundreds of resends: a 4 s
// real-time run took 8-9 s beside one such reader (docs/distributed.md, "Outside readers").
// Lock-step repair does not need them: the next sample comes only after the answer, so the
// periodic heartbeat is what finds a loss anyway.
//
// NACK suppression on the step writers, 25 ms: a reader that cannot store what it gets (an
// outside reader whose keep-all history is full) asks again for up to 256 samples at every
// heartbeat; without suppression the writer resent them every 10 ms, and beside two CPU hogs
// such a reader cost a 4 s real-time run 1.07-1.25 x (the three writers +1.7 s of CPU, the
// reader 1.3 s). With 25 ms it is asked at most once per 25-35 ms: 1.00-1.07 x, over 1.10 x
// about once in 20 runs. 50 ms did not do better side by side (4 + 4 runs beside two hogs,
// 2026-12-25) and doubled a lossy repair, which waits out the suppression: 5 % random DATA +
// ACKNACK loss over loopback beside two hogs, a 1.5 s run 9-10 s at 25 ms, 15-19 s at 50 ms,
// 3.5-3.9 s with none. The larger part of such a reader's cost was the writer's record of
// it, which holds every change of the history and is shifted at every write: hence the short
// step history (messages::kStepHistoryDepth, 256). What is left is mostly the 10 ms heartbeat,
// which never stops while a reader does not acknowledge (docs/NOTES.md, issue 28). Status and
// configuration readers keep few samples and never refuse one, so their writers repair at
// once. ROVERCOSIM_FASTDDS_NACK_SUPPRESSION_MS=0 gives the fast repair back, for a lossy
// network without such readers.
//
// (Fast DDS 2.9 cannot tell a reader that lost a sample from one that refused it, and has no
// per-reader resend limit; the flow controllers apply to asynchronous writers only.)

/// An environment variable holding an integer in [min, max]: none when unset or empty; anything
/// else throws std::invalid_argument naming the variable and the range.
std::optional<int> intFromEnvironment(const char* name, int min, int max, const char* unit) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return std::nullopt;
  const std::string text(value);
  const bool digits = text.size() <= 9 && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  const int parsed = digits ? std::stoi(text) : -1;
  if (parsed < min || parsed > max) {
    throw std::invalid_argument(std::string(name) + " = \"" + text + "\", allowed: integer " + std::to_string(min) +
                                ".." + std::to_string(max) +
                                " (" + unit + ")");
  }
  return parsed;
}

/// A duration of whole milliseconds.
eprosima::fastrtps::Duration_t milliseconds(int ms) {
  return eprosima::fastrtps::Duration_t(ms / 1000, static_cast<uint32_t>(ms % 1000) * 1'000'000u);
}
/// kStepNackSuppression, or ROVERCOSIM_FASTDDS_NACK_SUPPRESSION_MS (0..1000).
eprosima::fastrtps::Duration_t stepNackSuppression() {
  const std::optional<int> ms = intFromEnvironment("ROVERCOSIM_FASTDDS_NACK_SUPPRESSION_MS", 0, 1000, "ms");
  return ms ? milliseconds(*ms) : kStepNackSuppression;
}
/// kHeartbeatPeriod, or ROVERCOSIM_FASTDDS_HEARTBEAT_MS (1..10000; for diagnosis).
eprosima::fastrtps::Duration_t heartbeatPeriod() {
  const std::optional<int> ms = intFromEnvironment("ROVERCOSIM_FASTDDS_HEARTBEAT_MS", 1, 10000, "ms");
  return ms ? milliseconds(*ms) : kHeartbeatPeriod;
}
void applyRepairTimes(dds::DataWriterQos& qos) {
  qos.reliable_writer_qos().times.heartbeatPeriod = heartbeatPeriod();
  qos.reliable_writer_qos().times.nackResponseDelay = kRepairDelay;
  qos.reliable_writer_qos().times.nackSupressionDuration = eprosima::fastrtps::Duration_t(0, 0);
  qos.reliable_writer_qos().disable_heartbeat_piggyback = true;
}
void applyRepairTimes(dds::DataReaderQos& qos) { qos.reliable_reader_qos().times.heartbeatResponseDelay = kRepairDelay; }

// --- QoS: the one place where QosClass maps to Fast DDS policies (see qosDescription()).
template <class Qos> void applyQos(Qos& qos, QosClass qos_class) {
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.reliability().max_blocking_time = kMaxBlocking;
  applyRepairTimes(qos);
  // XCDR1 for @final types on both vendors: Cyclone DDS is configured alike (interop).
  auto& representation = representationOf(qos);
  representation.m_value.clear();
  representation.m_value.push_back(dds::XCDR_DATA_REPRESENTATION);
  // Data sharing would size a shared segment for the whole keep-all history; the SHM and UDP
  // transports are enough.
  qos.data_sharing().off();
  switch (qos_class) {
    case QosClass::kConfiguration:
      qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 1;
      break;
    case QosClass::kStepData:
      qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      qos.resource_limits().max_instances = 1;
      qos.resource_limits().allocated_samples = 256;
      if constexpr (std::is_same_v<Qos, dds::DataWriterQos>) {
        // Keep-last: a write never waits for a reader that does not acknowledge (an outside
        // reader, stopped or slow, loses its oldest samples instead; messages::kStepHistoryDepth).
        qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
        qos.history().depth = messages::kStepHistoryDepth;
        qos.resource_limits().max_samples = messages::kStepHistoryDepth;
        qos.resource_limits().max_samples_per_instance = messages::kStepHistoryDepth;
        qos.reliable_writer_qos().times.nackSupressionDuration = stepNackSuppression();
      } else {
        qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
        qos.resource_limits().max_samples = kKeepAllMaxSamples;
        qos.resource_limits().max_samples_per_instance = kKeepAllMaxSamples;
      }
      break;
    case QosClass::kStatus:
      qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 32;
      break;
    case QosClass::kObserver:  // a write never waits for a reader: no acknowledgements at all
      qos.reliability().kind = dds::BEST_EFFORT_RELIABILITY_QOS;
      qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 1;
      break;
  }
}

// --- Opt-in loss injection for tests (Fast DDS test_UDPv4Transport). Every variable unset:
// no effect at all. Any of them set: the participant's only transport is test_UDPv4Transport,
// and each datagram it sends is dropped with the probability of the kinds of RTPS submessage
// it carries (datagramLossPercent: once per datagram, as a network loses packets; reliable QoS
// has to repair them; the result must not change).
//
// At random, not with Fast DDS's own percentages: those drop exactly every (100 / p)-th
// message of the kind (an accumulator, test_UDPv4Transport::should_be_dropped), and a periodic
// pattern can lock in phase with the periodic traffic of a run waiting for a repair
// (heartbeats, status, the resend itself), so the one resend a reader waits for is the dropped
// message every time and the run never ends. Seen: the logger waiting for one sample for ever
// in 8 of 8 lossy runs with 100 ms writer heartbeats and in 5 of 21 with 25 ms NACK suppression
// beside two CPU hogs (5 % DATA + ACKNACK); with random loss at the same rate (nftables, or
// these filters) 0 of 15 (docs/NOTES.md).
using fastdds::LossInjection;

/// Draws "drop this datagram" with a given probability; one per lossy participant (the
/// transport calls its filter from its sending threads).
class RandomLoss {
 public:
  bool drop(uint8_t pct) {
    if (pct == 0) return false;
    const std::lock_guard<std::mutex> lock(mutex_);
    return std::uniform_int_distribution<int>(0, 99)(engine_) < pct;
  }
  /// A test_UDPv4Transport filter of whole datagrams: drops each with datagramLossPercent.
  /// (The transport calls it after its per-submessage filters, which are left to say no.)
  static eprosima::fastdds::rtps::test_UDPv4TransportDescriptor::filter filter(std::shared_ptr<RandomLoss> loss,
                                                                               const LossInjection& pcts) {
    return [loss = std::move(loss), pcts](eprosima::fastrtps::rtps::CDRMessage_t& message) {
      return loss->drop(fastdds::datagramLossPercent(message.buffer, message.length, pcts));
    };
  }

 private:
  std::mutex mutex_;
  std::mt19937_64 engine_{std::random_device{}()};
};

/// Reads a percentage (0..100) from environment variable `name` into pct; false when unset.
bool percentFromEnvironment(const char* name, uint8_t& pct) {
  const std::optional<int> parsed = intFromEnvironment(name, 0, 100, "%");
  if (parsed) pct = static_cast<uint8_t>(*parsed);
  return parsed.has_value();
}

/// Loss injection settings from ROVERCOSIM_FASTDDS_TEST_DROP_{DATA,DATAFRAG,HEARTBEAT,ACKNACK,GAP,ALL}_PCT.
LossInjection lossInjectionFromEnvironment() {
  LossInjection loss;
  // Non-short-circuit: every variable is validated.
  loss.enabled |= percentFromEnvironment("ROVERCOSIM_FASTDDS_TEST_DROP_DATA_PCT", loss.data_pct);
  loss.enabled |= percentFromEnvironment("ROVERCOSIM_FASTDDS_TEST_DROP_DATAFRAG_PCT", loss.data_frag_pct);
  loss.enabled |= percentFromEnvironment("ROVERCOSIM_FASTDDS_TEST_DROP_HEARTBEAT_PCT", loss.heartbeat_pct);
  loss.enabled |= percentFromEnvironment("ROVERCOSIM_FASTDDS_TEST_DROP_ACKNACK_PCT", loss.acknack_pct);
  loss.enabled |= percentFromEnvironment("ROVERCOSIM_FASTDDS_TEST_DROP_GAP_PCT", loss.gap_pct);
  loss.enabled |= percentFromEnvironment("ROVERCOSIM_FASTDDS_TEST_DROP_ALL_PCT", loss.all_pct);
  return loss;
}

/// Replaces the participant's transports by one lossy UDPv4 transport (no SHM: it would bypass
/// the loss). Keeps the loopback-only restriction when that mode is on.
void applyLossInjection(const LossInjection& loss, bool loopback_only, dds::DomainParticipantQos& qos) {
  auto lossy = std::make_shared<eprosima::fastdds::rtps::test_UDPv4TransportDescriptor>();
  // The descriptor's own percentages stay 0 (periodic, see above); random filters instead.
  lossy->messages_filter_ = RandomLoss::filter(std::make_shared<RandomLoss>(), loss);
  if (loopback_only) lossy->interfaceWhiteList.emplace_back("127.0.0.1");
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.clear();
  qos.transport().user_transports.push_back(lossy);
}

/// Without shared memory (DdsOptions::fastdds_shared_memory false, the default): removes the
/// SHM transport from what a profile configured, and replaces the vendor's built-in transports
/// (UDPv4 + SHM) by UDPv4 alone. Why: a Fast DDS 2.9 process stopped or killed while it holds
/// the mutex of a shared-memory port (its own, which its receive thread takes for every
/// message, or a peer's, while it pushes) blocks every push to that port for the 1 s interprocess
/// lock timeout, more than once, and each push holds the sender participant's one send mutex, so
/// every writer of every peer stalls with it, heartbeats included (docs/distributed.md, "Shared
/// memory"). UDP has no lock a peer can hold.
void dropSharedMemory(dds::DomainParticipantQos& qos) {
  auto& transports = qos.transport().user_transports;
  const auto is_shm = [](const std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface>& t) {
    return std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(t) != nullptr;
  };
  const bool had_shm = std::any_of(transports.begin(), transports.end(), is_shm);
  transports.erase(std::remove_if(transports.begin(), transports.end(), is_shm), transports.end());
  if (qos.transport().use_builtin_transports || (had_shm && transports.empty())) {
    qos.transport().use_builtin_transports = false;
    transports.push_back(std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  }
}

dds::DomainParticipantQos participantQos(const DdsOptions& options) {
  // The factory's default includes an XML profile (FASTRTPS_DEFAULT_PROFILES_FILE), e.g. a
  // discovery-server setup for multi-host runs.
  dds::DomainParticipantQos qos;
  auto* factory = dds::DomainParticipantFactory::get_instance();
  // Fast DDS 2.9 reads the XML profiles lazily, in the first create_participant(): without this
  // the first participant of a process got the built-in default (SIMPLE discovery, UDP + SHM)
  // and the profile file was silently ignored. Loopback runs keep the built-in default.
  if (!options.loopback_only) factory->load_profiles();
  factory->get_default_participant_qos(qos);
  // The name says which node it is, to people and tools (discovery reports, Fast DDS Monitor).
  qos.name(options.endpoint_tag.empty() ? "rovercosim" : "rovercosim/" + options.endpoint_tag);
  if (options.loopback_only) {
    // UDP on 127.0.0.1 (Cyclone DDS peers only speak UDP), and shared memory between Fast DDS
    // processes only when asked for.
    qos.transport().use_builtin_transports = false;
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    if (options.fastdds_shared_memory) {
      qos.transport().user_transports.push_back(
          std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
    }
    qos.transport().user_transports.push_back(udp);
  } else if (!options.fastdds_shared_memory) {
    dropSharedMemory(qos);
  }
  if (const LossInjection loss = lossInjectionFromEnvironment(); loss.enabled) {
    applyLossInjection(loss, options.loopback_only, qos);
  }
  return qos;
}

eprosima::fastrtps::Duration_t toDuration(std::chrono::nanoseconds timeout) {
  using namespace std::chrono;
  if (timeout <= nanoseconds::zero()) return {0, 0};
  const auto secs = duration_cast<seconds>(timeout);
  if (secs.count() >= std::numeric_limits<int32_t>::max()) return eprosima::fastrtps::c_TimeInfinite;
  return {static_cast<int32_t>(secs.count()), static_cast<uint32_t>((timeout - secs).count())};
}

}  // namespace

namespace {

using eprosima::fastrtps::rtps::GUID_t;

/// What one participant's discovery reports: the tags of endpoints by GUID (this participant's
/// own, set when made, and the remote ones, from their USER_DATA), and the participants it
/// discovered and, under DDS Security, authenticated. Fast DDS 2.9 has no
/// get_matched_subscription_data (RETCODE_UNSUPPORTED), so the writers and readers keep their
/// matched GUIDs themselves and look the tags up here.
class EndpointTags final : public dds::DomainParticipantListener {
 public:
  /// "discovered N participants[, authenticated M]", for a node that waits for its peers.
  std::string participants(bool secure) const {
    const std::lock_guard lock(mutex_);
    std::string text = "discovered " + std::to_string(discovered_.size()) + " participant(s)";
    if (secure) {
      text += ", authenticated " + std::to_string(authorized_.size());
      std::string pending;
      for (const auto& [guid, name] : discovered_) {
        if (authorized_.count(guid) == 0) pending += (pending.empty() ? "" : ", ") + name;
      }
      if (!pending.empty()) text += " (not yet: " + pending + ")";
      if (refused_ > 0) text += ", refused " + std::to_string(refused_);
    }
    return text;
  }

  /// The longest a participant discovered has waited for authentication (s; 0 if none waits).
  double longestUnauthenticatedS() const {
    const std::lock_guard lock(mutex_);
    double longest = 0.0;
    const auto now = std::chrono::steady_clock::now();
    for (const auto& [guid, when] : discovered_at_) {
      if (authorized_.count(guid) == 0) longest = std::max(longest, std::chrono::duration<double>(now - when).count());
    }
    return longest;
  }

  void on_participant_discovery(dds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    const std::lock_guard lock(mutex_);
    if (info.status == Info::DISCOVERED_PARTICIPANT) {
      discovered_[info.info.m_guid] = info.info.m_participantName.to_string();
      discovered_at_[info.info.m_guid] = std::chrono::steady_clock::now();
    }
    if (info.status == Info::REMOVED_PARTICIPANT || info.status == Info::DROPPED_PARTICIPANT) {
      discovered_.erase(info.info.m_guid);
      discovered_at_.erase(info.info.m_guid);
      authorized_.erase(info.info.m_guid);
    }
  }
  void onParticipantAuthentication(dds::DomainParticipant*,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    const std::lock_guard lock(mutex_);
    if (info.status == eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) {
      authorized_.insert(info.guid);
    } else {
      ++refused_;
    }
  }

  void set(const GUID_t& guid, std::string tag) {
    const std::lock_guard lock(mutex_);
    tags_[guid] = std::move(tag);
  }
  /// The tag of each GUID ("" for one without a tag, or not discovered yet).
  std::vector<std::string> of(const std::set<GUID_t>& guids) const {
    const std::lock_guard lock(mutex_);
    std::vector<std::string> out;
    for (const GUID_t& g : guids) {
      const auto it = tags_.find(g);
      out.push_back(it == tags_.end() ? std::string() : it->second);
    }
    return out;
  }

  void on_subscriber_discovery(dds::DomainParticipant*, eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    note(info.info.guid(), info.info.m_qos.m_userData.data_vec(),
         info.status == eprosima::fastrtps::rtps::ReaderDiscoveryInfo::REMOVED_READER);
  }
  void on_publisher_discovery(dds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    note(info.info.guid(), info.info.m_qos.m_userData.data_vec(),
         info.status == eprosima::fastrtps::rtps::WriterDiscoveryInfo::REMOVED_WRITER);
  }

 private:
  void note(const GUID_t& guid, const std::vector<eprosima::fastrtps::rtps::octet>& user_data, bool removed) {
    const std::lock_guard lock(mutex_);
    if (removed) tags_.erase(guid);
    else tags_[guid] = tagOfUserData(user_data.data(), user_data.size());
  }

  mutable std::mutex mutex_;
  std::map<GUID_t, std::string> tags_;
  std::map<GUID_t, std::string> discovered_;  ///< by participant name
  std::map<GUID_t, std::chrono::steady_clock::time_point> discovered_at_;
  std::set<GUID_t> authorized_;
  std::size_t refused_ = 0;
};

/// The GUIDs matched with one writer or reader, from its matched-status callbacks (the only
/// consumer of the status, so each callback carries its own change of +1 or -1).
class MatchedGuids final : public dds::DataWriterListener, public dds::DataReaderListener {
 public:
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& s) override {
    change(s.last_subscription_handle, s.current_count_change);
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& s) override {
    change(s.last_publication_handle, s.current_count_change);
  }
  std::set<GUID_t> get() const {
    const std::lock_guard lock(mutex_);
    return guids_;
  }

 private:
  void change(const eprosima::fastrtps::rtps::InstanceHandle_t& handle, int32_t delta) {
    GUID_t guid;
    eprosima::fastrtps::rtps::iHandle2GUID(guid, handle);
    const std::lock_guard lock(mutex_);
    if (delta > 0) guids_.insert(guid);
    else if (delta < 0) guids_.erase(guid);
  }

  mutable std::mutex mutex_;
  std::set<GUID_t> guids_;
};

}  // namespace

struct FastDdsTransport::Impl {
  int domain_id = 0;
  EndpointTags tags;  // declared before the participant: outlives it
  dds::DomainParticipant* participant = nullptr;
  dds::Publisher* publisher = nullptr;
  dds::Subscriber* subscriber = nullptr;
  std::mutex mutex;  // guards topic creation
  std::map<std::string, dds::Topic*, std::less<>> topics;
  bool best_effort_status_readers = false;  ///< DdsOptions::best_effort_status_readers
  int step_reader_max_samples = 0;          ///< DdsOptions::step_reader_max_samples
  std::string endpoint_tag;                 ///< DdsOptions::endpoint_tag
  std::vector<eprosima::fastrtps::rtps::octet> user_data;  ///< its USER_DATA
  bool secure = false;  ///< DDS Security (an authentication plugin in the profile's properties)

  Impl(int domain, const DdsOptions& options)
      : domain_id(domain),
        best_effort_status_readers(options.best_effort_status_readers),
        step_reader_max_samples(options.step_reader_max_samples),
        endpoint_tag(options.endpoint_tag) {
    const auto bytes = userDataOfTag(options.endpoint_tag);
    user_data.assign(bytes.begin(), bytes.end());
    auto* factory = dds::DomainParticipantFactory::get_instance();
    const dds::DomainParticipantQos qos = participantQos(options);
    for (const auto& property : qos.properties().properties()) secure = secure || property.name() == "dds.sec.auth.plugin";
    // The listener only hears discovery (endpoint tags, participants): no status goes to it.
    participant = factory->create_participant(domain_id, qos, &tags, dds::StatusMask::none());
    if (participant == nullptr) {
      throw std::runtime_error("Fast DDS: cannot create a participant on domain " + std::to_string(domain_id));
    }
    publisher = participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    subscriber = participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (publisher == nullptr || subscriber == nullptr) {
      destroy();
      throw std::runtime_error("Fast DDS: cannot create publisher/subscriber on domain " + std::to_string(domain_id));
    }
  }
  ~Impl() { destroy(); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void destroy() {
    if (participant == nullptr) return;
    participant->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant);
    participant = nullptr;
  }

  /// Topic of T, registering its type on first use.
  template <class T> dds::Topic* topic() {
    const std::lock_guard lock(mutex);
    const std::string_view name = TopicTraits<T>::name;
    if (auto it = topics.find(name); it != topics.end()) return it->second;
    dds::TypeSupport type(new typename fastdds::IdlOf<T>::PubSubType());
    if (type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("Fast DDS: cannot register type " + type.get_type_name());
    }
    dds::Topic* created = participant->create_topic(std::string(name), type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    if (created == nullptr) throw std::runtime_error("Fast DDS: cannot create topic " + std::string(name));
    topics.emplace(std::string(name), created);
    return created;
  }
};

namespace {

template <class T> class FastDdsWriter final : public Writer<T> {
 public:
  explicit FastDdsWriter(std::shared_ptr<FastDdsTransport::Impl> impl) : impl_(std::move(impl)) {
    dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
    applyQos(qos, TopicTraits<T>::qos);
    if (!impl_->user_data.empty()) qos.user_data().data_vec(impl_->user_data);
    writer_ = impl_->publisher->create_datawriter(impl_->template topic<T>(), qos, &matched_,
                                                  dds::StatusMask::publication_matched());
    if (writer_ == nullptr) {
      throw std::runtime_error("Fast DDS: cannot create writer on " + std::string(TopicTraits<T>::name));
    }
    impl_->tags.set(writer_->guid(), impl_->endpoint_tag);
  }
  ~FastDdsWriter() override {
    // Fast DDS 2.9 deletes a writer change by change (RTPSWriter::deinit), taking the writer's
    // lock for each, while its periodic heartbeat, active as long as a reader has not
    // acknowledged everything, walks the whole history under that lock: with a full keep-last
    // history that took minutes (1 in 10 runs hung at exit until the launcher's 60 s). Waiting
    // briefly for the acknowledgements stops the heartbeat when the readers are there; when one
    // never answers (a peer that left and is not yet removed: the privilege test's injector,
    // stacks in docs/NOTES.md), clearing the history first, in one pass under one lock, leaves
    // the deletion nothing to release and the heartbeat nothing to announce.
    writer_->wait_for_acknowledgments(kDeleteAckWait);
    writer_->clear_history(nullptr);
    impl_->publisher->delete_datawriter(writer_);
  }
  FastDdsWriter(const FastDdsWriter&) = delete;
  FastDdsWriter& operator=(const FastDdsWriter&) = delete;

  void write(const T& sample) override {
    const std::lock_guard lock(mutex_);
    fastdds::toIdl(sample, scratch_);
    if (!writer_->write(&scratch_)) {
      throw std::runtime_error("Fast DDS: write on " + std::string(TopicTraits<T>::name) +
                               " failed (flow control blocked longer than 10 s?)");
    }
  }

  // From the listener, the one consumer of the matched status (get_publication_matched_status
  // would reset the change the listener reads).
  std::size_t matchedReaders() const override { return matched_.get().size(); }
  std::vector<std::string> matchedReaderTags() const override { return impl_->tags.of(matched_.get()); }

 private:
  std::shared_ptr<FastDdsTransport::Impl> impl_;
  MatchedGuids matched_;  // outlives writer_ (deleted in the destructor's body)
  dds::DataWriter* writer_ = nullptr;
  std::mutex mutex_;  // guards scratch_
  typename fastdds::IdlOf<T>::Sample scratch_;
};

template <class T> class FastDdsReader final : public Reader<T> {
 public:
  explicit FastDdsReader(std::shared_ptr<FastDdsTransport::Impl> impl) : impl_(std::move(impl)) {
    dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
    applyQos(qos, TopicTraits<T>::qos);
    if (impl_->best_effort_status_readers && TopicTraits<T>::qos == QosClass::kStatus) {
      qos.reliability().kind = dds::BEST_EFFORT_RELIABILITY_QOS;
    }
    if (impl_->step_reader_max_samples > 0 && TopicTraits<T>::qos == QosClass::kStepData) {
      qos.resource_limits().max_samples = impl_->step_reader_max_samples;
      qos.resource_limits().max_samples_per_instance = impl_->step_reader_max_samples;
      qos.resource_limits().allocated_samples = impl_->step_reader_max_samples;
    }
    if (!impl_->user_data.empty()) qos.user_data().data_vec(impl_->user_data);
    reader_ = impl_->subscriber->create_datareader(impl_->template topic<T>(), qos, &matched_,
                                                  dds::StatusMask::subscription_matched());
    if (reader_ == nullptr) {
      throw std::runtime_error("Fast DDS: cannot create reader on " + std::string(TopicTraits<T>::name));
    }
    impl_->tags.set(reader_->guid(), impl_->endpoint_tag);
  }
  ~FastDdsReader() override { impl_->subscriber->delete_datareader(reader_); }
  FastDdsReader(const FastDdsReader&) = delete;
  FastDdsReader& operator=(const FastDdsReader&) = delete;

  bool take(T& sample) override {
    const std::lock_guard lock(mutex_);
    dds::SampleInfo info;
    // Skip lifecycle notifications (valid_data == false) until a data sample or none.
    while (reader_->take_next_sample(&scratch_, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        fastdds::fromIdl(scratch_, sample);
        return true;
      }
    }
    return false;
  }

  bool waitForData(std::chrono::nanoseconds timeout) override {
    if (reader_->get_unread_count() > 0) return true;
    if (timeout <= std::chrono::nanoseconds::zero()) return false;
    // Blocks on the reader history's condition variable (no polling).
    return reader_->wait_for_unread_message(toDuration(timeout));
  }

  std::size_t matchedWriters() const override { return matched_.get().size(); }
  std::vector<std::string> matchedWriterTags() const override { return impl_->tags.of(matched_.get()); }

 private:
  std::shared_ptr<FastDdsTransport::Impl> impl_;
  MatchedGuids matched_;  // outlives reader_ (deleted in the destructor's body)
  dds::DataReader* reader_ = nullptr;
  std::mutex mutex_;  // guards scratch_
  typename fastdds::IdlOf<T>::Sample scratch_;
};

}  // namespace

FastDdsTransport::FastDdsTransport(int domain_id, DdsOptions options) {
  validateDomainId(domain_id);
  impl_ = std::make_shared<Impl>(domain_id, options);
}

FastDdsTransport::~FastDdsTransport() = default;

int FastDdsTransport::domainId() const { return impl_->domain_id; }

std::string FastDdsTransport::discoveryReport() const { return impl_->tags.participants(impl_->secure); }

bool FastDdsTransport::secure() const { return impl_->secure; }

double FastDdsTransport::unauthenticatedForS() const {
  return impl_->secure ? impl_->tags.longestUnauthenticatedS() : 0.0;
}

#define ROVERCOSIM_FASTDDS_FACTORY(Type)                                                                    \
  std::unique_ptr<Writer<messages::Type>> FastDdsTransport::createWriter(const messages::Type*) { \
    return std::make_unique<FastDdsWriter<messages::Type>>(impl_);                                         \
  }                                                                                                        \
  std::unique_ptr<Reader<messages::Type>> FastDdsTransport::createReader(const messages::Type*) { \
    return std::make_unique<FastDdsReader<messages::Type>>(impl_);                                         \
  }
ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_FASTDDS_FACTORY)
#undef ROVERCOSIM_FASTDDS_FACTORY

}  // namespace rovercosim::transport
