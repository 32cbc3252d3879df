#include "rovercosim/runtime/run_report.hpp"

#include <cmath>
#include <fstream>

#include "rovercosim/runtime/files.hpp"

namespace rovercosim::runtime {

nlohmann::json runVerdict(const RunSetup& setup, const RunOutcome& o, std::optional<std::uint64_t> failed_step) {
  nlohmann::json j;
  j["status"] = o.completed ? "completed" : o.interrupted ? "interrupted" : "aborted";
  if (!o.completed) {
    if (!o.interrupted) j["failed_node"] = o.failed_node;  // an interruption is nobody's failure
    j["reason"] = o.reason;
  }
  j["scenario"] = setup.scenario_name;
  j["run_id"] = std::to_string(setup.run_id);
  j["mode"] = o.mode;
  j["dds"] = o.vendors;
  j["steps"] = o.steps;
  j["dt_s"] = setup.dt_s;
  j["sim_time_s"] = static_cast<double>(o.steps) * setup.dt_s;
  j["wall_time_s"] = o.wall_time_s;
  j["steps_per_s"] = o.wall_time_s > 0.0 ? static_cast<double>(o.steps) / o.wall_time_s : 0.0;
  j["late_commands"] = o.late_commands;
  j["deadline_misses"] = o.deadline_misses;
  if (o.mode == "distributed") {
    j["rejoins"] = o.rejoins;
    j["shared_silence_max_s"] = std::round(o.shared_silence_max_s * 1000.0) / 1000.0;
    j["ready_s"] = std::round(o.ready_s * 1000.0) / 1000.0;
  }
  j["rejected_samples"] = o.rejected_samples;
  nlohmann::json rej = nlohmann::json::array();
  for (const auto& r : o.first_rejections) rej.push_back({{"topic", r.topic}, {"step", r.step}, {"reason", r.reason}});
  j["first_rejections"] = rej;
  if (!o.completed && failed_step) j["failed_step"] = *failed_step;
  return j;
}

nlohmann::json runReport(const RunSetup& setup, const RunOutcome& o, std::optional<std::uint64_t> failed_step) {
  nlohmann::json j = logger::summaryToJson(o.summary);
  j.update(runVerdict(setup, o, failed_step));  // the verdict's steps and sim_time_s: the run's, not the recording's
  j["terrain"] = terrainJson(setup);
  return j;
}

void writeJsonAtomic(const std::string& path, const nlohmann::json& j) { writeFileAtomic(path, j.dump(2) + "\n"); }

std::optional<nlohmann::json> readJsonObject(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object()) return std::nullopt;
  return j;
}

}  // namespace rovercosim::runtime
