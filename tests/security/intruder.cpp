// An outside reader: joins a run's domain with whatever credentials its environment gives it
// (none, or another CA's via FASTRTPS_DEFAULT_PROFILES_FILE / CYCLONEDDS_URI), subscribes to
// every topic of the run for a while and prints how many samples it got and how many writers it
// matched. The DDS Security tests use it as an eavesdropper (in a secure run both counts must be
// 0; in a plain run, the control case, it hears the run); the outside-reader tests as a reader
// that is not one of the run's roles and must not slow it (docs/distributed.md).
//
//   security_intruder --domain N --dds fastdds|cyclonedds [--seconds S] [--status-only]
//                     [--take-every S] [--history N]
//
// SIGTERM or SIGINT ends it early, with the same summary line.
//
// --status-only   taps NodeStatus alone.
// --take-every S  takes one sample per topic every S seconds (a slow reader; default: all), once
//                 each step topic has a writer and gave it a sample; until then it takes
//                 everything. Cyclone DDS: it first finds the step writers with a participant
//                 whose readers keep everything, then joins with the slow one (readers as
//                 --history says) and leaves with the first. A Cyclone DDS 0.10 reader whose
//                 keep-all history is full holds its process's receive thread
//                 (deliver_locally_one retries every 1 to 10 ms until there is room), so a small
//                 reader stops hearing discovery once it filled, and the writers of participants
//                 that came later were never matched (distributed.outside_readers.mixed, "slow
//                 reader never matched the step writers", two clean-clone CI runs). The writers
//                 one participant found are known to every participant of its process on that
//                 domain, so the slow one's readers match them as they are created. Fast DDS
//                 has no such hold: its slow reader is small from the start.
// --history N     the step-topic readers keep at most N samples not taken (default: 100,000).
#include <atomic>
#include <chrono>
#include <csignal>
#include <optional>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <thread>

#include "rovercosim/transport/factory.hpp"

using namespace std::chrono_literals;
using namespace rovercosim::messages;
using namespace rovercosim::transport;
using Clock = std::chrono::steady_clock;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onStop(int) { g_stop.store(true); }

/// One topic's reader and what came through it.
template <class T> struct Tap {
  std::unique_ptr<Reader<T>> reader;
  std::size_t samples = 0;
  std::size_t max_writers = 0;
  Clock::time_point next_take = Clock::now();
  explicit Tap(Transport& t) : reader(t.reader<T>()) {}
  /// Takes everything there (take_every zero), or one sample if its time has come.
  void drain(Clock::duration take_every) {
    T sample;
    if (take_every == Clock::duration::zero()) {
      while (reader->take(sample)) ++samples;
    } else if (Clock::now() >= next_take && reader->take(sample)) {
      ++samples;
      next_take = Clock::now() + take_every;
    }
    max_writers = std::max(max_writers, reader->matchedWriters());
  }
};

/// One participant and a tap on every topic (NodeStatus alone when status_only).
struct Participant {
  std::unique_ptr<Transport> transport;
#define ROVERCOSIM_TAP(Type) std::optional<Tap<Type>> tap_##Type;
  ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_TAP)
#undef ROVERCOSIM_TAP

  Participant(const std::string& vendor, int domain, const DdsOptions& options, bool status_only)
      : transport(makeTransport(vendor, domain, options)) {
#define ROVERCOSIM_TAP(Type) \
  if (!status_only || std::string(#Type) == "NodeStatus") tap_##Type.emplace(*transport);
    ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_TAP)
#undef ROVERCOSIM_TAP
  }

  void drain(Clock::duration pace) {
#define ROVERCOSIM_DRAIN(Type) \
  if (tap_##Type) tap_##Type->drain(pace);
    ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_DRAIN)
#undef ROVERCOSIM_DRAIN
  }

  /// Every step topic has a tap and `ok(tap)` holds for it.
  template <class Pred> bool everyStepTap(Pred ok) const {
    bool all = true;
#define ROVERCOSIM_ALL(Type) all = all && tap_##Type && ok(*tap_##Type);
    ROVERCOSIM_FOR_EACH_STEP_TOPIC(ROVERCOSIM_ALL)
#undef ROVERCOSIM_ALL
    return all;
  }
  /// Every step topic has a writer.
  bool matchedStepWriters() const { return everyStepTap([](const auto& tap) { return tap.max_writers > 0; }); }
  /// Every step topic gave a sample: its writers send to this participant.
  bool heardEveryStepTopic() const { return everyStepTap([](const auto& tap) { return tap.samples > 0; }); }

  /// What came through every tap: samples, matched writers, and "Topic=samples/writers" per topic.
  struct Counts {
    std::size_t samples = 0, writers = 0;
    std::string detail;
  };
  Counts counts() const {
    Counts c;
#define ROVERCOSIM_SUM(Type)                                                                                      \
  if (tap_##Type) {                                                                                               \
    c.samples += tap_##Type->samples;                                                                             \
    c.writers += tap_##Type->max_writers;                                                                         \
    c.detail += std::string(" ") + #Type + "=" + std::to_string(tap_##Type->samples) + "/" +                      \
                std::to_string(tap_##Type->max_writers);                                                          \
  }
    ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_SUM)
#undef ROVERCOSIM_SUM
    return c;
  }
};

}  // namespace

int main(int argc, char** argv) {
  try {
    int domain = -1;
    std::string vendor = "fastdds";
    double seconds = 5.0;
    bool status_only = false;
    double take_every_s = 0.0;
    DdsOptions options = ddsOptionsFromEnvironment();
    for (int i = 1; i < argc; ++i) {
      const std::string flag = argv[i];
      if (flag == "--status-only") {
        status_only = true;
        continue;
      }
      if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
      const char* value = argv[++i];
      if (flag == "--domain") domain = std::stoi(value);
      else if (flag == "--dds") vendor = value;
      else if (flag == "--seconds") seconds = std::stod(value);
      else if (flag == "--take-every") take_every_s = std::stod(value);
      else if (flag == "--history") options.step_reader_max_samples = std::stoi(value);
      else throw std::invalid_argument("unknown option " + flag);
    }
    if (!(seconds > 0.0 && seconds <= 600.0)) throw std::invalid_argument("--seconds must be in (0, 600]");
    if (!(take_every_s >= 0.0 && take_every_s <= 600.0)) throw std::invalid_argument("--take-every must be in [0, 600]");
    if (options.step_reader_max_samples < 0) throw std::invalid_argument("--history must be >= 0");
    const auto take_every =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(take_every_s));
    const bool slow = take_every > Clock::duration::zero();
    std::signal(SIGTERM, onStop);
    std::signal(SIGINT, onStop);
    // A slow Cyclone DDS reader finds the writers with a probe that keeps everything (see
    // --take-every); the other readers are their own probe.
    const bool probe_first = slow && vendor == "cyclonedds";
    DdsOptions probe_options = options;
    if (probe_first) probe_options.step_reader_max_samples = 0;
    std::optional<Participant> probe(std::in_place, vendor, domain, probe_options, status_only);
    std::optional<Participant> reader;  // the one that counts
    if (!probe_first) reader.swap(probe);
    std::size_t probe_samples = 0;
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    bool said_matched = false;
    while (Clock::now() < until && !g_stop.load()) {
      if (slow && said_matched) std::this_thread::sleep_for(10ms);  // leaves samples unread: a wait returns at once
      else if (reader && probe) std::this_thread::sleep_for(1ms);   // keeps the small readers from filling
      else (reader ? *reader : *probe).tap_NodeStatus->reader->waitForData(20ms);
      if (probe) {
        probe->drain(Clock::duration::zero());
        if (!reader && probe->matchedStepWriters()) reader.emplace(vendor, domain, options, status_only);
      }
      if (!reader) continue;
      reader->drain(said_matched ? take_every : Clock::duration::zero());
      // Once, when every step topic has a writer (a slow reader: and sent it a sample): the
      // tests stop a reader only after that.
      if (!said_matched && reader->matchedStepWriters() && (!slow || reader->heardEveryStepTopic())) {
        if (probe) probe_samples = probe->counts().samples;
        probe.reset();  // from here only the slow reader reads
        said_matched = true;
        std::printf("intruder: matched the step writers\n");
        std::fflush(stdout);
      }
    }
    if (probe) probe_samples = probe->counts().samples;
    const Participant::Counts c = reader ? reader->counts() : Participant::Counts{};
    const std::string probe_text = probe_first ? "; the probe before it: " + std::to_string(probe_samples) + " samples" : "";
    std::printf("intruder: samples %zu matched_writers %zu (%s, domain %d; per topic samples/writers:%s%s)\n", c.samples,
                c.writers, vendor.c_str(), domain, c.detail.c_str(), probe_text.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "intruder: %s\n", e.what());
    return 1;
  }
}
