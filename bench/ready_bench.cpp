// Time to ready of a distributed run, plain and under DDS Security, side by side in one run
// (issue 28): how long the coordinator waits from its start until every role is matched and ready
// (discovery, and under security the authentication handshakes and key exchange), and how often a
// node had to join again (`rejoins`). Each round makes one short run per vendor and setting, in
// turn, with the real launcher (`rovercosim run`); the credentials come from security/make_pki.sh.
// Plain printed numbers, not a test.
//
//   bench_ready [--rounds N] [--dds fastdds,cyclonedds]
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
#include <vector>

#include "bench_util.hpp"

namespace fs = std::filesystem;

namespace {

/// Runs a command through the shell; its exit status.
int shell(const std::string& cmd) {
  int status = 0;
  rovercosim::bench::commandOutput(cmd, status);
  return status;
}

/// One run's result.json: (ready_s, rejoins, completed).
struct Ready {
  double ready_s = 0.0;
  double rejoins = 0.0;
  bool completed = false;
};

Ready readResult(const fs::path& out) {
  std::ifstream in(out / "result.json");
  if (!in) throw std::runtime_error((out / "result.json").string() + ": missing");
  const nlohmann::json j = nlohmann::json::parse(in);
  return {j.value("ready_s", 0.0), static_cast<double>(j.value("rejoins", 0)), j.value("status", "") == "completed"};
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) out.push_back(part);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    int rounds = 5;
    std::vector<std::string> vendors = {"fastdds", "cyclonedds"};
    rovercosim::bench::parseFlags(argc, argv, "bench_ready [--rounds N] [--dds fastdds,cyclonedds]",
                      [&](const std::string& flag, const std::string& value) {
                        if (flag == "--rounds") rounds = std::stoi(value);
                        else if (flag == "--dds") vendors = split(value);
                        else return false;
                        return true;
                      });
    if (rounds < 1) throw std::invalid_argument("--rounds must be at least 1");
    const fs::path work = fs::temp_directory_path() / ("rovercosim-bench-ready-" + std::to_string(::getpid()));
    fs::create_directories(work);
    if (shell("bash '" ROVERCOSIM_MAKE_PKI "' '" + (work / "pki").string() + "' --days 2 >/dev/null 2>&1") != 0) {
      throw std::runtime_error("security/make_pki.sh failed");
    }
    // A short run: what is measured is the time before START.
    nlohmann::json j = nlohmann::json::parse(std::ifstream(ROVERCOSIM_SCENARIOS "/flat-settle.json"));
    j["duration_s"] = 0.5;
    j["settle_s"] = 0.2;
    j["steady_state"] = {{"start_s", 0.3}, {"end_s", 0.5}};
    const std::string scenario = (work / "scenario.json").string();
    std::ofstream(scenario) << j.dump();

    std::printf("# time to ready (coordinator start -> START), s, and rejoins; %d rounds, plain and secure in turn\n",
                rounds);
    std::map<std::string, std::vector<double>> ready, rejoins;
    int failed = 0;
    bool keep = false;
    for (int r = 1; r <= rounds; ++r) {
      for (const std::string& v : vendors) {
        for (const bool secure : {false, true}) {
          const std::string key = v + (secure ? " secure" : " plain");
          const fs::path out = work / ("run-" + std::to_string(r) + "-" + v + (secure ? "-secure" : "-plain"));
          const std::string env = secure ? "ROVERCOSIM_SECURITY_DIR='" + (work / "pki").string() + "' " : "";
          const int status = shell(env + "'" ROVERCOSIM_EXE "' run '" + scenario + "' --mode distributed --dds " + v +
                                   " --no-csv --out '" + out.string() + "' >'" + out.string() + ".log' 2>&1");
          const Ready got = readResult(out);
          if (status != 0 || !got.completed) ++failed;
          if (got.rejoins > 0) keep = true;  // the log says which participants did not pair
          ready[key].push_back(got.ready_s);
          rejoins[key].push_back(got.rejoins);
          std::printf("round %d %-18s ready %6.2f s  rejoins %.0f%s\n", r, key.c_str(), got.ready_s, got.rejoins,
                      got.completed ? "" : "  (not completed)");
          std::fflush(stdout);
        }
      }
    }
    std::printf("# %-18s %8s %8s %8s %8s\n", "", "median", "max", "rejoins", "x plain");
    for (const std::string& v : vendors) {
      const double plain = rovercosim::bench::median(ready[v + " plain"]);
      for (const bool secure : {false, true}) {
        const std::string key = v + (secure ? " secure" : " plain");
        const auto& x = ready[key];
        double total_rejoins = 0.0;
        for (double n : rejoins[key]) total_rejoins += n;
        const double med = rovercosim::bench::median(x);
        std::printf("  %-18s %8.2f %8.2f %8.0f %8.2f\n", key.c_str(), med, *std::max_element(x.begin(), x.end()),
                    total_rejoins, plain > 0.0 ? med / plain : 0.0);
      }
    }
    if (failed > 0) std::printf("# %d run(s) did not complete (logs in %s)\n", failed, work.c_str());
    else if (keep) std::printf("# some nodes joined again: the runs' logs are in %s\n", work.c_str());
    else fs::remove_all(work);
    return failed > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_ready: %s\n", e.what());
    return 2;
  }
}
