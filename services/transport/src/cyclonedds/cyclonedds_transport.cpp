#include "rovercosim/transport/cyclonedds_transport.hpp"

#include <dds/dds.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cyclonedds_convert.hpp"

namespace rovercosim::transport {


namespace {

/// Longest a reliable write may block on flow control before it is reported as an error.
constexpr dds_duration_t kMaxBlocking = DDS_SECS(10);
/// History bound of keep-all readers (samples), as on Fast DDS.
constexpr int32_t kKeepAllMaxSamples = 100000;

/// Repair timing for lock-step runs under packet loss (as docker/cyclonedds-udp.xml, which
/// gives the measurements): a run waits on every lost datagram, and Cyclone's defaults (a reader
/// waits NackDelay = 100 ms before asking for a sample a heartbeat announced missing) made 5 %
/// loss cost ~40 ms per step and 20 % abort on the coordinator's 1 s heartbeat timeout.
/// NackDelay 1 ms, writer heartbeats adaptive in [1 ms, 100 ms] from 10 ms (at most one per
/// 2 ms), unanswered NACKs re-sent after 50 ms.
constexpr const char* kRepairTiming =
    "<Internal><NackDelay>1ms</NackDelay>"
    "<HeartbeatInterval min=\"1ms\" minsched=\"2ms\" max=\"100ms\">10ms</HeartbeatInterval>"
    "<AutoReschedNackDelay>50ms</AutoReschedNackDelay></Internal>";

/// Loopback-only domain configuration. Linux's lo does multicast but does not set the flag,
/// hence multicast="true"; multicast is used for participant discovery only (which is also how
/// Fast DDS peers find us), data goes unicast. Plus the repair timing.
std::string loopbackConfig() {
  return std::string("<CycloneDDS><Domain Id=\"any\"><General>"
                     "<Interfaces><NetworkInterface address=\"127.0.0.1\" multicast=\"true\"/></Interfaces>"
                     "<AllowMulticast>spdp</AllowMulticast>"
                     "</General>") +
         kRepairTiming + "</Domain></CycloneDDS>";
}

/// Configuration of a non-loopback domain when the user gives no CYCLONEDDS_URI: Cyclone's
/// defaults (all interfaces, multicast discovery) plus the repair timing, so a multi-host run
/// does not depend on docker/cyclonedds-udp.xml for it.
std::string repairOnlyConfig() {
  return std::string("<CycloneDDS><Domain Id=\"any\">") + kRepairTiming + "</Domain></CycloneDDS>";
}

/// True when CYCLONEDDS_URI is set and not empty (Cyclone reads it only for domains it creates
/// implicitly, i.e. in dds_create_participant; an explicit configuration replaces it).
bool userConfigGiven() {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  return uri != nullptr && *uri != '\0';
}

/// Throws for a negative Cyclone return code, naming the operation.
dds_entity_t check(dds_entity_t result, const std::string& what) {
  if (result < 0) throw std::runtime_error("Cyclone DDS: " + what + " failed: " + dds_strretcode(result));
  return result;
}

/// Owns one Cyclone entity (deleting it deletes its children).
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity() { reset(); }
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t get() const { return handle_; }
  void reset() {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = 0;
  }

 private:
  dds_entity_t handle_ = 0;
};

/// Owns a dds_qos_t.
using Qos = std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)>;

// --- QoS: the one place where QosClass maps to Cyclone DDS policies (see qosDescription()).
enum class End { kWriter, kReader };

Qos makeQos(QosClass qos_class, End end) {
  Qos qos(dds_create_qos(), &dds_delete_qos);
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, kMaxBlocking);
  // XCDR1 for @final types, as Fast DDS 2.9 writes and expects (interop).
  dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos.get(), 1, &xcdr1);
  switch (qos_class) {
    case QosClass::kConfiguration:
      dds_qset_durability(qos.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 1);
      break;
    case QosClass::kStepData:
      dds_qset_durability(qos.get(), DDS_DURABILITY_VOLATILE);
      if (end == End::kWriter) {
        // Keep-last: a write never waits for a reader that does not acknowledge (an outside
        // reader, stopped or slow, loses its oldest samples instead; messages::kStepHistoryDepth).
        dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, messages::kStepHistoryDepth);
      } else {
        dds_qset_history(qos.get(), DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
        dds_qset_resource_limits(qos.get(), kKeepAllMaxSamples, DDS_LENGTH_UNLIMITED, kKeepAllMaxSamples);
      }
      break;
    case QosClass::kStatus:
      dds_qset_durability(qos.get(), DDS_DURABILITY_VOLATILE);
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 32);
      break;
    case QosClass::kObserver:  // a write never waits for a reader: no acknowledgements at all
      dds_qset_reliability(qos.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_durability(qos.get(), DDS_DURABILITY_VOLATILE);
      dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 1);
      break;
  }
  return qos;
}

/// Process-wide registry of the domains this backend creates with its own configuration
/// (loopback, or repair timing only): a Cyclone domain exists once per process and id, and
/// deleting it deletes every participant in it, so it is reference counted. The first
/// transport on an id decides the configuration; later ones join it.
class DomainRegistry {
 public:
  static DomainRegistry& instance() {
    // Never destroyed: a transport released during static destruction must still find it.
    static auto* registry = new DomainRegistry;
    return *registry;
  }
  /// Takes a reference on domain `domain_id`, creating it with `config` (Cyclone XML) if new.
  void acquire(int domain_id, const std::string& config) {
    const std::lock_guard lock(mutex_);
    auto& slot = domains_[domain_id];
    if (slot.refs++ > 0) return;
    const dds_entity_t domain = dds_create_domain(static_cast<dds_domainid_t>(domain_id), config.c_str());
    // PRECONDITION_NOT_MET: the domain already exists with another configuration (e.g. a
    // participant configured by CYCLONEDDS_URI in this process); join it as it is.
    if (domain < 0 && domain != DDS_RETCODE_PRECONDITION_NOT_MET) {
      --slot.refs;
      check(domain, "dds_create_domain(" + std::to_string(domain_id) + ")");
    }
    slot.domain = Entity(domain > 0 ? domain : 0);
  }
  void release(int domain_id) {
    const std::lock_guard lock(mutex_);
    auto it = domains_.find(domain_id);
    if (it != domains_.end() && --it->second.refs == 0) domains_.erase(it);
  }

 private:
  struct Slot {
    Entity domain;
    int refs = 0;
  };
  std::mutex mutex_;
  std::map<int, Slot> domains_;
};

}  // namespace

struct CycloneDdsTransport::Impl {
  int domain_id = 0;
  bool owns_domain_ref = false;
  Entity participant;
  std::mutex mutex;  // guards topics
  std::map<std::string, Entity, std::less<>> topics;
  bool best_effort_status_readers = false;  ///< DdsOptions::best_effort_status_readers
  int step_reader_max_samples = 0;          ///< DdsOptions::step_reader_max_samples
  std::vector<unsigned char> user_data;     ///< of every endpoint: DdsOptions::endpoint_tag

  Impl(int domain, const DdsOptions& options)
      : domain_id(domain),
        best_effort_status_readers(options.best_effort_status_readers),
        step_reader_max_samples(options.step_reader_max_samples),
        user_data(userDataOfTag(options.endpoint_tag)) {
    // A user's CYCLONEDDS_URI is applied as given (implicit domain in dds_create_participant).
    if (options.loopback_only || !userConfigGiven()) {
      DomainRegistry::instance().acquire(domain_id, options.loopback_only ? loopbackConfig() : repairOnlyConfig());
      owns_domain_ref = true;
    }
    try {
      participant = Entity(check(dds_create_participant(static_cast<dds_domainid_t>(domain_id), nullptr, nullptr),
                                 "dds_create_participant(" + std::to_string(domain_id) + ")"));
    } catch (...) {
      if (owns_domain_ref) DomainRegistry::instance().release(domain_id);
      throw;
    }
  }
  ~Impl() {
    topics.clear();
    participant.reset();
    if (owns_domain_ref) DomainRegistry::instance().release(domain_id);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  /// Topic of T, created on first use.
  template <class T> dds_entity_t topic() {
    const std::lock_guard lock(mutex);
    const std::string_view name = TopicTraits<T>::name;
    if (auto it = topics.find(name); it != topics.end()) return it->second.get();
    const std::string topic_name(name);
    Entity created(check(dds_create_topic(participant.get(), cyclonedds::IdlOf<T>::descriptor(), topic_name.c_str(),
                                          nullptr, nullptr),
                         "dds_create_topic(" + topic_name + ")"));
    const dds_entity_t handle = created.get();
    topics.emplace(topic_name, std::move(created));
    return handle;
  }

  /// Sets this participant's endpoint tag on an endpoint's QoS.
  void tag(dds_qos_t* qos) const {
    if (!user_data.empty()) dds_qset_userdata(qos, user_data.data(), user_data.size());
  }
};

namespace {

/// The tags of the endpoints matched with `entity` (a writer: its readers; a reader: its writers).
std::vector<std::string> matchedTags(dds_entity_t entity, bool writer) {
  std::vector<dds_instance_handle_t> handles(16);
  dds_return_t n = 0;
  for (;;) {
    n = writer ? dds_get_matched_subscriptions(entity, handles.data(), handles.size())
               : dds_get_matched_publications(entity, handles.data(), handles.size());
    if (n < 0) return {};
    if (static_cast<std::size_t>(n) <= handles.size()) break;
    handles.resize(static_cast<std::size_t>(n));
  }
  std::vector<std::string> tags;
  for (dds_return_t i = 0; i < n; ++i) {
    dds_builtintopic_endpoint_t* e = writer ? dds_get_matched_subscription_data(entity, handles[i])
                                            : dds_get_matched_publication_data(entity, handles[i]);
    if (e == nullptr) continue;  // unmatched meanwhile
    void* value = nullptr;
    std::size_t size = 0;
    std::string tag;
    if (e->qos != nullptr && dds_qget_userdata(e->qos, &value, &size)) {
      tag = tagOfUserData(static_cast<const unsigned char*>(value), size);
      dds_free(value);
    }
    dds_builtintopic_free_endpoint(e);
    tags.push_back(std::move(tag));
  }
  return tags;
}

template <class T> class CycloneWriter final : public Writer<T> {
 public:
  explicit CycloneWriter(std::shared_ptr<CycloneDdsTransport::Impl> impl) : impl_(std::move(impl)) {
    const Qos qos = makeQos(TopicTraits<T>::qos, End::kWriter);
    impl_->tag(qos.get());
    writer_ = Entity(check(dds_create_writer(impl_->participant.get(), impl_->template topic<T>(), qos.get(), nullptr),
                           "dds_create_writer(" + std::string(TopicTraits<T>::name) + ")"));
  }

  void write(const T& sample) override {
    typename cyclonedds::IdlOf<T>::Sample out{};
    cyclonedds::toIdl(sample, out);
    check(dds_write(writer_.get(), &out), "dds_write(" + std::string(TopicTraits<T>::name) + ")");
  }

  std::size_t matchedReaders() const override {
    dds_publication_matched_status_t status{};
    if (dds_get_publication_matched_status(writer_.get(), &status) < 0) return 0;
    return status.current_count;
  }
  std::vector<std::string> matchedReaderTags() const override { return matchedTags(writer_.get(), true); }

 private:
  std::shared_ptr<CycloneDdsTransport::Impl> impl_;  // declared first: destroyed last
  Entity writer_;
};

template <class T> class CycloneReader final : public Reader<T> {
 public:
  explicit CycloneReader(std::shared_ptr<CycloneDdsTransport::Impl> impl) : impl_(std::move(impl)) {
    const std::string name(TopicTraits<T>::name);
    const Qos qos = makeQos(TopicTraits<T>::qos, End::kReader);
    if (impl_->best_effort_status_readers && TopicTraits<T>::qos == QosClass::kStatus) {
      dds_qset_reliability(qos.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
    }
    if (const int limit = impl_->step_reader_max_samples; limit > 0 && TopicTraits<T>::qos == QosClass::kStepData) {
      dds_qset_resource_limits(qos.get(), limit, DDS_LENGTH_UNLIMITED, limit);
    }
    impl_->tag(qos.get());
    reader_ = Entity(check(dds_create_reader(impl_->participant.get(), impl_->template topic<T>(), qos.get(), nullptr),
                           "dds_create_reader(" + name + ")"));
    // Every sample we hold is unread: take() removes them.
    condition_ = Entity(check(dds_create_readcondition(reader_.get(), DDS_ANY_STATE), "dds_create_readcondition(" + name + ")"));
    waitset_ = Entity(check(dds_create_waitset(impl_->participant.get()), "dds_create_waitset(" + name + ")"));
    check(dds_waitset_attach(waitset_.get(), condition_.get(), 0), "dds_waitset_attach(" + name + ")");
  }
  ~CycloneReader() override {
    waitset_.reset();
    condition_.reset();
    reader_.reset();
  }
  CycloneReader(const CycloneReader&) = delete;
  CycloneReader& operator=(const CycloneReader&) = delete;

  bool take(T& sample) override {
    for (;;) {
      void* buffer[1] = {nullptr};  // null: Cyclone loans the sample
      dds_sample_info_t info{};
      const dds_return_t n = dds_take(reader_.get(), buffer, &info, 1, 1);
      if (n <= 0) {
        check(n, "dds_take(" + std::string(TopicTraits<T>::name) + ")");
        return false;
      }
      const bool valid = info.valid_data;
      try {
        if (valid) cyclonedds::fromIdl(*static_cast<const typename cyclonedds::IdlOf<T>::Sample*>(buffer[0]), sample);
      } catch (...) {
        dds_return_loan(reader_.get(), buffer, n);
        throw;
      }
      dds_return_loan(reader_.get(), buffer, n);
      if (valid) return true;  // else a lifecycle notification: skip it
    }
  }

  bool waitForData(std::chrono::nanoseconds timeout) override {
    const dds_duration_t relative =
        timeout.count() <= 0 ? 0 : static_cast<dds_duration_t>(timeout.count());  // int64 ns, INT64_MAX = infinite
    const dds_return_t triggered = dds_waitset_wait(waitset_.get(), nullptr, 0, relative);
    check(triggered, "dds_waitset_wait(" + std::string(TopicTraits<T>::name) + ")");
    return triggered > 0;
  }

  std::size_t matchedWriters() const override {
    dds_subscription_matched_status_t status{};
    if (dds_get_subscription_matched_status(reader_.get(), &status) < 0) return 0;
    return status.current_count;
  }
  std::vector<std::string> matchedWriterTags() const override { return matchedTags(reader_.get(), false); }

 private:
  std::shared_ptr<CycloneDdsTransport::Impl> impl_;  // declared first: destroyed last
  Entity reader_;
  Entity condition_;
  Entity waitset_;
};

}  // namespace

CycloneDdsTransport::CycloneDdsTransport(int domain_id, DdsOptions options) {
  validateDomainId(domain_id);
  impl_ = std::make_shared<Impl>(domain_id, options);
}

CycloneDdsTransport::~CycloneDdsTransport() = default;

int CycloneDdsTransport::domainId() const { return impl_->domain_id; }

#define ROVERCOSIM_CYCLONE_FACTORY(Type)                                                                        \
  std::unique_ptr<Writer<messages::Type>> CycloneDdsTransport::createWriter(const messages::Type*) { \
    return std::make_unique<CycloneWriter<messages::Type>>(impl_);                                             \
  }                                                                                                            \
  std::unique_ptr<Reader<messages::Type>> CycloneDdsTransport::createReader(const messages::Type*) { \
    return std::make_unique<CycloneReader<messages::Type>>(impl_);                                             \
  }
ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_CYCLONE_FACTORY)
#undef ROVERCOSIM_CYCLONE_FACTORY

}  // namespace rovercosim::transport
