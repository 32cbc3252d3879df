// Reproducing the study (SPEC.md §7, issue 7): parameter sweeps over scenario keys, a pool of
// worker processes (each a `rovercosim run` / `max-slope` of its own), the study's checks with
// their tolerances and the generated validation report.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rovercosim::services {

/// Values of a sweep: "a,b,c" or "start:stop:step" (inclusive stop). Throws
/// std::invalid_argument naming `field` when the text is not one of these forms.
std::vector<double> parseSweepValues(const std::string& text, const std::string& field = "--values");

/// Sets a dotted key ("rover.payload_position_m", "controller.schedule.0.torque_Nm") in a scenario
/// JSON object; numeric segments index arrays. Missing objects are created (the schema check
/// that follows rejects unknown keys). Throws std::invalid_argument naming the key when a
/// segment crosses a non-object or an array index is out of range.
void setDottedKey(nlohmann::json& scenario, const std::string& key, double value);

/// One worker process: its argument vector (argv[0] is the executable) and where its stdout
/// and stderr go.
struct WorkerJob {
  std::vector<std::string> argv;
  std::string log_path;     ///< stderr (and stdout unless stdout_path is set)
  std::string stdout_path;  ///< empty: stdout goes to log_path
  std::string label;        ///< shown in progress
};

/// Called when a job ends: (index of the job, exit code, jobs done, jobs in all).
using WorkerDoneFn = std::function<void(std::size_t, int, std::size_t, std::size_t)>;

/// Runs the jobs with at most `parallel` processes at a time (fork + execv); returns the exit
/// code of each job (128 + signal when killed, 127 when exec failed).
std::vector<int> runWorkers(const std::vector<WorkerJob>& jobs, int parallel, const WorkerDoneFn& done = {});

/// Path of the running executable (/proc/self/exe), for re-executing it as a worker.
std::string selfExecutable(const char* argv0_fallback = "rovercosim");

/// Options of `rovercosim reproduce`.
struct ReproduceOptions {
  std::string out_dir = "validation";
  std::string suite_dir;      ///< folder of the study scenarios (scenarios/study)
  std::string executable;     ///< rovercosim binary used for the worker processes
  bool quick = false;         ///< reduced set (the CTest "reproduction" label)
  int jobs = 2;               ///< worker processes at a time
  bool plots = true;          ///< gnuplot PNGs (skipped when gnuplot is missing)
  std::string commit = "unknown";  ///< stamped into the report
};

/// One study result compared with its study value.
struct StudyCheck {
  std::string id;          ///< stable name, e.g. "table3.case2.T20.eta"
  std::string study;       ///< study / section the result belongs to
  std::string result;      ///< what is compared, in words
  std::string study_value; ///< the study's number (text: may be an order or a relation)
  std::string ours;        ///< our number
  std::string difference;  ///< ours - study (or "-")
  std::string tolerance;   ///< the tolerance of issue 7, in words
  bool pass = false;
};

/// Runs the suite and writes out_dir/validation.md, out_dir/results.json and the plots.
/// Progress goes to stderr. Returns the checks (all of them, pass or miss).
std::vector<StudyCheck> reproduceStudy(const ReproduceOptions& options);

}  // namespace rovercosim::services
