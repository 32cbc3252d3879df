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
//                 every step topic has a writer; until then it takes everything. A Cyclone DDS
//                 0.10 reader whose keep-all history is full holds its process's receive thread
//                 (deliver_locally_one retries every 1 ms until there is room), so a reader slow
//                 from its start stops discovering: the writers of participants that came after
//                 its history filled were never matched (distributed.outside_readers.mixed,
//                 "slow reader never matched the step writers", a clean-clone CI run).
// --history N     its step-topic readers keep at most N samples not taken (default: 100,000).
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

}  // namespace

int main(int argc, char** argv) {
  try {
    int domain = -1;
    std::string vendor = "fastdds";
    double seconds = 5.0;
    bool status_only = false;
    double take_every_s = 0.0;
    rovercosim::transport::DdsOptions options = rovercosim::transport::ddsOptionsFromEnvironment();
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
    std::signal(SIGTERM, onStop);
    std::signal(SIGINT, onStop);
    auto t = rovercosim::transport::makeTransport(vendor, domain, options);
#define ROVERCOSIM_TAP(Type)              \
  std::optional<Tap<Type>> tap_##Type; \
  if (!status_only || std::string(#Type) == "NodeStatus") tap_##Type.emplace(*t);
    ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_TAP)
#undef ROVERCOSIM_TAP
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    bool said_matched = false;
    while (Clock::now() < until && !g_stop.load()) {
      // Slow only once it matched the step writers (see --take-every).
      const auto pace = said_matched ? take_every : Clock::duration::zero();
      // A slow reader leaves samples unread, so waiting for data would return at once.
      if (pace == Clock::duration::zero()) tap_NodeStatus->reader->waitForData(20ms);
      else std::this_thread::sleep_for(10ms);
#define ROVERCOSIM_DRAIN(Type) \
  if (tap_##Type) tap_##Type->drain(pace);
      ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_DRAIN)
#undef ROVERCOSIM_DRAIN
      // Once, when every step topic has a writer: the tests stop a reader only after that.
      const auto has_writer = [](const auto& tap) { return tap && tap->max_writers > 0; };
      if (!said_matched && has_writer(tap_WheelKinematics) && has_writer(tap_WheelContacts) &&
          has_writer(tap_SensorReadings) && has_writer(tap_ActuatorCommands)) {
        said_matched = true;
        std::printf("intruder: matched the step writers\n");
        std::fflush(stdout);
      }
    }
    std::size_t samples = 0, writers = 0;
    std::string detail;
#define ROVERCOSIM_SUM(Type)                                                                            \
  if (tap_##Type) {                                                                                     \
    samples += tap_##Type->samples;                                                                     \
    writers += tap_##Type->max_writers;                                                                 \
    detail += std::string(" ") + #Type + "=" + std::to_string(tap_##Type->samples) + "/" +              \
              std::to_string(tap_##Type->max_writers);                                                  \
  }
    ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_SUM)
#undef ROVERCOSIM_SUM
    std::printf("intruder: samples %zu matched_writers %zu (%s, domain %d; per topic samples/writers:%s)\n", samples,
                writers, vendor.c_str(), domain, detail.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "intruder: %s\n", e.what());
    return 1;
  }
}
