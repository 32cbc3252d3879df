// Monolithic steps per second for a slope-climb scenario (all four nodes in one process over
// the in-memory transport, no CSV). Usage: bench_monolithic [SCENARIO.json] (default: case 2).
#include <cstdio>
#include <string>

#include "rovercosim/runtime/run_setup.hpp"
#include "rovercosim/runtime/runner.hpp"

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : ROVERCOSIM_SCENARIO_DIR "/slope-climb-case2.json";
  rovercosim::runtime::RunSetup setup = rovercosim::runtime::setupFromScenarioFile(path);
  setup.run_id = 1;
  double best = 0.0;
  for (int rep = 0; rep < 3; ++rep) {
    const rovercosim::runtime::RunOutcome out = rovercosim::runtime::runMonolithic(setup, {});
    if (!out.completed) {
      std::fprintf(stderr, "run aborted: %s\n", out.reason.c_str());
      return 1;
    }
    const double rate = static_cast<double>(out.steps) / out.wall_time_s;
    std::printf("run %d: %llu steps in %.3f s wall: %.0f steps/s\n", rep, static_cast<unsigned long long>(out.steps),
                out.wall_time_s, rate);
    if (rate > best) best = rate;
  }
  std::printf("bench_monolithic %s: best %.0f steps/s (aim >= 50000)\n", setup.scenario_name.c_str(), best);
  return 0;
}
