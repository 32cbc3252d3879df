// Reproducing the study (docs/validation.md): the suite's simulations in a pool of worker
// processes (each a `rovercosim run` / `max-slope` of its own), the study's checks with their
// tolerances, the generated report and its plots. The study's numbers come from
// scenarios/study/paper.json (paper.hpp), the simulations from a table of runs.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rovercosim::study {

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

/// Columns of a run's timeseries.csv the report's plots read (a test checks they exist).
const std::vector<std::string>& studyColumns();

}  // namespace rovercosim::study
