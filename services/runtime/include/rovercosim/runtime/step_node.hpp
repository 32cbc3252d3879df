// The four components as nodes of the step protocol (SPEC.md §1). Each node only talks through
// the Transport interface, so the same code runs in one process over the in-memory transport
// (monolithic) and in one process per node over DDS (distributed): the trajectory is the same
// bit for bit. A node's poll() does whatever its inputs allow and returns whether it did
// anything; it never blocks. Inputs are taken at one seam per step (STYLE.md rule 3).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rovercosim/logger/summary.hpp"
#include "rovercosim/services/run_setup.hpp"
#include "rovercosim/services/transport.hpp"

namespace rovercosim::services {

/// A sample that was not used, and why.
struct Rejection {
  std::string topic;   ///< topic it came on (the source: the node that publishes it)
  std::uint64_t step = 0;
  std::string reason;
};

/// Checks of a sample before use. Empty string: usable. Otherwise the reason, naming the field.
std::string checkSample(const WheelKinematics& s, std::uint64_t run_id);
std::string checkSample(const WheelContacts& s, std::uint64_t run_id);
std::string checkSample(const SensorReadings& s, std::uint64_t run_id);
std::string checkSample(const ActuatorCommands& s, std::uint64_t run_id);

/// Keeps the first rejections (for reports) and counts all of them.
class RejectionLog {
 public:
  void add(std::string_view topic, std::uint64_t step, std::string reason);
  std::uint64_t count() const { return count_; }
  const std::vector<Rejection>& first() const { return first_; }

 private:
  std::uint64_t count_ = 0;
  std::vector<Rejection> first_;
};

/// Rover dynamics. Publishes kinematics and sensors for x_k, waits for contacts(k) and
/// commands(k), integrates to x_{k+1}.
class PlantNode {
 public:
  PlantNode(const RunSetup& setup, Transport& transport);
  ~PlantNode();
  bool poll();
  /// Blocks until an input may be available (distributed shells), at most `timeout`.
  void waitForInput(std::chrono::nanoseconds timeout);
  bool done() const;
  bool failed() const;
  const std::string& error() const;
  std::uint64_t step() const;
  const RejectionLog& rejections() const;
  /// External controller: steps that used a held command because commands(k) was late.
  std::uint64_t lateCommands() const;
  /// Real-time pacing: set a wall-clock deadline per step (see RealtimePacer).
  void setRealtime(bool on);
  std::uint64_t deadlineMisses() const;
  /// Every step endpoint sees its peers (writers: terrain/controller and logger readers;
  /// readers: a writer), from both sides of this process. Before it, volatile samples may be lost.
  bool matched() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Terrain / soil state. Answers WheelKinematics(k) with WheelContacts(k).
class TerrainNode {
 public:
  TerrainNode(const RunSetup& setup, Transport& transport);
  ~TerrainNode();
  bool poll();
  void waitForInput(std::chrono::nanoseconds timeout);
  std::uint64_t step() const;  ///< next step expected
  const RejectionLog& rejections() const;
  /// Reader sees the plant's writer, writer sees the plant and logger readers.
  bool matched() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Load-distribution controller. Answers SensorReadings(k) with ActuatorCommands(k).
class ControllerNode {
 public:
  ControllerNode(const RunSetup& setup, Transport& transport);
  ~ControllerNode();
  bool poll();
  void waitForInput(std::chrono::nanoseconds timeout);
  std::uint64_t step() const;
  const RejectionLog& rejections() const;
  /// Reader sees the plant's writer, writer sees the plant and logger readers.
  bool matched() const;
  /// Test and demo knob: sleep this long (wall clock) before answering each step, to play a
  /// slow external controller. Zero (default): answer at once.
  void setAnswerDelay(std::chrono::nanoseconds delay);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Something that consumes the joined per-step records (CSV, MCAP, summary...).
class StepSink {
 public:
  virtual ~StepSink() = default;
  virtual void onStep(const logger::StepRecord& record) = 0;
  virtual void close() {}
};

/// Records every sample: joins the four step topics by step index and feeds the sinks in
/// step order. Its summary is the run's summary.
class LoggerNode {
 public:
  LoggerNode(const RunSetup& setup, Transport& transport);
  ~LoggerNode();
  void addSink(std::unique_ptr<StepSink> sink);
  bool poll();
  void waitForInput(std::chrono::nanoseconds timeout);
  std::uint64_t stepsRecorded() const;
  bool complete() const;  ///< all total_steps recorded
  logger::RunSummary summary() const;
  void close();
  const RejectionLog& rejections() const;
  /// Each of the four step readers sees a writer.
  bool matched() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Per-step CSV series (columns: logger::writeCsvHeader).
std::unique_ptr<StepSink> makeCsvSink(const std::string& path);

}  // namespace rovercosim::services
