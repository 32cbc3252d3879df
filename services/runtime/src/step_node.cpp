#include "rovercosim/runtime/step_node.hpp"

#include <algorithm>
#include <stdexcept>

#include "nodes/nodes.hpp"

namespace rovercosim::runtime {

void RejectionLog::add(std::string_view topic, std::uint64_t step, std::string reason) {
  ++count_;
  if (first_.size() < 20) first_.push_back({std::string(topic), step, std::move(reason)});
}

std::string missingRoles(std::string_view topic, const std::vector<std::string>& tags, std::initializer_list<Role> need,
                         const RunSetup& setup, const char* end_kind) {
  std::size_t untagged = static_cast<std::size_t>(std::count(tags.begin(), tags.end(), std::string()));
  std::string missing;
  for (const Role role : need) {
    const std::string name = messages::roleName(role);
    if (std::find(tags.begin(), tags.end(), name) != tags.end()) continue;
    const bool external = (role == Role::kTerrain && setup.external_terrain) ||
                          (role == Role::kController && setup.external_controller);
    if (external && untagged > 0) {
      --untagged;  // another program's endpoint, without our tag
      continue;
    }
    missing += (missing.empty() ? "" : ", ") + name + (external ? " (external)" : "");
  }
  if (missing.empty()) return {};
  std::string matched;
  std::size_t others = 0;
  for (const std::string& t : tags) {
    if (t.empty() || t == "observer") ++others;
    else matched += (matched.empty() ? "" : ", ") + t;
  }
  if (others > 0) matched += (matched.empty() ? "" : ", ") + std::to_string(others) + " untagged or observer";
  return std::string(topic) + ": no " + end_kind + " of " + missing + " (matched: " + (matched.empty() ? "none" : matched) + ")";
}

std::string joinNonEmpty(std::initializer_list<std::string> parts) {
  std::string out;
  for (const std::string& p : parts) {
    if (!p.empty()) out += (out.empty() ? "" : "; ") + p;
  }
  return out;
}

std::unique_ptr<StepNode> makeStepNode(Role role, const RunSetup& setup, transport::Transport& transport,
                                       NodeOptions options) {
  switch (role) {
    case Role::kPlant: return detail::makePlantNode(setup, transport, options.realtime);
    case Role::kTerrain: return detail::makeTerrainNode(setup, transport);
    case Role::kController: return detail::makeControllerNode(setup, transport, options.answer_delay);
    case Role::kLogger: return detail::makeLoggerNode(setup, transport, std::move(options.sinks));
    case Role::kCoordinator: break;
  }
  throw std::invalid_argument("makeStepNode: role = \"" + messages::roleName(role) +
                              "\" is not a step node (plant, terrain, controller or logger)");
}

}  // namespace rovercosim::runtime
