// Distributed vs monolithic throughput, in one run on one machine (docs/product.md §8): monolithic
// steps/s in this process; distributed steps/s for fastdds, cyclonedds and mixed (the real
// launcher, `rovercosim run --mode distributed`, five processes; steps/s from START to the
// plant's last step as the coordinator measures it); the DDS round trip between two processes
// per vendor (bench_dds_roundtrip, run here); the ratios. Plain printed numbers, not a test.
//
//   bench_distributed [--scenario FILE] [--duration S] [--roundtrips N]
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "bench_util.hpp"
#include "rovercosim/runtime/runner.hpp"

namespace {

/// Runs a command, returns its standard output; throws on a non-zero exit.
std::string capture(const std::string& cmd) {
  int status = 0;
  std::string out = rovercosim::bench::commandOutput(cmd, status);
  if (status != 0) throw std::runtime_error(cmd + " failed (status " + std::to_string(status) + ")");
  return out;
}

/// Monolithic steps/s of the scenario in this process, the best of three: the first run pays
/// cold caches, and a faster compute makes the bound below stricter.
double monolithicStepsPerSecond(const std::string& scen) {
  auto setup = rovercosim::runtime::setupFromScenarioFile(scen);
  setup.run_id = 1;
  rovercosim::runtime::RunOutcome mono;
  double mono_sps = 0.0;
  for (int rep = 0; rep < 3; ++rep) {
    rovercosim::runtime::RunOutcome run = rovercosim::runtime::runMonolithic(setup, {});
    const double sps = static_cast<double>(run.steps) / run.wall_time_s;
    if (sps > mono_sps) {
      mono_sps = sps;
      mono = std::move(run);
    }
  }
  std::printf("monolithic steps=%llu wall_s=%.3f steps_per_s=%.0f\n", static_cast<unsigned long long>(mono.steps),
              mono.wall_time_s, mono_sps);
  std::fflush(stdout);
  return mono_sps;
}

/// Median round trip per case of bench_dds_roundtrip [us], run now; prints its lines.
std::map<std::string, double> roundTrips(int roundtrips) {
  std::map<std::string, double> rt_us;
  std::istringstream rt(capture(std::string(ROVERCOSIM_ROUNDTRIP_EXE) + " --count " + std::to_string(roundtrips) +
                                " --warmup 500"));
  std::printf("# DDS round trip (bench_dds_roundtrip, %d round trips): case median_us p99_us\n", roundtrips);
  for (std::string line; std::getline(rt, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    std::string name, ping, echo;
    double median = 0, p99 = 0;
    f >> name >> ping >> echo >> median >> p99;
    if (name == "ratio" || name == "ratio-round") {  // ours over a vendor baseline: shown as printed
      std::printf("roundtrip %s\n", line.c_str());
      continue;
    }
    rt_us[name] = median;
    std::printf("roundtrip %s median_us=%.1f p99_us=%.1f\n", name.c_str(), median, p99);
  }
  std::fflush(stdout);
  return rt_us;
}

/// One distributed run with `dds` (the real launcher) and its line of numbers against the bound.
void distributedCase(const std::string& dds, const std::string& scen, const std::filesystem::path& work,
                     std::map<std::string, double>& rt_us, double mono_sps) {
  const double compute_us = 1e6 / mono_sps;
  const auto out = work / dds;
  const std::string cmd = std::string(ROVERCOSIM_EXE) + " run " + scen + " --mode distributed --dds " + dds +
                          " --no-csv --out " + out.string() + " 2>" + (work / (dds + ".log")).string();
  if (std::system(cmd.c_str()) != 0) {
    std::printf("distributed %s FAILED (see %s)\n", dds.c_str(), (work / (dds + ".log")).c_str());
    return;
  }
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  const double sps = s.at("steps_per_s").get<double>();
  const double us = 1e6 / sps;
  const double rtt = rt_us.count(dds) ? rt_us[dds] : 0.0;
  const double bound = rtt > 0 ? 1e6 / (rtt + compute_us) : 0.0;
  std::printf("distributed %s steps=%llu steps_per_s=%.0f us_per_step=%.1f roundtrip_median_us=%.1f "
              "step_over_roundtrip=%.2f distributed_over_monolithic=%.3f bound_steps_per_s=%.0f over_bound=%.2f "
              "aim=%.1f compute_us=%.1f transport_us=%.1f waiting_us=%.1f\n",
              dds.c_str(), static_cast<unsigned long long>(s.at("steps").get<std::uint64_t>()), sps, us, rtt,
              rtt > 0 ? us / rtt : 0.0, sps / mono_sps, bound, bound > 0 ? sps / bound : 0.0,
              dds == "cyclonedds" ? 0.6 : 0.5, compute_us, rtt, std::max(0.0, us - compute_us - rtt));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string scenario = std::string(ROVERCOSIM_SCENARIOS) + "/slope-climb-case2.json";
    double duration_s = 10.0;
    int roundtrips = 5000;
    rovercosim::bench::parseFlags(argc, argv, "bench_distributed [--scenario FILE] [--duration S] [--roundtrips N]",
                      [&](const std::string& flag, const std::string& value) {
                        if (flag == "--scenario") scenario = value;
                        else if (flag == "--duration") duration_s = std::stod(value);
                        else if (flag == "--roundtrips") roundtrips = std::stoi(value);
                        else return false;
                        return true;
                      });
    const auto work = std::filesystem::temp_directory_path() / ("rovercosim-bench-dist-" + std::to_string(::getpid()));
    std::filesystem::create_directories(work);
    // The scenario with the benchmark's duration (steady window inside it).
    nlohmann::json j = nlohmann::json::parse(std::ifstream(scenario));
    j["duration_s"] = duration_s;
    j["steady_state"] = {{"start_s", duration_s / 2}, {"end_s", duration_s}};
    const auto scen = (work / "scenario.json").string();
    std::ofstream(scen) << j.dump();

    std::printf("# distributed co-simulation benchmark: %s, %.1f s simulated at dt from the scenario\n", scenario.c_str(),
                duration_s);
    const double mono_sps = monolithicStepsPerSecond(scen);
    std::map<std::string, double> rt_us = roundTrips(roundtrips);  // same run, same machine

    // The lower bound of a lock-step step is one round trip (plant -> terrain -> plant) plus the
    // compute of one step (the monolithic step): bound = 1 / (round trip + monolithic step).
    // The step's time splits into that compute, that round trip and the rest (waiting: the
    // other messages, the other processes on the same cores).
    std::printf("# case steps steps_per_s us_per_step roundtrip_median_us step_over_roundtrip distributed_over_monolithic"
                " bound_steps_per_s over_bound aim compute_us transport_us waiting_us\n");
    for (const std::string dds : {"fastdds", "cyclonedds", "mixed"}) distributedCase(dds, scen, work, rt_us, mono_sps);
    std::filesystem::remove_all(work);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_distributed: %s\n", e.what());
    return 1;
  }
}
