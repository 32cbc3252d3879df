// `rovercosim sweep`: one scenario run for each value of a dotted scenario key, in parallel
// worker processes (this executable re-executed as `run --mode monolithic`), with progress on
// stderr and one combined CSV row per value (study/sweep.hpp does the work).
#include <CLI/CLI.hpp>

#include <memory>

#include "commands.hpp"
#include "rovercosim/runtime/process.hpp"
#include "rovercosim/study/sweep.hpp"

namespace rovercosim::cli {

void registerSweep(CLI::App& app, Action& action) {
  auto o = std::make_shared<study::SweepOptions>();
  auto* cmd = app.add_subcommand("sweep", "Run a scenario for each value of one scenario key, in parallel processes; combined CSV");
  cmd->add_option("SCENARIO", o->scenario, "Scenario JSON file")->required();
  cmd->add_option("--param", o->param,
                  "Dotted scenario key to vary, e.g. slope_deg, rover.payload_position_m, controller.schedule.0.torque_Nm")
      ->required();
  cmd->add_option("--values", o->values, "Values: a,b,c or start:stop:step (stop included)")->required();
  cmd->add_option("--jobs", o->jobs, "Worker processes at a time")->capture_default_str();
  cmd->add_option("--out", o->out, "Output folder: run-i/ per value and sweep.csv")->capture_default_str();
  cmd->add_flag("--csv", o->csv, "Also write each run's per-step CSV time series");
  cmd->callback([o, &action] {
    action = [o] {
      o->executable = runtime::selfExecutable();
      return study::runSweep(*o) == 0 ? kExitOk : kExitFailure;
    };
  });
}

}  // namespace rovercosim::cli
