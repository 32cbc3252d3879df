// The study's sections (private to the study library): each is one function from the study's
// numbers (paper.json) and our runs' results to its checks, its part of the report and its
// plots. They write nothing: the driver (reproduce.cpp) runs the simulations, renders the plots
// and writes the report.
#pragma once

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rovercosim/study/reproduce.hpp"

namespace rovercosim::study::detail {

/// What one simulation of the suite gave.
struct RunResult {
  bool ok = false;
  nlohmann::json summary;       ///< summary.json of a run (max_slope.json of a max-slope job)
  double max_slope_deg = NAN;   ///< max-slope jobs only
  std::string dir;              ///< its folder under runs/
};

/// A figure of the report: the data files it reads and the gnuplot commands that draw it (after
/// the terminal and output lines the driver adds).
struct PlotSpec {
  std::string name;                              ///< plots/NAME.png
  std::map<std::string, std::string> data_files;  ///< path -> content
  std::string script;
};

/// One section's part of the report.
struct Section {
  std::vector<StudyCheck> checks;
  std::string markdown;
  std::vector<PlotSpec> plots;
  nlohmann::json data = nlohmann::json::object();  ///< merged into results.json
};

/// What every section reads.
struct Inputs {
  const nlohmann::json& paper;                        ///< the study's numbers
  const std::map<std::string, RunResult>& results;    ///< our runs, by name (run table)
  std::string suite_dir;                              ///< the suite's scenarios
  std::string plots_dir;                              ///< where the plots' data files go
  bool quick = false;                                 ///< the reduced set

  /// A run's result (an empty, failed one if it did not run).
  const RunResult& run(const std::string& name) const;
  /// A number of a run's summary; NaN when the run failed or has no such key.
  double num(const std::string& run, const char* key) const;
};

/// What a simulation job of the suite is: a run, a max-slope search, or a `wheel --table-out`
/// that writes a soil table (runs/NAME/table.csv) for the `table` model's runs.
enum class JobKind { kRun, kMaxSlope, kWheelTable };

/// One simulation of the suite: the run table's row.
struct StudyRun {
  std::string name;      ///< job and result name
  std::string scenario;  ///< suite scenario (file stem)
  JobKind kind = JobKind::kRun;
  bool quick = false;    ///< also in the reduced set
  bool csv = false;      ///< keep the per-step CSV (time-history plots)
  nlohmann::json set = nlohmann::json::object();  ///< a variant: dotted key -> value (empty: the scenario as is)
  std::string soil;      ///< kWheelTable: the soil of the table
};

/// Every simulation of the study, in the order they are queued.
const std::vector<StudyRun>& studyRuns();

// ---- the sections, in report order --------------------------------------------------------
Section tables9and10(const Inputs& in);
Section singleWheelCurves(const Inputs& in);
Section table3(const Inputs& in);
Section section6(const Inputs& in);
Section fig9(const Inputs& in);
Section timeHistories(const Inputs& in);  ///< section 5, section 6.2 (full set)
Section otherRuns(const Inputs& in);      ///< numbers without tolerance (full set)
Section soilModels(const Inputs& in);     ///< the built-in soil models side by side

// ---- the soil-model section's runs (section_soil_models.cpp) ---------------------------------
/// The built-in soil models, the study's first.
const std::vector<std::string>& soilModelNames();
/// The run of a suite test `base` on soil model `model` (the suite's own run for wong-reece).
std::string soilModelRun(const std::string& model, const std::string& base);
/// The job that writes the table of `soil`.
std::string wheelTableJob(const std::string& soil);
/// Appends the section's table jobs and runs to the run table.
void addSoilModelRuns(std::vector<StudyRun>& runs);

/// The columns of a run's timeseries.csv the time-history plots read.
const std::vector<std::string>& historyColumns();

// ---- helpers the sections share ---------------------------------------------------------------
std::string fmt(double v, int digits = 1);
std::string signedFmt(double v, int digits = 1);
/// |ours - study| <= tol.
StudyCheck checkAbs(const std::string& id, const std::string& study, const std::string& what, double study_value,
                    double ours, double tol, const std::string& tol_text, int digits = 1);
/// Within ±rel of the study value, or ±abs_floor, whichever is larger.
StudyCheck checkRel(const std::string& id, const std::string& study, const std::string& what, double study_value,
                    double ours, double rel, double abs_floor, const std::string& tol_text, int digits = 1);
/// A relation (an order, a sign) that holds or not.
StudyCheck checkRelation(const std::string& id, const std::string& study, const std::string& what,
                         const std::string& study_text, const std::string& ours_text, bool pass);
/// Markdown that shows plots/NAME.png.
std::string plotImage(const std::string& name);

}  // namespace rovercosim::study::detail
