#include "rovercosim/runtime/step_node.hpp"

#include <stdexcept>

#include "nodes/nodes.hpp"

namespace rovercosim::runtime {

void RejectionLog::add(std::string_view topic, std::uint64_t step, std::string reason) {
  ++count_;
  if (first_.size() < 20) first_.push_back({std::string(topic), step, std::move(reason)});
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
