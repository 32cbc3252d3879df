// What crosses the status and result topics as text: a node's report (NodeStatus.message) and
// the coordinator's outcome (RunResult.summary_json), as JSON.
#pragma once

#include <string>

#include "rovercosim/runtime/runner.hpp"
#include "rovercosim/runtime/step_node.hpp"

namespace rovercosim::distributed {

/// NodeReport as compact JSON text.
std::string encodeNodeReport(const runtime::NodeReport& report);
/// Parses a NodeStatus.message; text that is not a report becomes `error` (nodes of other makers).
runtime::NodeReport decodeNodeReport(const std::string& text);

/// The outcome fields a coordinator decides (everything but the logger's summary), as JSON:
/// RunResult.summary_json. The logger fills in its summary and writes summary.json from it.
std::string outcomeToJson(const runtime::RunOutcome& outcome);
/// Reads outcomeToJson text into `outcome` (summary untouched). Throws std::invalid_argument.
void outcomeFromJson(const std::string& text, runtime::RunOutcome& outcome);

}  // namespace rovercosim::distributed
