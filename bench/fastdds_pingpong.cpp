// Raw Fast DDS ping/pong (see fastdds_pingpong.hpp). Deliberately independent of the project's
// transport: Fast DDS defaults except what the round trip needs (reliable, volatile,
// keep-last 1, as ddsperf's ping/pong).
#include "fastdds_pingpong.hpp"

#include <sys/wait.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <rovercosim/idl/fastdds/rovercosim.h>
#include <rovercosim/idl/fastdds/rovercosimPubSubTypes.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "rovercosim/messages/topics.hpp"

namespace rovercosim::bench {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

/// Step value that tells the echo side to exit (as bench_dds_roundtrip's).
constexpr std::uint64_t kStopStep = ~std::uint64_t{0};

/// One participant with a writer of W and a reader of R (topic names as the project's).
template <class W, class R> class Endpoints {
 public:
  Endpoints(int domain, dds::DataReaderListener* listener) {
    auto* factory = dds::DomainParticipantFactory::get_instance();
    participant_ = factory->create_participant(domain, dds::PARTICIPANT_QOS_DEFAULT);
    if (participant_ == nullptr) throw std::runtime_error("raw Fast DDS: no participant");
    writer_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT)
                  ->create_datawriter(topic<W>(), writerQos());
    reader_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT)
                  ->create_datareader(topic<R>(), readerQos(), listener);
    if (writer_ == nullptr || reader_ == nullptr) throw std::runtime_error("raw Fast DDS: no writer/reader");
  }
  ~Endpoints() {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  Endpoints(const Endpoints&) = delete;
  Endpoints& operator=(const Endpoints&) = delete;

  dds::DataWriter& writer() { return *writer_; }
  /// Waits until both endpoints have matched the other side.
  bool waitMatched(std::chrono::seconds limit) {
    const auto deadline = Clock::now() + limit;
    dds::PublicationMatchedStatus pub;
    dds::SubscriptionMatchedStatus sub;
    while (Clock::now() < deadline) {
      writer_->get_publication_matched_status(pub);
      reader_->get_subscription_matched_status(sub);
      if (pub.current_count > 0 && sub.current_count > 0) return true;
      std::this_thread::sleep_for(5ms);
    }
    return false;
  }

 private:
  template <class T> dds::Topic* topic() {
    dds::TypeSupport type(new typename T::pubsub());
    type.register_type(participant_);
    return participant_->create_topic(std::string(messages::TopicTraits<typename T::domain>::name),
                                      type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  }
  /// Reliable, volatile, keep-last 1: the same on both ends.
  template <class Qos> static Qos pingPongQos(Qos qos) {
    qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
    qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = 1;
    return qos;
  }
  static dds::DataWriterQos writerQos() { return pingPongQos(dds::DATAWRITER_QOS_DEFAULT); }
  static dds::DataReaderQos readerQos() { return pingPongQos(dds::DATAREADER_QOS_DEFAULT); }

  dds::DomainParticipant* participant_ = nullptr;
  dds::DataWriter* writer_ = nullptr;
  dds::DataReader* reader_ = nullptr;
};

/// Generated type, its TopicDataType and the domain struct whose topic name it uses.
template <class Idl, class PubSub, class Domain> struct TopicOf {
  using type = Idl;
  using pubsub = PubSub;
  using domain = Domain;
};
using Kinematics = TopicOf<idl::WheelKinematics, idl::WheelKinematicsPubSubType, messages::WheelKinematics>;
using Contacts = TopicOf<idl::WheelContacts, idl::WheelContactsPubSubType, messages::WheelContacts>;

/// Echo: answers from the listener; `done` is set by the stop step.
class EchoListener final : public dds::DataReaderListener {
 public:
  void bind(dds::DataWriter* writer) { writer_ = writer; }
  void on_data_available(dds::DataReader* reader) override {
    dds::SampleInfo info;
    while (reader->take_next_sample(&in_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (in_.step() == kStopStep) {
        const std::lock_guard lock(mutex_);
        done_ = true;
        changed_.notify_all();
        continue;
      }
      out_.run_id(in_.run_id());
      out_.step(in_.step());
      out_.time_s(in_.time_s());
      out_.sinkage_m(in_.sinkage_m());
      writer_->write(&out_);
    }
  }
  /// Blocks until the stop step or `limit`; true for the stop step.
  bool waitDone(std::chrono::seconds limit) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, limit, [this] { return done_; });
  }

 private:
  dds::DataWriter* writer_ = nullptr;
  idl::WheelKinematics in_;
  idl::WheelContacts out_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool done_ = false;
};

/// Ping: every answer of the expected step is timed and the next ping written from here.
class PingListener final : public dds::DataReaderListener {
 public:
  PingListener(int warmup, int count) : warmup_(warmup), last_(warmup + count) { samples_.reserve(count); }
  void bind(dds::DataWriter* writer) { writer_ = writer; }
  void on_data_available(dds::DataReader* reader) override {
    dds::SampleInfo info;
    while (reader->take_next_sample(&in_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || in_.step() != expected_.load()) continue;
      const auto now = Clock::now();
      const std::uint64_t k = in_.step();
      if (k > static_cast<std::uint64_t>(warmup_)) {
        samples_.push_back(std::chrono::duration<double, std::micro>(now - Clock::time_point(Clock::duration(sent_.load()))).count());
      }
      if (k == static_cast<std::uint64_t>(last_)) {
        const std::lock_guard lock(mutex_);
        finished_ = true;
        changed_.notify_all();
      } else if (k > 0) {
        send(k + 1);
      } else {
        handshake_.store(true);
      }
    }
  }
  /// Writes ping `k` and expects its answer.
  void send(std::uint64_t k) {
    expected_.store(k);
    out_.step(k);
    out_.time_s(0.001 * static_cast<double>(k));
    sent_.store(Clock::now().time_since_epoch().count());
    writer_->write(&out_);
  }
  bool handshakeDone() const { return handshake_.load(); }
  /// Blocks until the last answer or `limit`; true when all arrived.
  bool waitFinished(std::chrono::seconds limit) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, limit, [this] { return finished_; });
  }
  std::vector<double>& samples() { return samples_; }

 private:
  const int warmup_;
  const int last_;
  dds::DataWriter* writer_ = nullptr;
  std::atomic<std::uint64_t> expected_{0};
  std::atomic<bool> handshake_{false};
  std::atomic<Clock::rep> sent_{0};  // written by the first send() on the main thread, then here
  idl::WheelKinematics out_;
  idl::WheelContacts in_;
  std::vector<double> samples_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool finished_ = false;
};

/// Serialised size of a default sample of T (bytes, with the 4-byte encapsulation header).
template <class T> std::size_t serializedSize() {
  typename T::pubsub pubsub;
  typename T::type sample;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(pubsub.m_typeSize);
  if (!pubsub.serialize(&sample, &payload)) throw std::runtime_error("raw Fast DDS: cannot serialise a sample");
  return payload.length;
}

}  // namespace

SerializedSizes serializedSizes() { return {serializedSize<Kinematics>(), serializedSize<Contacts>()}; }

int runFastDdsRawEcho(int domain) {
  EchoListener listener;
  Endpoints<Contacts, Kinematics> endpoints(domain, &listener);
  listener.bind(&endpoints.writer());
  if (!endpoints.waitMatched(30s)) return 1;
  return listener.waitDone(300s) ? 0 : 1;
}

std::vector<double> runFastDdsRawPing(pid_t child, int domain, int warmup, int count) {
  PingListener listener(warmup, count);
  Endpoints<Kinematics, Contacts> endpoints(domain, &listener);
  listener.bind(&endpoints.writer());
  if (!endpoints.waitMatched(30s)) throw std::runtime_error("raw Fast DDS ping: no match on domain " + std::to_string(domain));
  // Handshake as bench_dds_roundtrip's: repeat step 0 until it is answered (the echo's reader
  // may not have matched our writer yet).
  while (!listener.handshakeDone()) {
    listener.send(0);
    std::this_thread::sleep_for(100ms);
    if (!listener.handshakeDone() && waitpid(child, nullptr, WNOHANG) == child) throw std::runtime_error("raw echo exited");
  }
  listener.send(1);
  if (!listener.waitFinished(300s)) throw std::runtime_error("raw Fast DDS ping: answers stopped");
  idl::WheelKinematics stop;
  stop.step(kStopStep);
  endpoints.writer().write(&stop);
  int status = 0;
  waitpid(child, &status, 0);
  return std::move(listener.samples());
}

}  // namespace rovercosim::bench
