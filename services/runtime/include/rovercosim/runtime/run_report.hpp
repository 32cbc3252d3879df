// summary.json (and result.json): what a run reports at its end, and the one way such a file is
// written (atomically, files.hpp: a reader never sees half a file) and read back. Keys: docs/telemetry.md.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "rovercosim/runtime/run_setup.hpp"
#include "rovercosim/runtime/runner.hpp"

namespace rovercosim::runtime {

/// File names in a run's output directory.
inline constexpr const char* kSummaryFileName = "summary.json";
inline constexpr const char* kResultFileName = "result.json";  ///< the coordinator's, distributed runs

/// How a run went, and nothing of its results: status, the failed node, step and reason,
/// timing, counters (result.json, the coordinator's verdict; the results are in summary.json).
nlohmann::json runVerdict(const RunSetup& setup, const RunOutcome& outcome,
                          std::optional<std::uint64_t> failed_step = std::nullopt);

/// The report of a run (summary.json): the steady-state summary and the verdict. Wheel order
/// FL FR ML MR RL RR. `failed_step`, when given, is the step at which an aborted run failed.
nlohmann::json runReport(const RunSetup& setup, const RunOutcome& outcome,
                         std::optional<std::uint64_t> failed_step = std::nullopt);

/// Writes `json` to `path` through a temporary file and a rename. Throws std::runtime_error
/// naming the file when it cannot be written.
void writeJsonAtomic(const std::string& path, const nlohmann::json& json);

/// The JSON object in `path`; nothing when the file is missing or holds no JSON object.
std::optional<nlohmann::json> readJsonObject(const std::string& path);

}  // namespace rovercosim::runtime
