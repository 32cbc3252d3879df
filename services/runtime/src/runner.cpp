#include "rovercosim/runtime/runner.hpp"


#include <chrono>
#include <cstdio>

#include "rovercosim/transport/factory.hpp"

namespace rovercosim::runtime {
namespace {

bool anyFailed(const std::vector<std::unique_ptr<StepNode>>& nodes) {
  for (const auto& n : nodes) {
    if (n->failed()) return true;
  }
  return false;
}

/// The first node (in step order) that has not finished, or null.
StepNode* firstUnfinished(const std::vector<std::unique_ptr<StepNode>>& nodes) {
  for (const auto& n : nodes) {
    if (!n->finished()) return n.get();
  }
  return nullptr;
}

/// Polls every node once, in step order; true if any did something.
bool pollAll(const std::vector<std::unique_ptr<StepNode>>& nodes) {
  bool progressed = false;
  for (const auto& n : nodes) progressed |= n->poll();
  return progressed;
}

RunOutcome outcomeOf(const std::vector<std::unique_ptr<StepNode>>& nodes) {
  RunOutcome out;
  const StepNode& plant = *nodes.front();
  out.steps = plant.step();
  const StepNode* unfinished = firstUnfinished(nodes);
  out.completed = unfinished == nullptr;
  for (const auto& n : nodes) {
    if (n->failed() && out.failed_node.empty()) {
      out.failed_node = messages::roleName(n->role());
      out.reason = n->report().error;
    }
    addReport(out, n->report());
  }
  if (!out.completed && out.failed_node.empty()) {
    out.failed_node = messages::roleName(unfinished->role());
    out.reason = "run stalled at step " + std::to_string(plant.step());
  }
  return out;
}

}  // namespace

void addReport(RunOutcome& outcome, const NodeReport& r) {
  outcome.rejected_samples += r.rejected;
  outcome.first_rejections.insert(outcome.first_rejections.end(), r.first_rejections.begin(), r.first_rejections.end());
  outcome.late_commands += r.late_commands;
  outcome.deadline_misses += r.deadline_misses;
}

RunOutcome runMonolithic(const RunSetup& setup, RunOptions options) {
  const auto start = std::chrono::steady_clock::now();
  auto bus = std::make_shared<transport::MemoryBus>();
  auto summary = std::make_unique<logger::SummaryAccumulator>(setup.summary);
  const logger::SummaryAccumulator& summary_of_run = *summary;
  options.sinks.insert(options.sinks.begin(), std::move(summary));
  // One transport per node, as in the distributed shell: each node has its own readers.
  std::vector<std::unique_ptr<transport::Transport>> transports;
  std::vector<std::unique_ptr<StepNode>> nodes;
  for (Role role : kStepOrder) {
    transports.push_back(transport::makeMemoryTransport(bus, messages::roleName(role)));
    NodeOptions node_options;
    node_options.realtime = options.realtime;
    if (role == Role::kLogger) node_options.sinks = std::move(options.sinks);
    nodes.push_back(makeStepNode(role, setup, *transports.back(), std::move(node_options)));
  }

  bool interrupted = false;
  while (firstUnfinished(nodes) != nullptr && !anyFailed(nodes)) {
    if (options.stop && options.stop->load()) {
      interrupted = true;
      break;
    }
    if (!pollAll(nodes)) {
      // In one thread every answer is already there; no progress means a node rejected the
      // only sample it could use (fail loudly rather than spin), or, paced, that the next step
      // is not due yet.
      if (!options.realtime) break;
      firstUnfinished(nodes)->waitForInput(std::chrono::milliseconds(1));
    }
  }
  while (!interrupted && pollAll(nodes)) {
  }
  for (const auto& n : nodes) n->close();

  RunOutcome out = outcomeOf(nodes);
  out.summary = summary_of_run.finish();
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (interrupted && !out.completed) {
    char when[64];
    std::snprintf(when, sizeof when, ", %.2f s after the start", out.wall_time_s);
    out.interrupted = true;
    out.failed_node.clear();
    out.reason = "interrupted at step " + std::to_string(out.steps) + " of " + std::to_string(setup.total_steps) + when;
  }
  return out;
}

}  // namespace rovercosim::runtime
