// Sweep scaling: `rovercosim sweep` of N runs (slope angle values) with 1 worker and with 2,
// alternated over rounds so both see the same machine; prints wall times and the speed-up.
// Plain printed numbers, not a test.
//
//   bench_sweep [--runs N] [--rounds R] [--duration S]   (default: 8 runs, 2 rounds, 4 s simulated)
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_util.hpp"

namespace {

/// Wall time of one sweep with `jobs` workers (s); throws if it fails.
double sweepSeconds(const std::filesystem::path& work, const std::string& scenario, int runs, int jobs) {
  const auto out = work / ("jobs" + std::to_string(jobs));
  std::filesystem::remove_all(out);
  const std::string values = "10:" + std::to_string(10 + runs - 1) + ":1";  // slope angles, deg
  const std::string cmd = std::string(ROVERCOSIM_EXE) + " sweep " + scenario + " --param slope_deg --values " + values +
                          " --jobs " + std::to_string(jobs) + " --out " + out.string() + " >" +
                          (work / "sweep.log").string() + " 2>&1";
  const auto start = std::chrono::steady_clock::now();
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("sweep failed: see " + (work / "sweep.log").string());
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    int runs = 8, rounds = 2;
    double duration_s = 4.0;
    rovercosim::bench::parseFlags(argc, argv, "bench_sweep [--runs N] [--rounds R] [--duration S]",
                      [&](const std::string& flag, const std::string& value) {
                        if (flag == "--runs") runs = std::stoi(value);
                        else if (flag == "--rounds") rounds = std::stoi(value);
                        else if (flag == "--duration") duration_s = std::stod(value);
                        else return false;
                        return true;
                      });
    if (runs < 2 || rounds < 1 || !(duration_s > 1.0)) {
      throw std::invalid_argument("--runs must be >= 2, --rounds >= 1, --duration > 1 s");
    }
    const auto work = std::filesystem::temp_directory_path() / ("rovercosim-bench-sweep-" + std::to_string(getpid()));
    std::filesystem::create_directories(work);
    nlohmann::json j = nlohmann::json::parse(std::ifstream(std::string(ROVERCOSIM_SCENARIOS) + "/slope-climb-case2.json"));
    j["duration_s"] = duration_s;
    j["steady_state"] = {{"start_s", duration_s / 2}, {"end_s", duration_s}};
    const std::string scenario = (work / "scenario.json").string();
    std::ofstream(scenario) << j.dump();
    std::printf("# sweep of %d monolithic runs (slope-climb-case2, %.1f s simulated, MCAP and plots on), %d rounds\n",
                runs, duration_s, rounds);
    std::vector<double> one, two;
    for (int r = 0; r < rounds; ++r) {
      one.push_back(sweepSeconds(work, scenario, runs, 1));
      two.push_back(sweepSeconds(work, scenario, runs, 2));
      std::printf("round %d: 1 worker %.2f s, 2 workers %.2f s\n", r, one.back(), two.back());
      std::fflush(stdout);
    }
    const double best_one = *std::min_element(one.begin(), one.end());
    const double best_two = *std::min_element(two.begin(), two.end());
    std::printf("sweep runs=%d one_worker_s=%.2f two_workers_s=%.2f speedup=%.2f (aim >= 1.80; best of %d rounds each)\n",
                runs, best_one, best_two, best_one / best_two, rounds);
    std::filesystem::remove_all(work);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sweep: %s\n", e.what());
    return 1;
  }
}
