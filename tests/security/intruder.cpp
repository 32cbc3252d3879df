// An eavesdropper for the DDS Security tests: joins a run's domain with whatever credentials
// its environment gives it (none, or another CA's via FASTRTPS_DEFAULT_PROFILES_FILE /
// CYCLONEDDS_URI), subscribes to every topic of the run for a while and prints how many
// samples it got and how many writers it matched. In a secure run both must be 0; in a plain
// run (the control case) it receives the run's heartbeats and step data.
//
//   security_intruder --domain N --dds fastdds|cyclonedds [--seconds S] [--status-only]
//
// --status-only taps NodeStatus alone (keep-last): the control case uses it, because a reliable
// reader of the keep-all step topics that cannot keep up throttles a real-time run for longer
// than it lives (docs/NOTES.md).
#include <chrono>
#include <optional>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "rovercosim/transport/factory.hpp"

using namespace std::chrono_literals;
using namespace rovercosim::messages;
using namespace rovercosim::transport;
using Clock = std::chrono::steady_clock;

namespace {

/// One topic's reader and what came through it.
template <class T> struct Tap {
  std::unique_ptr<Reader<T>> reader;
  std::size_t samples = 0;
  std::size_t max_writers = 0;
  explicit Tap(Transport& t) : reader(t.reader<T>()) {}
  void drain() {
    T sample;
    while (reader->take(sample)) ++samples;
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
      else throw std::invalid_argument("unknown option " + flag);
    }
    if (!(seconds > 0.0 && seconds <= 600.0)) throw std::invalid_argument("--seconds must be in (0, 600]");
    auto t = rovercosim::transport::makeTransport(vendor, domain);
#define ROVERCOSIM_TAP(Type)              \
  std::optional<Tap<Type>> tap_##Type; \
  if (!status_only || std::string(#Type) == "NodeStatus") tap_##Type.emplace(*t);
    ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_TAP)
#undef ROVERCOSIM_TAP
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    while (Clock::now() < until) {
      tap_NodeStatus->reader->waitForData(20ms);
#define ROVERCOSIM_DRAIN(Type) \
  if (tap_##Type) tap_##Type->drain();
      ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_DRAIN)
#undef ROVERCOSIM_DRAIN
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
