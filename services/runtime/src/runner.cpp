#include "rovercosim/services/runner.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "rovercosim/transport/factory.hpp"

namespace rovercosim::services {

RunOutcome runMonolithic(const RunSetup& setup, RunOptions options) {
  const auto start = std::chrono::steady_clock::now();
  auto bus = std::make_shared<transport::MemoryBus>();
  // One transport per node, as in the distributed shell: each node has its own readers.
  auto t_plant = transport::makeMemoryTransport(bus);
  auto t_terrain = transport::makeMemoryTransport(bus);
  auto t_controller = transport::makeMemoryTransport(bus);
  auto t_logger = transport::makeMemoryTransport(bus);
  LoggerNode logger(setup, *t_logger);  // readers first, so nothing is missed
  TerrainNode terrain(setup, *t_terrain);
  ControllerNode controller(setup, *t_controller);
  PlantNode plant(setup, *t_plant);
  plant.setRealtime(options.realtime);
  if (!options.csv_path.empty()) logger.addSink(makeCsvSink(options.csv_path));
  for (auto& sink : options.sinks) logger.addSink(std::move(sink));

  const std::uint64_t report_every = std::max<std::uint64_t>(1, setup.total_steps / 200);
  std::uint64_t next_report = 0;
  while (!plant.done() && !plant.failed()) {
    bool progressed = plant.poll();
    progressed |= terrain.poll();
    progressed |= controller.poll();
    progressed |= plant.poll();
    progressed |= logger.poll();
    if (!progressed && !plant.done() && !plant.failed()) {
      // In one thread every answer is already there; no progress means a node rejected the
      // only sample it could use (fail loudly rather than spin), or, paced, that the next step
      // is not due yet.
      if (!options.realtime) break;
      plant.waitForInput(std::chrono::milliseconds(1));
    }
    if (options.progress && plant.step() >= next_report) {
      options.progress(plant.step(), setup.total_steps);
      next_report += report_every;
    }
  }
  while (logger.poll()) {
  }
  logger.close();

  RunOutcome out;
  out.steps = plant.step();
  out.completed = plant.done() && logger.complete();
  if (plant.failed()) {
    out.failed_node = "plant";
    out.reason = plant.error();
  } else if (!out.completed) {
    out.failed_node = !plant.done() ? "plant" : "logger";
    out.reason = "run stalled at step " + std::to_string(plant.step());
  }
  out.summary = logger.summary();
  for (const RejectionLog* log : {&plant.rejections(), &terrain.rejections(), &controller.rejections(), &logger.rejections()}) {
    out.rejected_samples += log->count();
    out.first_rejections.insert(out.first_rejections.end(), log->first().begin(), log->first().end());
  }
  out.late_commands = plant.lateCommands();
  out.deadline_misses = plant.deadlineMisses();
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.progress) options.progress(out.steps, setup.total_steps);
  return out;
}

nlohmann::json summaryJson(const RunSetup& setup, const RunOutcome& o) {
  nlohmann::json j = logger::summaryToJson(o.summary);
  j["status"] = o.completed ? "completed" : "aborted";
  if (!o.completed) {
    j["failed_node"] = o.failed_node;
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
  j["rejected_samples"] = o.rejected_samples;
  nlohmann::json rej = nlohmann::json::array();
  for (const auto& r : o.first_rejections) rej.push_back({{"topic", r.topic}, {"step", r.step}, {"reason", r.reason}});
  j["first_rejections"] = rej;
  return j;
}

ProgressFn terminalProgress(const std::string& label) {
  if (!::isatty(STDERR_FILENO)) return {};
  auto start = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  return [label, start](std::uint64_t done, std::uint64_t total) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - *start).count();
    std::fprintf(stderr, "\r%s: step %llu / %llu (%3.0f %%), %.0f steps/s   ", label.c_str(),
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total),
                 total ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0,
                 wall > 0 ? static_cast<double>(done) / wall : 0.0);
    if (done >= total) std::fprintf(stderr, "\n");
  };
}

}  // namespace rovercosim::services
