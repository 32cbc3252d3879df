// ddsperf ping/pong runner (see ddsperf_baseline.hpp).
#include "ddsperf_baseline.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <regex>
#include <utility>
#include <vector>

#include "bench_util.hpp"
#include "rovercosim/runtime/process.hpp"

namespace rovercosim::bench {
namespace {

/// ddsperf reports half the round trip ("latency" = (now - ping's source timestamp) / 2 in its
/// process_pong, checked: mean x 2 x cnt ~ 1 s), ours is the whole one.
constexpr double kRoundTripPerReported = 2.0;

/// Parses ddsperf ping's per-second lines, e.g.
///   [123] 3.000  host:456 size 1104 mean 50.2us min 14.0us 50% 17.2us 90% 51.6us 99% 1322.0us max 4195.5us cnt 9948
/// skipping the first (it contains discovery and warm-up); times converted to round trips.
DdsperfResult parse(const std::string& output, int seconds) {
  static const std::regex line(R"(size \d+ mean [0-9.]+us min [0-9.]+us 50% ([0-9.]+)us 90% [0-9.]+us 99% ([0-9.]+)us max ([0-9.]+)us cnt (\d+))");
  std::vector<double> medians, p99s;
  DdsperfResult result;
  double count = 0.0;
  bool first = true;
  for (auto it = std::sregex_iterator(output.begin(), output.end(), line); it != std::sregex_iterator(); ++it) {
    if (std::exchange(first, false)) continue;
    medians.push_back(kRoundTripPerReported * std::stod((*it)[1]));
    p99s.push_back(kRoundTripPerReported * std::stod((*it)[2]));
    result.max_us = std::max(result.max_us, kRoundTripPerReported * std::stod((*it)[3]));
    count += std::stod((*it)[4]);
  }
  if (medians.empty()) {
    result.error = "no per-second report from ddsperf ping";
    return result;
  }
  result.ok = true;
  result.median_us = median(medians);
  result.p99_us = median(p99s);
  result.intervals = static_cast<int>(medians.size());
  result.round_trips_per_s = count / std::max(1, seconds - 1);
  return result;
}

}  // namespace

DdsperfResult runDdsperf(int domain, std::size_t size, int seconds, const std::string& mode) {
  if (::access("/usr/bin/ddsperf", X_OK) != 0) return {false, "/usr/bin/ddsperf not found (package cyclonedds-tools)"};
  const std::string id = std::to_string(domain);
  runtime::ChildSpec pong;
  pong.argv = {"/usr/bin/ddsperf", "-D", std::to_string(seconds + 10), "-i", id, "pong", mode};
  pong.stdout_path = "/dev/null";
  pong.die_with_parent = true;
  const pid_t child = runtime::spawnProcess(pong);
  const std::string ping = "/usr/bin/ddsperf -D " + std::to_string(seconds) + " -i " + id + " ping size " +
                           std::to_string(size) + " " + mode + " 2>&1";
  int status = 0;  // ddsperf's own exit code says nothing the parse does not
  const std::string output = commandOutput(ping, status);
  ::kill(child, SIGTERM);
  ::waitpid(child, nullptr, 0);
  return parse(output, seconds);
}

}  // namespace rovercosim::bench
