#include "rovercosim/distributed/reports.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace rovercosim::distributed {
namespace {

using runtime::NodeReport;
using runtime::Rejection;
using runtime::RunOutcome;

nlohmann::json rejectionsJson(const std::vector<Rejection>& rejections) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& r : rejections) a.push_back({{"topic", r.topic}, {"step", r.step}, {"reason", r.reason}});
  return a;
}

std::vector<Rejection> rejectionsFrom(const nlohmann::json& a) {
  std::vector<Rejection> out;
  if (!a.is_array()) return out;
  for (const auto& r : a) {
    out.push_back({r.value("topic", std::string{}), r.value("step", std::uint64_t{0}), r.value("reason", std::string{})});
  }
  return out;
}

}  // namespace

std::string encodeNodeReport(const NodeReport& r) {
  nlohmann::json j{{"rejected", r.rejected},
                   {"first_rejections", rejectionsJson(r.first_rejections)},
                   {"late_commands", r.late_commands},
                   {"deadline_misses", r.deadline_misses},
                   {"summary_written", r.summary_written}};
  if (!r.error.empty()) j["error"] = r.error;
  if (r.rejoins != 0) j["rejoins"] = r.rejoins;
  if (r.coordinator_lost) j["coordinator_lost"] = true;
  return j.dump();
}

NodeReport decodeNodeReport(const std::string& text) {
  NodeReport r;
  if (text.empty()) return r;
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    r.error = text;
    return r;
  }
  try {
    r.error = j.value("error", std::string{});
    r.rejected = j.value("rejected", std::uint64_t{0});
    r.first_rejections = rejectionsFrom(j.value("first_rejections", nlohmann::json::array()));
    r.late_commands = j.value("late_commands", std::uint64_t{0});
    r.deadline_misses = j.value("deadline_misses", std::uint64_t{0});
    r.summary_written = j.value("summary_written", false);
    r.rejoins = j.value("rejoins", std::uint64_t{0});
    r.coordinator_lost = j.value("coordinator_lost", false);
  } catch (const nlohmann::json::exception&) {
    r.error = text;  // wrong types: keep the text for the report
  }
  return r;
}

std::string outcomeToJson(const RunOutcome& o) {
  nlohmann::json j{{"completed", o.completed},
                   {"interrupted", o.interrupted},
                   {"failed_node", o.failed_node},
                   {"reason", o.reason},
                   {"steps", o.steps},
                   {"wall_time_s", o.wall_time_s},
                   {"rejected_samples", o.rejected_samples},
                   {"first_rejections", rejectionsJson(o.first_rejections)},
                   {"late_commands", o.late_commands},
                   {"deadline_misses", o.deadline_misses},
                   {"rejoins", o.rejoins},
                   {"shared_silence_max_s", o.shared_silence_max_s},
                   {"ready_s", o.ready_s},
                   {"mode", o.mode},
                   {"vendors", o.vendors}};
  return j.dump();
}

void outcomeFromJson(const std::string& text, RunOutcome& o) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw std::invalid_argument("RunResult.summary_json: not a JSON object");
  try {
    o.completed = j.at("completed").get<bool>();
    o.interrupted = j.value("interrupted", false);
    o.failed_node = j.value("failed_node", std::string{});
    o.reason = j.value("reason", std::string{});
    o.steps = j.value("steps", std::uint64_t{0});
    o.wall_time_s = j.value("wall_time_s", 0.0);
    o.rejected_samples = j.value("rejected_samples", std::uint64_t{0});
    o.first_rejections = rejectionsFrom(j.value("first_rejections", nlohmann::json::array()));
    o.late_commands = j.value("late_commands", std::uint64_t{0});
    o.deadline_misses = j.value("deadline_misses", std::uint64_t{0});
    o.rejoins = j.value("rejoins", std::uint64_t{0});
    o.shared_silence_max_s = j.value("shared_silence_max_s", 0.0);
    o.ready_s = j.value("ready_s", 0.0);
    o.mode = j.value("mode", std::string{"distributed"});
    o.vendors = j.value("vendors", std::string{});
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("RunResult.summary_json: ") + e.what());
  }
}

}  // namespace rovercosim::distributed
