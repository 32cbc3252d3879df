#include "rovercosim/runtime/step_node.hpp"

#include <stdexcept>

#include "nodes/nodes.hpp"

namespace rovercosim::runtime {

void RejectionLog::add(std::string_view topic, std::uint64_t step, std::string reason) {
  ++count_;
  if (first_.size() < 20) first_.push_back({std::string(topic), step, std::move(reason)});
}

std::string missingPeers(std::string_view topic, std::size_t have, std::size_t need, const char* end_kind,
                         std::string_view who) {
  if (have >= need) return {};
  return std::string(topic) + ": " + std::to_string(have) + " of " + std::to_string(need) + " " + end_kind + " (" +
         std::string(who) + ")";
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
