// Transport backends: round trips of every topic and field (memory, Fast DDS, Cyclone DDS and
// both mixed directions), durability, keep-all bursts, timeouts, factory errors.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "cyclonedds_convert.hpp"  // private converters (src/)
#include "datagram_loss.hpp"
#include "fastdds_convert.hpp"
#include "rovercosim/transport/cyclonedds_transport.hpp"
#include "rovercosim/transport/domain_id.hpp"
#include "rovercosim/transport/factory.hpp"
#include "rovercosim/transport/fastdds_transport.hpp"
#include "rovercosim/transport/memory_transport.hpp"

namespace rovercosim::transport {
namespace {

using namespace std::chrono_literals;

// Every field of every topic comes from the field lists (messages/topics.hpp); a member the
// lists miss is caught by messages_tests (member count, the printed IDL, telemetry.proto).

/// Random values: full-range integers, doubles of all magnitudes and signs, strings with
/// quotes, braces and UTF-8 (no NUL: DDS strings are NUL-terminated).
struct Randomizer {
  std::mt19937_64 rng;
  void operator()(std::uint64_t& v) { v = rng(); }
  void operator()(std::int32_t& v) { v = static_cast<std::int32_t>(rng()); }
  void operator()(double& v) {
    v = std::uniform_real_distribution<double>(-1.0, 1.0)(rng) *
        std::pow(10.0, std::uniform_int_distribution<int>(-30, 30)(rng));
  }
  void operator()(std::string& s) {
    static const std::string alphabet = "abcXYZ019 {}\"':,._-/\\\t\n\xc3\xa9\xe2\x82\xac";
    s.resize(std::uniform_int_distribution<std::size_t>(0, 300)(rng));
    for (char& c : s) c = alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)];
  }
  template <class E> void pickEnum(E& e, int max) {
    e = static_cast<E>(std::uniform_int_distribution<int>(0, max)(rng));
  }
  template <class E> requires std::is_enum_v<E> void operator()(E& e) { pickEnum(e, messages::EnumTraits<E>::max); }
  template <class E, std::size_t N> void operator()(std::array<E, N>& a) {
    for (auto& e : a) (*this)(e);
  }
};

template <class T> T randomSample(Randomizer& random, std::uint64_t run_id) {
  T sample;
  messages::forEachField(sample, [&](std::string_view, auto& f) { random(f); });
  sample.run_id = run_id;
  return sample;
}

/// Checks every field, naming each one that differs.
template <class T> void expectSame(const T& expected, const T& actual) {
  std::vector<std::string> names;
  messages::forEachField(expected, [&](std::string_view name, const auto&) { names.emplace_back(name); });
  std::size_t i = 0;
  std::vector<bool> same(names.size());
  messages::forEachField(expected, [&](std::string_view, const auto& a) {
    std::size_t j = 0;
    messages::forEachField(actual, [&](std::string_view, const auto& b) {
      if constexpr (std::is_same_v<decltype(a), decltype(b)>) {
        if (j == i) same[i] = a == b;
      }
      ++j;
    });
    ++i;
  });
  for (std::size_t k = 0; k < names.size(); ++k) EXPECT_TRUE(same[k]) << "field " << names[k] << " differs";
}

/// This test process's domain id, held with a lock file for the process's life (DomainLock),
/// so parallel ctest jobs never share one; ROVERCOSIM_TEST_DOMAIN_ID overrides it.
int testDomainId() {
  if (const char* env = std::getenv("ROVERCOSIM_TEST_DOMAIN_ID")) return std::stoi(env);
  static const rovercosim::transport::DomainLock lock;
  return lock.id();
}

/// Run id unique to this test process: samples of a foreign run (same domain by bad luck) are skipped.
std::uint64_t testRunId() { return (static_cast<std::uint64_t>(::getpid()) << 32) | 0x5eedu; }

template <class W, class R> bool waitMatched(const W& writer, const R& reader, std::chrono::milliseconds limit = 15s) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < deadline) {
    if (writer.matchedReaders() > 0 && reader.matchedWriters() > 0) return true;
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

/// Next sample of run `run_id` within `limit`.
template <class T> bool receive(Reader<T>& reader, std::uint64_t run_id, T& out, std::chrono::milliseconds limit = 10s) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  for (;;) {
    while (reader.take(out)) {
      if (out.run_id == run_id) return true;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    reader.waitForData(deadline - now);
  }
}

/// Writer side and reader side of one test, possibly on different vendors.
struct Pair {
  std::shared_ptr<MemoryBus> bus = std::make_shared<MemoryBus>();
  std::unique_ptr<Transport> writer_side;
  std::unique_ptr<Transport> reader_side;
  Pair(const std::string& writer_vendor, const std::string& reader_vendor, int domain) {
    const DdsOptions loopback{.loopback_only = true};
    writer_side = makeTransport(writer_vendor, domain, bus, loopback);
    reader_side = makeTransport(reader_vendor, domain, bus, loopback);
  }
};

struct VendorPair {
  std::string writer;
  std::string reader;
};
void PrintTo(const VendorPair& pair, std::ostream* os) { *os << pair.writer << "->" << pair.reader; }
std::string pairName(const ::testing::TestParamInfo<VendorPair>& info) {
  return info.param.writer + "_to_" + info.param.reader;
}

class TransportPairTest : public ::testing::TestWithParam<VendorPair> {};

template <class T> void roundTrip(Pair& pair, Randomizer& random, std::uint64_t run_id) {
  SCOPED_TRACE(std::string(TopicTraits<T>::name));
  auto writer = pair.writer_side->writer<T>();
  auto reader = pair.reader_side->reader<T>();
  ASSERT_TRUE(waitMatched(*writer, *reader));
  // Two samples, one at a time: configuration topics are keep-last 1.
  for (int i = 0; i < 2; ++i) {
    const T sent = randomSample<T>(random, run_id);
    writer->write(sent);
    T got;
    if constexpr (TopicTraits<T>::qos == QosClass::kObserver) {
      // Best effort: a datagram may be lost; the same sample again until one arrives.
      bool received = false;
      for (int attempt = 0; attempt < 100 && !received; ++attempt) {
        received = receive(*reader, run_id, got, 100ms);
        if (!received) writer->write(sent);
      }
      ASSERT_TRUE(received);
    } else {
      ASSERT_TRUE(receive(*reader, run_id, got));
    }
    expectSame(sent, got);
  }
}

TEST_P(TransportPairTest, RoundTripsEveryTopicAndField) {
  Pair pair(GetParam().writer, GetParam().reader, testDomainId());
  Randomizer random{std::mt19937_64(std::hash<std::string>{}(pairName({GetParam(), 0})))};
  const std::uint64_t run_id = testRunId();
#define ROUND_TRIP(Type) roundTrip<messages::Type>(pair, random, run_id);
  ROVERCOSIM_FOR_EACH_TOPIC(ROUND_TRIP)
#undef ROUND_TRIP
}

TEST_P(TransportPairTest, DurableRunConfigReachesLateJoiningReader) {
  Pair pair(GetParam().writer, GetParam().reader, testDomainId());
  Randomizer random{std::mt19937_64(7)};
  const std::uint64_t run_id = testRunId();
  auto writer = pair.writer_side->writer<messages::RunConfig>();
  const auto old_config = randomSample<messages::RunConfig>(random, run_id);
  const auto config = randomSample<messages::RunConfig>(random, run_id);
  writer->write(old_config);
  writer->write(config);  // keep-last 1: only this one is kept for late joiners
  std::this_thread::sleep_for(200ms);
  auto reader = pair.reader_side->reader<messages::RunConfig>();
  messages::RunConfig got;
  ASSERT_TRUE(receive(*reader, run_id, got));
  expectSame(config, got);
  EXPECT_FALSE(reader->waitForData(300ms)) << "only the last configuration is durable";
}

// A burst of a whole step-writer history (what the plant may be ahead of the logger, and more)
// reaches a reader that takes as fast as it can, in order, none lost.
TEST_P(TransportPairTest, BurstOfAStepHistoryArrivesInOrder) {
  Pair pair(GetParam().writer, GetParam().reader, testDomainId());
  const std::uint64_t run_id = testRunId();
  auto writer = pair.writer_side->writer<messages::WheelKinematics>();
  auto reader = pair.reader_side->reader<messages::WheelKinematics>();
  ASSERT_TRUE(waitMatched(*writer, *reader));
  constexpr auto kSamples = static_cast<std::uint64_t>(messages::kStepHistoryDepth);
  std::thread producer([&] {
    messages::WheelKinematics sample;
    sample.run_id = run_id;
    for (std::uint64_t k = 0; k < kSamples; ++k) {
      sample.step = k;
      sample.time_s = 0.001 * static_cast<double>(k);
      sample.omega_rad_s[k % 6] = static_cast<double>(k);
      writer->write(sample);
    }
  });
  std::uint64_t expected = 0;
  messages::WheelKinematics got;
  while (expected < kSamples && receive(*reader, run_id, got, 20s)) {
    ASSERT_EQ(got.step, expected) << "out of order or lost";
    ASSERT_EQ(got.omega_rad_s[expected % 6], static_cast<double>(expected));
    ++expected;
  }
  producer.join();
  EXPECT_EQ(expected, kSamples);
}

// A step writer never waits for a reader that stops acknowledging (one whose history is full
// and that takes nothing: an outside reader, docs/distributed.md): writing three histories'
// worth finishes. A keep-all Cyclone writer blocked here for its 10 s and threw (a keep-all
// Fast DDS writer would only have blocked after its 100,000-sample bound).
TEST_P(TransportPairTest, StepWriterDoesNotWaitForAFullReader) {
  if (GetParam().writer == "memory") GTEST_SKIP() << "memory readers have no history bound";
  // Two Cyclone transports of one process share one domain, and Cyclone delivers to a reader of
  // its own process synchronously, waiting for room in it. Outside readers are other processes:
  // distributed.outside_readers.cyclonedds tests that path.
  if (GetParam().writer == "cyclonedds" && GetParam().reader == "cyclonedds") {
    GTEST_SKIP() << "in-process Cyclone delivery waits for a full local reader";
  }
  const int domain = testDomainId();
  auto writer_side = makeTransport(GetParam().writer, domain, DdsOptions{.loopback_only = true});
  auto reader_side = makeTransport(GetParam().reader, domain, DdsOptions{.loopback_only = true, .step_reader_max_samples = 8});
  auto writer = writer_side->writer<messages::WheelKinematics>();
  auto reader = reader_side->reader<messages::WheelKinematics>();
  ASSERT_TRUE(waitMatched(*writer, *reader));
  messages::WheelKinematics sample;
  sample.run_id = testRunId();
  const auto start = std::chrono::steady_clock::now();
  for (std::uint64_t k = 0; k < 3 * static_cast<std::uint64_t>(messages::kStepHistoryDepth); ++k) {
    sample.step = k;
    ASSERT_NO_THROW(writer->write(sample)) << "at sample " << k;
    std::this_thread::sleep_for(std::chrono::microseconds(100));  // a run's pace, not a burst
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Sleeping alone takes about 0.6 s; a blocked write would take 10 s (its max_blocking_time).
  EXPECT_LT(seconds, 5.0) << "the writer waited for a reader that does not acknowledge";
  messages::WheelKinematics got;
  EXPECT_TRUE(reader->take(got)) << "the full reader got nothing: it was not matched";
}

double cpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

TEST_P(TransportPairTest, WaitForDataTimesOutWithoutSpinning) {
  Pair pair(GetParam().writer, GetParam().reader, testDomainId());
  auto writer = pair.writer_side->writer<messages::WheelContacts>();
  auto reader = pair.reader_side->reader<messages::WheelContacts>();
  ASSERT_TRUE(waitMatched(*writer, *reader));
  const double cpu_before = cpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(reader->waitForData(500ms));
  const auto waited = std::chrono::steady_clock::now() - start;
  const double cpu_used = cpuSeconds() - cpu_before;
  EXPECT_GE(waited, 490ms);
  EXPECT_LT(waited, 1500ms);
  // A busy wait would burn ~0.5 s of CPU; the DDS background threads use a few ms.
  EXPECT_LT(cpu_used, 0.15) << "waitForData spins";
  messages::WheelContacts sample;
  EXPECT_FALSE(reader->take(sample));
  EXPECT_FALSE(reader->waitForData(0ns));
}

// An observer's best-effort heartbeat reader matches the nodes' reliable status writers and hears
// them (a best-effort reader is compatible with a reliable writer, on either vendor).
TEST_P(TransportPairTest, BestEffortStatusReaderHearsReliableStatusWriter) {
  const DdsOptions observer{.loopback_only = true, .best_effort_status_readers = true};
  auto bus = std::make_shared<MemoryBus>();
  const int domain = testDomainId();
  auto writer_side = makeTransport(GetParam().writer, domain, bus, DdsOptions{.loopback_only = true});
  auto reader_side = makeTransport(GetParam().reader, domain, bus, observer);
  auto writer = writer_side->writer<messages::NodeStatus>();
  auto reader = reader_side->reader<messages::NodeStatus>();
  ASSERT_TRUE(waitMatched(*writer, *reader));
  messages::NodeStatus status;
  status.run_id = testRunId();
  messages::NodeStatus got;
  bool received = false;
  for (int attempt = 0; attempt < 50 && !received; ++attempt) {
    status.sequence = static_cast<std::uint64_t>(attempt);
    writer->write(status);
    received = receive(*reader, status.run_id, got, 100ms);
  }
  ASSERT_TRUE(received);
  EXPECT_EQ(got.run_id, status.run_id);
}

/// The sorted tags, for comparison.
std::vector<std::string> sorted(std::vector<std::string> tags) {
  std::sort(tags.begin(), tags.end());
  return tags;
}

TEST_P(TransportPairTest, EndpointsReportTheirPeersTags) {
  // A writer tagged "plant" and two readers, one tagged "logger" and one without a tag (another
  // program's): each side reports the tags of what it matched, the untagged one as "".
  auto bus = std::make_shared<MemoryBus>();
  const int domain = testDomainId();
  auto writer_side = makeTransport(GetParam().writer, domain, bus, DdsOptions{.loopback_only = true, .endpoint_tag = "plant"});
  auto tagged_side = makeTransport(GetParam().reader, domain, bus, DdsOptions{.loopback_only = true, .endpoint_tag = "logger"});
  auto untagged_side = makeTransport(GetParam().reader, domain, bus, DdsOptions{.loopback_only = true});
  auto writer = writer_side->writer<messages::WheelKinematics>();
  auto tagged = tagged_side->reader<messages::WheelKinematics>();
  auto untagged = untagged_side->reader<messages::WheelKinematics>();
  const auto deadline = std::chrono::steady_clock::now() + 15s;
  while (std::chrono::steady_clock::now() < deadline &&
         (sorted(writer->matchedReaderTags()) != std::vector<std::string>{"", "logger"} ||
          tagged->matchedWriterTags() != std::vector<std::string>{"plant"} ||
          untagged->matchedWriterTags() != std::vector<std::string>{"plant"})) {
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_EQ(sorted(writer->matchedReaderTags()), (std::vector<std::string>{"", "logger"}));
  EXPECT_EQ(writer->matchedReaders(), 2u);
  EXPECT_EQ(tagged->matchedWriterTags(), std::vector<std::string>{"plant"});
  EXPECT_EQ(untagged->matchedWriterTags(), std::vector<std::string>{"plant"});
  // A participant that leaves takes its reader off the writer's list. (Only the participant:
  // Fast DDS 2.9 does not unmatch a single Cyclone DDS reader that is deleted, as tried.)
  untagged.reset();
  untagged_side.reset();
  const auto gone = std::chrono::steady_clock::now() + 15s;
  while (std::chrono::steady_clock::now() < gone &&
         (writer->matchedReaderTags() != std::vector<std::string>{"logger"} || writer->matchedReaders() != 1u)) {
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_EQ(writer->matchedReaderTags(), std::vector<std::string>{"logger"});
  EXPECT_EQ(writer->matchedReaders(), 1u);
}

TEST(EndpointTags, UserDataRoundTripsAndForeignUserDataIsUntagged) {
  const auto bytes = userDataOfTag("terrain");
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "rovercosim:role=terrain");
  EXPECT_EQ(tagOfUserData(bytes.data(), bytes.size()), "terrain");
  EXPECT_TRUE(userDataOfTag("").empty());
  const std::string foreign = "vendor-x:robot=7";
  EXPECT_EQ(tagOfUserData(reinterpret_cast<const unsigned char*>(foreign.data()), foreign.size()), "");
  EXPECT_EQ(tagOfUserData(nullptr, 0), "");
  const std::string prefix_only = "rovercosim:role=";
  EXPECT_EQ(tagOfUserData(reinterpret_cast<const unsigned char*>(prefix_only.data()), prefix_only.size()), "");
}

// An RTPS datagram: the 20-byte header, then each submessage (id, flags, length, body).
struct Datagram {
  std::vector<std::uint8_t> bytes = {'R', 'T', 'P', 'S', 2, 3, 1, 15, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  Datagram& add(std::uint8_t id, std::vector<std::uint8_t> body, bool little_endian = true) {
    const auto n = static_cast<std::uint16_t>(body.size());
    bytes.insert(bytes.end(), {id, static_cast<std::uint8_t>(little_endian ? 1 : 0)});
    if (little_endian) bytes.insert(bytes.end(), {static_cast<std::uint8_t>(n & 0xff), static_cast<std::uint8_t>(n >> 8)});
    else bytes.insert(bytes.end(), {static_cast<std::uint8_t>(n >> 8), static_cast<std::uint8_t>(n & 0xff)});
    bytes.insert(bytes.end(), body.begin(), body.end());
    return *this;
  }
  /// A DATA submessage of the writer with entity id w (readerId unknown, sequence number 1).
  Datagram& data(std::array<std::uint8_t, 4> w, bool little_endian = true) {
    std::vector<std::uint8_t> body = {0, 0, 16, 0, 0, 0, 0, 0, w[0], w[1], w[2], w[3], 0, 0, 0, 0, 1, 0, 0, 0};
    body.resize(body.size() + 100, 0x5a);  // payload
    return add(0x15, body, little_endian);
  }
  std::uint8_t percent(const transport::fastdds::LossInjection& loss) const {
    return transport::fastdds::datagramLossPercent(bytes.data(), bytes.size(), loss);
  }
};
constexpr std::array<std::uint8_t, 4> kUserWriter{0, 0, 0x12, 0x03}, kSpdpWriter{0, 1, 0, 0xc2},
    kSedpPublications{0, 0, 3, 0xc2};

TEST(FastDdsLossInjection, ADatagramIsLostOnceHoweverManySamplesItCarries) {
  transport::fastdds::LossInjection loss;
  loss.data_pct = 20;
  Datagram resend;
  for (int i = 0; i < 40; ++i) resend.data(kUserWriter);
  EXPECT_EQ(resend.percent(loss), 20);  // not 1 - 0.8^40
  loss.heartbeat_pct = 30;
  resend.add(0x07, std::vector<std::uint8_t>(28, 0));
  EXPECT_EQ(resend.percent(loss), 30);  // the highest of the kinds it carries
  EXPECT_EQ(Datagram{}.add(0x07, std::vector<std::uint8_t>(28, 0), false).percent(loss), 30);  // big-endian length
  EXPECT_EQ(Datagram{}.add(0x06, std::vector<std::uint8_t>(24, 0)).percent(loss), 0);           // ACKNACK: 0 %
  loss.acknack_pct = 7;
  EXPECT_EQ(Datagram{}.add(0x06, std::vector<std::uint8_t>(24, 0)).percent(loss), 7);
  // An INFO_TS that invalidates the time stamp has length 0 and is not the last submessage.
  EXPECT_EQ(Datagram{}.add(0x09, {}).add(0x06, std::vector<std::uint8_t>(24, 0)).percent(loss), 7);
}

TEST(FastDdsLossInjection, DiscoveryDataIsNeverLostAndAllPctCoversAnyDatagram) {
  transport::fastdds::LossInjection loss;
  loss.data_pct = 50;
  EXPECT_EQ(Datagram{}.data(kSpdpWriter).data(kSedpPublications).percent(loss), 0);
  EXPECT_EQ(Datagram{}.data(kSpdpWriter).data(kUserWriter, false).percent(loss), 50);
  loss.all_pct = 60;
  EXPECT_EQ(Datagram{}.data(kSpdpWriter).percent(loss), 60);
  EXPECT_EQ(Datagram{}.percent(loss), 60);
  Datagram truncated;
  truncated.data(kUserWriter);
  truncated.bytes.resize(truncated.bytes.size() - 10);  // the DATA runs past the end: not counted
  loss.all_pct = 0;
  EXPECT_EQ(truncated.percent(loss), 0);
}

INSTANTIATE_TEST_SUITE_P(Vendors, TransportPairTest,
                         ::testing::Values(VendorPair{"memory", "memory"}, VendorPair{"fastdds", "fastdds"},
                                           VendorPair{"cyclonedds", "cyclonedds"},
                                           VendorPair{"fastdds", "cyclonedds"},
                                           VendorPair{"cyclonedds", "fastdds"}),
                         pairName);

TEST(FastDdsTransport, RoundTripOverSharedMemoryWhenAskedFor) {
  const DdsOptions shm{.loopback_only = true, .fastdds_shared_memory = true};
  FastDdsTransport a(testDomainId(), shm);
  FastDdsTransport b(testDomainId(), shm);
  Randomizer random{std::mt19937_64(11)};
  auto writer = a.writer<messages::WheelContacts>();
  auto reader = b.reader<messages::WheelContacts>();
  ASSERT_TRUE(waitMatched(*writer, *reader));
  const auto sent = randomSample<messages::WheelContacts>(random, testRunId());
  writer->write(sent);
  messages::WheelContacts got;
  ASSERT_TRUE(receive(*reader, testRunId(), got));
  expectSame(sent, got);
}

TEST(TransportFactory, UnknownVendorThrowsNamingIt) {
  try {
    makeTransport("zeromq", 1);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("zeromq"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cyclonedds"), std::string::npos) << e.what();
  }
}

TEST(TransportFactory, BadDomainIdAndMissingBusThrow) {
  EXPECT_THROW(makeTransport("fastdds", -1), std::invalid_argument);
  EXPECT_THROW(makeTransport("cyclonedds", 233), std::invalid_argument);
  EXPECT_THROW(makeTransport("memory", 0), std::invalid_argument);
  EXPECT_THROW(makeMemoryTransport(nullptr), std::invalid_argument);
}

TEST(TransportFactory, VendorAndDomainAreReported) {
  const int domain = testDomainId();
  const DdsOptions loopback{.loopback_only = true};
  EXPECT_EQ(makeTransport("fastdds", domain, loopback)->vendor(), "fastdds");
  EXPECT_EQ(makeTransport("cyclonedds", domain, loopback)->domainId(), domain);
  EXPECT_EQ(makeMemoryTransport(std::make_shared<MemoryBus>())->vendor(), "memory");
}

TEST(MemoryTransport, StatusKeepsLast32AndFifoPerReader) {
  auto bus = std::make_shared<MemoryBus>();
  MemoryTransport a(bus);
  MemoryTransport b(bus);
  auto writer = a.writer<messages::NodeStatus>();
  auto reader = b.reader<messages::NodeStatus>();
  EXPECT_EQ(writer->matchedReaders(), 1u);
  EXPECT_EQ(reader->matchedWriters(), 1u);
  messages::NodeStatus status;
  for (std::uint64_t k = 0; k < 40; ++k) {
    status.sequence = k;
    writer->write(status);
  }
  for (std::uint64_t k = 8; k < 40; ++k) {
    ASSERT_TRUE(reader->take(status));
    EXPECT_EQ(status.sequence, k);
  }
  EXPECT_FALSE(reader->take(status));
}

TEST(MemoryTransport, ObserverKeepsLast1) {
  auto bus = std::make_shared<MemoryBus>();
  MemoryTransport a(bus);
  MemoryTransport b(bus);
  auto writer = a.writer<messages::RunProgress>();
  auto reader = b.reader<messages::RunProgress>();
  messages::RunProgress progress;
  for (std::uint64_t k = 0; k < 5; ++k) {
    progress.step = k;
    writer->write(progress);
  }
  ASSERT_TRUE(reader->take(progress));
  EXPECT_EQ(progress.step, 4u);
  EXPECT_FALSE(reader->take(progress));
}

TEST(Qos, ObserverClassIsBestEffortKeepLast1) {
  EXPECT_EQ(messages::TopicTraits<messages::RunProgress>::qos, QosClass::kObserver);
  EXPECT_EQ(rovercosim::transport::qosDescription(QosClass::kObserver), "best-effort, volatile, keep-last 1");
}

TEST(DdsOptions, EnvironmentParsing) {
  ::setenv("ROVERCOSIM_DDS_LOOPBACK", "0", 1);
  EXPECT_FALSE(ddsOptionsFromEnvironment().loopback_only);
  ::setenv("ROVERCOSIM_DDS_LOOPBACK", "1", 1);
  EXPECT_TRUE(ddsOptionsFromEnvironment().loopback_only);
  ::setenv("ROVERCOSIM_DDS_LOOPBACK", "yes", 1);
  EXPECT_THROW(ddsOptionsFromEnvironment(), std::invalid_argument);
  ::unsetenv("ROVERCOSIM_DDS_LOOPBACK");
  EXPECT_TRUE(ddsOptionsFromEnvironment().loopback_only);
  ::setenv("ROVERCOSIM_FASTDDS_SHM", "1", 1);
  EXPECT_TRUE(ddsOptionsFromEnvironment().fastdds_shared_memory);
  ::setenv("ROVERCOSIM_FASTDDS_SHM", "2", 1);
  EXPECT_THROW(ddsOptionsFromEnvironment(), std::invalid_argument);
  ::unsetenv("ROVERCOSIM_FASTDDS_SHM");
  EXPECT_FALSE(ddsOptionsFromEnvironment().fastdds_shared_memory);
}

/// An enum octet out of range from a peer is rejected naming the field, on both vendors.
TEST(Converters, EnumOutOfRangeIsRejectedNamingTheField) {
  messages::NodeStatus status;
  ::rovercosim::idl::NodeStatus fast_sample;
  fast_sample.role(9);
  try {
    fastdds::fromIdl(fast_sample, status);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("NodeStatus.role = 9"), std::string::npos) << e.what();
  }
  ::rovercosim_idl_RunResult cyclone_sample{};
  cyclone_sample.status = 2;
  messages::RunResult result;
  try {
    cyclonedds::fromIdl(cyclone_sample, result);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("RunResult.status = 2"), std::string::npos) << e.what();
  }
  // Valid value, null C strings: decoded as empty strings.
  cyclone_sample.status = 1;
  result.summary_json = "stale";
  cyclonedds::fromIdl(cyclone_sample, result);
  EXPECT_EQ(result.status, messages::RunStatus::kAborted);
  EXPECT_EQ(result.summary_json, "");
}

}  // namespace
}  // namespace rovercosim::transport
