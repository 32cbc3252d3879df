// Parameter sweeps over scenario keys: the values of a sweep and `rovercosim sweep` itself (one
// run per value, in parallel worker processes, one combined CSV row per value). Setting the key
// is the scenario layer's (rovercosim/runtime/scenario_edit.hpp).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rovercosim::study {

/// Numbers separated by commas ("a,b,c"), each whole and finite. Throws std::invalid_argument
/// naming `field`, the text and the bad token; `expected` says what the text should be.
std::vector<double> parseNumberList(const std::string& text, const std::string& field,
                                    const std::string& expected = "a,b,c");

/// Values of a sweep: "a,b,c" or "start:stop:step" (inclusive stop). Throws
/// std::invalid_argument naming `field` when the text is not one of these forms.
std::vector<double> parseSweepValues(const std::string& text, const std::string& field = "--values");

/// Options of `rovercosim sweep`.
struct SweepOptions {
  std::string scenario;      ///< scenario file
  std::string param;         ///< dotted key to vary
  std::string values;        ///< parseSweepValues text
  int jobs = 2;              ///< worker processes at a time, [1, 64]
  std::string out = "sweep"; ///< run-i/ per value and sweep.csv
  bool csv = false;          ///< each run's per-step CSV too
  std::string executable;    ///< rovercosim binary of the workers
};

/// Runs the sweep: builds and validates every variant first (a bad key or value throws
/// std::invalid_argument naming it, and nothing starts), runs them, writes OUT/sweep.csv.
/// Returns the number of runs that failed.
int runSweep(const SweepOptions& options);

}  // namespace rovercosim::study
