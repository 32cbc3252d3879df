// The four node classes behind makeStepNode (private to the runtime library).
#pragma once

#include <chrono>
#include <memory>
#include <vector>

#include "rovercosim/runtime/step_node.hpp"

namespace rovercosim::runtime::detail {

std::unique_ptr<StepNode> makePlantNode(const RunSetup& setup, transport::Transport& t, bool realtime);
std::unique_ptr<StepNode> makeTerrainNode(const RunSetup& setup, transport::Transport& t);
std::unique_ptr<StepNode> makeControllerNode(const RunSetup& setup, transport::Transport& t,
                                             std::chrono::nanoseconds answer_delay);
std::unique_ptr<StepNode> makeLoggerNode(const RunSetup& setup, transport::Transport& t,
                                         std::vector<std::unique_ptr<logger::StepSink>> sinks);

}  // namespace rovercosim::runtime::detail
