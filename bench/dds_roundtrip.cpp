// DDS round trip between two processes: the ping side writes WheelKinematics of step k, the
// echo side (this binary re-executed with --echo) answers WheelContacts of step k, as terrain
// answers plant in a distributed run. Prints median / p99 round trip (µs) and round trips per
// second for fastdds, cyclonedds and mixed (ping on Fast DDS, echo on Cyclone DDS, and back),
// and, in the same run, the vendors' own at the same payload: ddsperf ping/pong (listener and
// waitset mode) and a raw Fast DDS ping/pong (fastdds_pingpong.hpp); then the ratios
// ours/baseline (issue 14's targets: cyclonedds <= 1.5 x ddsperf; fastdds, mixed and
// mixed-reverse <= 2 x the raw Fast DDS one). Not a test: it prints numbers.
//
//   bench_dds_roundtrip [--count N] [--warmup N] [--only fastdds|cyclonedds|mixed|mixed-reverse]
//                       [--baselines 0|1] [--ddsperf-seconds S] [--rounds N]
#include <sys/wait.h>
#include <csignal>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bench_util.hpp"
#include "ddsperf_baseline.hpp"
#include "fastdds_pingpong.hpp"
#include "rovercosim/runtime/process.hpp"
#include "rovercosim/transport/domain_id.hpp"
#include "rovercosim/transport/factory.hpp"

namespace {

using namespace std::chrono_literals;
using rovercosim::messages::WheelContacts;
using rovercosim::messages::WheelKinematics;
using Clock = std::chrono::steady_clock;

/// Step value that tells the echo side to exit.
constexpr std::uint64_t kStopStep = ~std::uint64_t{0};

template <class W, class R> bool waitMatched(const W& writer, const R& reader, std::chrono::seconds limit) {
  const auto deadline = Clock::now() + limit;
  while (Clock::now() < deadline) {
    if (writer.matchedReaders() > 0 && reader.matchedWriters() > 0) return true;
    std::this_thread::sleep_for(5ms);
  }
  return false;
}

/// Echo side: answers every WheelKinematics with the WheelContacts of the same step.
int runEcho(const std::string& vendor, int domain) {
  auto transport = rovercosim::transport::makeTransport(vendor, domain);
  auto reader = transport->reader<WheelKinematics>();
  auto writer = transport->writer<WheelContacts>();
  if (!waitMatched(*writer, *reader, 30s)) {
    std::fprintf(stderr, "echo (%s): no match on domain %d\n", vendor.c_str(), domain);
    return 1;
  }
  WheelKinematics in;
  WheelContacts out;
  for (;;) {
    if (!reader->waitForData(30s)) return 1;  // ping side gone
    while (reader->take(in)) {
      if (in.step == kStopStep) return 0;
      out.run_id = in.run_id;
      out.step = in.step;
      out.time_s = in.time_s;
      out.sinkage_m = in.sinkage_m;
      writer->write(out);
    }
  }
}

struct Result {
  double median_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
  double above_1ms = 0.0;  ///< fraction of round trips slower than 1 ms
  double round_trips_per_s = 0.0;
};

/// Statistics of measured round trips (µs) that took `total_s` in all.
Result summarize(std::vector<double> samples_us, double total_s) {
  std::sort(samples_us.begin(), samples_us.end());
  Result result;
  result.median_us = samples_us[samples_us.size() / 2];
  result.p99_us = samples_us[std::min(samples_us.size() - 1, samples_us.size() * 99 / 100)];
  result.max_us = samples_us.back();
  result.above_1ms = static_cast<double>(std::count_if(samples_us.begin(), samples_us.end(), [](double us) { return us > 1000.0; })) /
                     static_cast<double>(samples_us.size());
  result.round_trips_per_s = static_cast<double>(samples_us.size()) / total_s;
  return result;
}

/// Ping side against an echo process on `echo_vendor`.
Result pingAgainst(pid_t child, const std::string& ping_vendor, int domain, int warmup, int count);

/// Echo vendor of the raw Fast DDS baseline (`--echo fastdds-raw DOMAIN`).
constexpr const char* kRawFastDds = "fastdds-raw";

/// Starts the echo process on `echo_vendor` and measures against it; the child never outlives
/// a failure.
Result runPing(const std::string& self, const std::string& ping_vendor, const std::string& echo_vendor, int domain,
               int warmup, int count) {
  rovercosim::runtime::ChildSpec spec;
  spec.argv = {self, "--echo", echo_vendor, std::to_string(domain)};
  spec.die_with_parent = true;
  const pid_t child = rovercosim::runtime::spawnProcess(spec);
  try {
    if (echo_vendor != kRawFastDds) return pingAgainst(child, ping_vendor, domain, warmup, count);
    // The listener times each round trip itself; the total is their sum.
    std::vector<double> samples = rovercosim::bench::runFastDdsRawPing(child, domain, warmup, count);
    double total_us = 0.0;
    for (const double us : samples) total_us += us;
    return summarize(std::move(samples), total_us * 1e-6);
  } catch (...) {
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    throw;
  }
}

Result pingAgainst(pid_t child, const std::string& ping_vendor, int domain, int warmup, int count) {
  auto transport = rovercosim::transport::makeTransport(ping_vendor, domain);
  auto writer = transport->writer<WheelKinematics>();
  auto reader = transport->reader<WheelContacts>();
  if (!waitMatched(*writer, *reader, 30s)) throw std::runtime_error("ping: no match on domain " + std::to_string(domain));
  WheelKinematics out;
  out.run_id = static_cast<std::uint64_t>(getpid());
  WheelContacts in;
  // Handshake: our writer seeing the echo's reader does not mean that reader has matched our
  // writer yet, and a volatile reader drops what was written before it matched. Repeat step 0
  // until it is answered (extra answers of step 0 are ignored below).
  out.step = 0;
  for (bool answered = false; !answered;) {
    writer->write(out);
    if (reader->waitForData(100ms)) {
      while (reader->take(in)) answered = answered || in.step == 0;
    }
    if (!answered && waitpid(child, nullptr, WNOHANG) == child) throw std::runtime_error("echo side exited");
  }
  std::vector<double> samples_us;
  samples_us.reserve(static_cast<std::size_t>(count));
  Clock::time_point measured_start;
  for (int k = 1; k <= warmup + count; ++k) {
    if (k == warmup + 1) measured_start = Clock::now();
    out.step = static_cast<std::uint64_t>(k);
    out.time_s = 0.001 * k;
    const auto start = Clock::now();
    writer->write(out);
    bool answered = false;
    while (!answered) {
      if (!reader->waitForData(10s)) throw std::runtime_error("ping: no answer for step " + std::to_string(k));
      while (reader->take(in)) answered = answered || in.step == out.step;
    }
    if (k > warmup) samples_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  const double total_s = std::chrono::duration<double>(Clock::now() - measured_start).count();
  out.step = kStopStep;
  writer->write(out);
  int status = 0;
  waitpid(child, &status, 0);

  return summarize(std::move(samples_us), total_s);
}

/// One measured row: name, ping and echo side, result.
struct Row {
  std::string name;
  Result result;
};

void printRow(const std::string& name, const std::string& ping, const std::string& echo, const Result& r) {
  std::printf("%s %s %s %.1f %.1f %.1f %.4f %.0f\n", name.c_str(), ping.c_str(), echo.c_str(), r.median_us, r.p99_us,
              r.max_us, r.above_1ms, r.round_trips_per_s);
  std::fflush(stdout);
}

/// ddsperf ping/pong in `mode` at `size` bytes, printed as a row ("-": ddsperf does not say).
bool runDdsperfRow(const std::string& mode, std::size_t size, int seconds, std::vector<Row>& rows) {
  const rovercosim::transport::DomainLock domain;
  const auto d = rovercosim::bench::runDdsperf(domain.id(), size, seconds, mode);
  if (!d.ok) {
    std::printf("# ddsperf-%s: %s\n", mode.c_str(), d.error.c_str());
    return false;
  }
  std::printf("ddsperf-%s ddsperf ddsperf %.1f %.1f %.1f - %.0f\n", mode.c_str(), d.median_us, d.p99_us, d.max_us,
              d.round_trips_per_s);
  std::fflush(stdout);
  rows.push_back({"ddsperf-" + mode, {d.median_us, d.p99_us, d.max_us, 0.0, d.round_trips_per_s}});
  return true;
}

/// Ours over a baseline in one round.
struct Ratio {
  std::string name;  ///< "CASE/BASELINE"
  double median = 0.0;
  double p99 = 0.0;
  double limit = 0.0;  ///< issue 14's target for the median ratio
};

/// Ratios ours/baseline for every pair measured in `rows`.
std::vector<Ratio> ratiosOf(const std::vector<Row>& rows) {
  struct Target {
    const char* ours;
    const char* baseline;
    double limit;  // issue 14: <= 1.5 x ddsperf, <= 2 x the Fast DDS equivalent
  };
  const Target targets[] = {{"cyclonedds", "ddsperf-listener", 1.5}, {"cyclonedds", "ddsperf-waitset", 1.5},
                            {"fastdds", kRawFastDds, 2.0},           {"mixed", kRawFastDds, 2.0},
                            {"mixed-reverse", kRawFastDds, 2.0}};
  const auto find = [&rows](const std::string& name) -> const Result* {
    for (const auto& row : rows) if (row.name == name) return &row.result;
    return nullptr;
  };
  std::vector<Ratio> ratios;
  for (const auto& t : targets) {
    const Result* ours = find(t.ours);
    const Result* base = find(t.baseline);
    if (ours == nullptr || base == nullptr) continue;
    ratios.push_back({std::string(t.ours) + "/" + t.baseline, ours->median_us / base->median_us,
                      ours->p99_us / base->p99_us, t.limit});
  }
  return ratios;
}

/// One "ratio" line per pair: the round's ratio with one round, else the median over the rounds
/// (each round measures ours next to its baseline, so the machine's drift cancels within it).
void printRatios(const std::vector<std::vector<Ratio>>& rounds) {
  std::printf("# ratio ours/baseline median_ratio p99_ratio target_median_ratio%s\n",
              rounds.size() > 1 ? " (median over rounds; per round: ratio-round)" : "");
  if (rounds.empty()) return;
  for (std::size_t r = 0; rounds.size() > 1 && r < rounds.size(); ++r) {
    for (const auto& ratio : rounds[r]) {
      std::printf("ratio-round %zu %s %.2f %.2f %.1f\n", r + 1, ratio.name.c_str(), ratio.median, ratio.p99, ratio.limit);
    }
  }
  for (std::size_t i = 0; i < rounds.front().size(); ++i) {
    std::vector<double> medians, p99s;
    for (const auto& round : rounds) {
      if (i >= round.size() || round[i].name != rounds.front()[i].name) continue;  // a baseline failed
      medians.push_back(round[i].median);
      p99s.push_back(round[i].p99);
    }
    std::printf("ratio %s %.2f %.2f %.1f\n", rounds.front()[i].name.c_str(), rovercosim::bench::median(medians),
                rovercosim::bench::median(p99s), rounds.front()[i].limit);
  }
}

struct Options {
  int count = 20000;
  int warmup = 1000;
  int rounds = 1;
  int ddsperf_seconds = 6;
  bool baselines = true;
  std::string only;
};

Options parseOptions(int argc, char** argv) {
  Options o;
  rovercosim::bench::parseFlags(argc, argv,
                    "bench_dds_roundtrip [--count N] [--warmup N] [--rounds R] [--only CASE] [--baselines 0|1] "
                    "[--ddsperf-seconds S]",
                    [&](const std::string& flag, const std::string& value) {
                      if (flag == "--count") o.count = std::stoi(value);
                      else if (flag == "--warmup") o.warmup = std::stoi(value);
                      else if (flag == "--rounds") o.rounds = std::stoi(value);
                      else if (flag == "--only") o.only = value;
                      else if (flag == "--baselines") o.baselines = std::stoi(value) != 0;
                      else if (flag == "--ddsperf-seconds") o.ddsperf_seconds = std::stoi(value);
                      else return false;
                      return true;
                    });
  if (o.count < 1 || o.warmup < 0 || o.rounds < 1 || o.ddsperf_seconds < 2) {
    throw std::invalid_argument("--count and --rounds must be >= 1, --warmup >= 0 and --ddsperf-seconds >= 2");
  }
  return o;
}

/// One round: every selected case next to its baseline, each on its own domain; prints rows.
std::vector<Row> runRound(const Options& o, const std::string& self, std::size_t ddsperf_size) {
  struct Case {
    const char* name;
    const char* ping;
    const char* echo;
  };
  // Each of ours next to its baseline, so that the machine's state drifts least between them.
  const Case cases[] = {{kRawFastDds, kRawFastDds, kRawFastDds},
                        {"fastdds", "fastdds", "fastdds"},
                        {"cyclonedds", "cyclonedds", "cyclonedds"},
                        {"mixed", "fastdds", "cyclonedds"},
                        {"mixed-reverse", "cyclonedds", "fastdds"}};
  std::vector<Row> rows;
  for (const auto& c : cases) {
    const bool baseline = std::string(c.name) == kRawFastDds;
    if (baseline ? !o.baselines || (!o.only.empty() && o.only != "fastdds" && o.only.rfind("mixed", 0) != 0)
                 : !o.only.empty() && o.only != c.name) {
      continue;
    }
    if (std::string(c.name) == "cyclonedds" && o.baselines) {
      for (const char* mode : {"listener", "waitset"}) runDdsperfRow(mode, ddsperf_size, o.ddsperf_seconds, rows);
    }
    // Own domain per case, held with a lock file so parallel runs and tests pick others.
    const rovercosim::transport::DomainLock domain;
    rows.push_back({c.name, runPing(self, c.ping, c.echo, domain.id(), o.warmup, o.count)});
    printRow(c.name, c.ping, c.echo, rows.back().result);
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc == 4 && std::string(argv[1]) == "--echo") {
      if (std::string(argv[2]) == kRawFastDds) return rovercosim::bench::runFastDdsRawEcho(std::stoi(argv[3]));
      return runEcho(argv[2], std::stoi(argv[3]));
    }
    const Options o = parseOptions(argc, argv);
    // The echo side is this very binary (real path, so `ps` shows its name).
    const std::string self = rovercosim::runtime::selfExecutable();
    const auto sizes = rovercosim::bench::serializedSizes();
    // ddsperf's KS sample has one size both ways; the mean carries as many bytes per round trip
    // as ours. Its "size" excludes the 4-byte encapsulation header ours include.
    const std::size_t ddsperf_size = (sizes.kinematics + sizes.contacts) / 2 - 4;
    std::printf("# DDS round trip WheelKinematics (%zu B serialised) -> WheelContacts (%zu B), 2 processes, %d round "
                "trips (+%d warm-up), %d round(s)\n",
                sizes.kinematics, sizes.contacts, o.count, o.warmup, o.rounds);
    std::printf("# baselines: %s (raw Fast DDS API, same types, answers from on_data_available); ddsperf ping/pong "
                "size %zu (the same bytes per round trip), %d s, per-second medians' median, doubled (ddsperf prints "
                "half the round trip)\n",
                kRawFastDds, ddsperf_size, o.ddsperf_seconds);
    const auto options = rovercosim::transport::ddsOptionsFromEnvironment();
    std::printf("# loopback_only=%d fastdds_shared_memory=%d (ROVERCOSIM_DDS_LOOPBACK, ROVERCOSIM_FASTDDS_SHM)\n",
                options.loopback_only ? 1 : 0, options.fastdds_shared_memory ? 1 : 0);
    std::printf("# case ping echo median_us p99_us max_us above_1ms_fraction round_trips_per_s\n");
    std::vector<std::vector<Ratio>> ratios;
    for (int r = 0; r < o.rounds; ++r) ratios.push_back(ratiosOf(runRound(o, self, ddsperf_size)));
    printRatios(ratios);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_dds_roundtrip: %s\n", e.what());
    return 1;
  }
}
