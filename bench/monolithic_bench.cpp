// Monolithic steps per second (all four nodes in one process over the in-memory transport):
// without recorders and with MCAP + CSV on, repetitions interleaved so both see the same
// machine; then run length (the scenario at 10 s and at 100 s simulated, recorders on: same
// steps/s, flat memory). Prints numbers and ratios; not a test.
//
//   bench_monolithic [SCENARIO.json] [--reps N] [--no-length] [--inline-recorders]
//   (default: slope-climb-case2, 5; --inline-recorders: recorders on the logger's thread, not
//   on a writer thread of their own)
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "rovercosim/runtime/recorders.hpp"
#include "rovercosim/runtime/run_setup.hpp"
#include "rovercosim/runtime/runner.hpp"

namespace {

using rovercosim::runtime::RunSetup;

/// Resident set size of this process now, MiB (/proc/self/statm).
double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

/// Samples the RSS when the run reaches given steps.
class RssProbe final : public rovercosim::logger::StepSink {
 public:
  explicit RssProbe(std::vector<std::uint64_t> at_steps, std::vector<double>& out) : at_(std::move(at_steps)), out_(out) {}
  void onStep(const rovercosim::logger::StepRecord& record) override {
    if (next_ < at_.size() && record.kinematics.step + 1 == at_[next_]) {
      out_.push_back(residentMiB());
      ++next_;
    }
  }

 private:
  std::vector<std::uint64_t> at_;
  std::vector<double>& out_;
  std::size_t next_ = 0;
};

struct Run {
  std::uint64_t steps = 0;
  double steps_per_s = 0.0;
};

/// Where the recorders run (RecorderOptions::writer_thread); set from the command line.
bool g_writer_thread = true;

/// One monolithic run; with `out_dir` non-empty, MCAP and CSV are written there (no plots, which
/// come after the run).
Run runOnce(const RunSetup& setup, const std::string& out_dir, rovercosim::runtime::RunOptions options = {}) {
  if (!out_dir.empty()) {
    std::filesystem::remove_all(out_dir);
    std::filesystem::create_directories(out_dir);
    rovercosim::runtime::RecorderOptions recorders;
    recorders.plots = false;
    recorders.writer_thread = g_writer_thread;
    auto sinks = rovercosim::runtime::makeRecorders(setup, out_dir, recorders);
    for (auto& s : sinks) options.sinks.push_back(std::move(s));
  }
  const rovercosim::runtime::RunOutcome out = rovercosim::runtime::runMonolithic(setup, std::move(options));
  if (!out.completed) throw std::runtime_error("run aborted: " + out.reason);
  return {out.steps, static_cast<double>(out.steps) / out.wall_time_s};
}

/// Throughput with and without recorders, interleaved.
void compareRecorders(const RunSetup& setup, int reps, const std::string& dir) {
  std::vector<double> bare, recorded;
  for (int rep = 0; rep < reps; ++rep) {
    const Run a = runOnce(setup, "");
    const Run b = runOnce(setup, dir);
    bare.push_back(a.steps_per_s);
    recorded.push_back(b.steps_per_s);
    std::printf("run %d: %llu steps, no recorders %.0f steps/s, mcap+csv %.0f steps/s\n", rep,
                static_cast<unsigned long long>(a.steps), a.steps_per_s, b.steps_per_s);
  }
  const double m_bare = rovercosim::bench::median(bare), m_rec = rovercosim::bench::median(recorded);
  std::printf("monolithic %s (recorders %s): no recorders median %.0f best %.0f steps/s (aim >= 100000); mcap+csv median %.0f "
              "best %.0f steps/s; recorders_over_bare %.2f (aim >= 0.70 of 100000: %.2f)\n",
              setup.scenario_name.c_str(), g_writer_thread ? "on a writer thread" : "inline", m_bare, *std::max_element(bare.begin(), bare.end()), m_rec,
              *std::max_element(recorded.begin(), recorded.end()), m_rec / m_bare, m_rec / 100000.0);
}

/// The scenario at 10 s and 100 s simulated, recorders on: steps/s and RSS along the long run.
void compareLength(RunSetup setup, const std::string& dir) {
  const auto at = [&](double seconds) {
    setup.duration_s = seconds;
    setup.total_steps = static_cast<std::uint64_t>(std::llround(seconds / setup.dt_s));
    return setup;
  };
  const Run short_run = runOnce(at(10.0), dir);
  std::vector<double> rss;
  rovercosim::runtime::RunOptions options;
  const RunSetup long_setup = at(100.0);
  options.sinks.push_back(std::make_unique<RssProbe>(
      std::vector<std::uint64_t>{long_setup.total_steps / 10, long_setup.total_steps / 2, long_setup.total_steps}, rss));
  const Run long_run = runOnce(long_setup, dir, std::move(options));
  std::printf("length: 10 s simulated %.0f steps/s, 100 s simulated %.0f steps/s (ratio %.2f); RSS at 10 / 50 / 100 s "
              "simulated: %.1f / %.1f / %.1f MiB (growth 10 -> 100 s: %+.1f %%)\n",
              short_run.steps_per_s, long_run.steps_per_s, long_run.steps_per_s / short_run.steps_per_s, rss.at(0),
              rss.at(1), rss.at(2), 100.0 * (rss.at(2) - rss.at(0)) / rss.at(0));
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string path = ROVERCOSIM_SCENARIO_DIR "/slope-climb-case2.json";
    int reps = 5;
    bool length = true;
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "--help" || arg == "-h") {
        std::printf("usage: bench_monolithic [SCENARIO.json] [--reps N] [--no-length] [--inline-recorders]\n");
        return 0;
      }
      if (arg == "--reps" && i + 1 < argc) reps = std::stoi(argv[++i]);
      else if (arg == "--no-length") length = false;
      else if (arg == "--inline-recorders") g_writer_thread = false;
      else if (arg.rfind("--", 0) == 0) throw std::invalid_argument("unknown option " + arg + " (see --help)");
      else path = arg;
    }
    if (reps < 1) throw std::invalid_argument("--reps must be >= 1");
    RunSetup setup = rovercosim::runtime::setupFromScenarioFile(path);
    setup.run_id = 1;
    const std::string dir = (std::filesystem::temp_directory_path() / ("bench_monolithic." + std::to_string(getpid()))).string();
    compareRecorders(setup, reps, dir);
    if (length) compareLength(setup, dir);
    std::filesystem::remove_all(dir);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_monolithic: %s\n", e.what());
    return 1;
  }
}
