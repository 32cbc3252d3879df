// Does a stopped peer stall a writer in another process (issue 28, the "shared silence")? For Fast
// DDS with and without its shared-memory transport, and for Cyclone DDS, side by side in one run:
// a writer process publishes WheelContacts and NodeStatus every 0.2 ms to two reader processes;
// one reader is SIGSTOPped for --hold seconds and continued, --cycles times, at random moments.
// Printed per setting: writes, writes that took over 20 ms, the longest write. A reader stopped
// while it holds its shared-memory port's lock stalls every push to it (Fast DDS 2.9: for the
// whole stop, up to its 1 s lock timeout and again): docs/distributed.md, "Shared memory".
// Plain printed numbers, not a test.
//
//   bench_stopped_peer [--cycles N] [--hold S] [--domain D]
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <algorithm>
#include <cstdio>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bench_util.hpp"
#include "rovercosim/transport/domain_id.hpp"
#include "rovercosim/transport/factory.hpp"

namespace {

using namespace std::chrono;
namespace rt = rovercosim::transport;

struct Setting {
  const char* name;
  const char* vendor;
  bool shared_memory;
};

/// A reader process: takes everything until `seconds` passed.
[[noreturn]] void readerProcess(const Setting& s, int domain, double seconds) {
  try {
    rt::DdsOptions o = rt::ddsOptionsFromEnvironment();
    o.fastdds_shared_memory = s.shared_memory;
    auto t = rt::makeTransport(s.vendor, domain, o);
    auto contacts = t->reader<rovercosim::messages::WheelContacts>();
    auto status = t->reader<rovercosim::messages::NodeStatus>();
    rovercosim::messages::WheelContacts c;
    rovercosim::messages::NodeStatus n;
    for (const auto end = steady_clock::now() + duration<double>(seconds); steady_clock::now() < end;) {
      contacts->waitForData(milliseconds(5));
      while (contacts->take(c)) {
      }
      while (status->take(n)) {
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "reader: %s\n", e.what());
  }
  std::_Exit(0);
}

struct Result {
  long writes = 0, slow = 0;
  double worst_s = 0.0;
};

Result measure(const Setting& s, int domain, int cycles, double hold_s, std::mt19937& random) {
  const double total_s = cycles * (hold_s + 0.1) + 6.0;
  std::vector<pid_t> readers;
  for (int i = 0; i < 2; ++i) {
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) readerProcess(s, domain, total_s + 2.0);
    readers.push_back(pid);
  }
  rt::DdsOptions o = rt::ddsOptionsFromEnvironment();
  o.fastdds_shared_memory = s.shared_memory;
  auto t = rt::makeTransport(s.vendor, domain, o);
  auto contacts = t->writer<rovercosim::messages::WheelContacts>();
  auto status = t->writer<rovercosim::messages::NodeStatus>();
  for (const auto until = steady_clock::now() + seconds(10); contacts->matchedReaders() < 2 && steady_clock::now() < until;) {
    std::this_thread::sleep_for(milliseconds(10));
  }
  Result r;
  std::thread stopper([&] {
    std::this_thread::sleep_for(seconds(1));
    std::uniform_int_distribution<int> pause_ms(10, 90);
    for (int i = 0; i < cycles; ++i) {
      std::this_thread::sleep_for(milliseconds(pause_ms(random)));
      ::kill(readers[0], SIGSTOP);
      std::this_thread::sleep_for(duration<double>(hold_s));
      ::kill(readers[0], SIGCONT);
    }
  });
  rovercosim::messages::WheelContacts c;
  rovercosim::messages::NodeStatus n;
  const auto end = steady_clock::now() + duration<double>(cycles * (hold_s + 0.1) + 2.0);
  while (steady_clock::now() < end) {
    const auto a = steady_clock::now();
    contacts->write(c);
    status->write(n);
    const double d = duration<double>(steady_clock::now() - a).count();
    ++r.writes;
    if (d > 0.020) ++r.slow;
    r.worst_s = std::max(r.worst_s, d);
    std::this_thread::sleep_for(microseconds(200));
  }
  stopper.join();
  for (pid_t p : readers) {
    ::kill(p, SIGCONT);
    ::kill(p, SIGKILL);
    ::waitpid(p, nullptr, 0);
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    int cycles = 40;
    double hold_s = 0.3;
    int domain = -1;
    rovercosim::bench::parseFlags(argc, argv, "bench_stopped_peer [--cycles N] [--hold S] [--domain D]",
                      [&](const std::string& flag, const std::string& value) {
                        if (flag == "--cycles") cycles = std::stoi(value);
                        else if (flag == "--hold") hold_s = std::stod(value);
                        else if (flag == "--domain") domain = std::stoi(value);
                        else return false;
                        return true;
                      });
    if (cycles < 1 || !(hold_s > 0.0 && hold_s <= 5.0)) throw std::invalid_argument("--cycles >= 1, --hold in (0, 5] s");
    std::optional<rt::DomainLock> lock;
    if (domain < 0) {
      lock.emplace();
      domain = lock->id();
    }
    std::mt19937 random(28);
    std::printf("# a reader SIGSTOPped for %.2f s, %d times, beside a writer of WheelContacts + NodeStatus every 0.2 ms "
                "(domain %d)\n# setting                    writes  over_20ms  longest_s\n",
                hold_s, cycles, domain);
    for (const Setting& s : {Setting{"fastdds, shared memory", "fastdds", true}, Setting{"fastdds, UDP", "fastdds", false},
                             Setting{"cyclonedds", "cyclonedds", false}}) {
      const Result r = measure(s, domain, cycles, hold_s, random);
      std::printf("  %-24s %8ld %10ld %10.3f\n", s.name, r.writes, r.slow, r.worst_s);
      std::fflush(stdout);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_stopped_peer: %s\n", e.what());
    return 1;
  }
}
