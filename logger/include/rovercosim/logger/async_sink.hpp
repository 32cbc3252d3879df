// A step sink that feeds other sinks on a thread of its own, so that recording (CSV + MCAP,
// several microseconds a step) overlaps the step on another core instead of adding to it.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "rovercosim/logger/step_record.hpp"

namespace rovercosim::logger {

/// Feeds `sinks`, in order and step after step, from a writer thread. onStep copies the record
/// into a bounded queue and returns (it waits only while the queue is full: memory stays
/// bounded when the writer falls behind). The writer is woken once per batch of steps, not per
/// step. A sink's exception stops the writer; the next onStep, or close(), rethrows it on the
/// caller's thread. close() hands over every queued step, closes the sinks in order and joins.
class AsyncStepSink final : public StepSink {
 public:
  /// Starts the writer. `capacity` >= 1 steps are queued at most; the writer is woken when
  /// `batch` (1 <= batch <= capacity) are waiting, or at close().
  explicit AsyncStepSink(std::vector<std::unique_ptr<StepSink>> sinks, std::size_t capacity = 256,
                         std::size_t batch = 32);
  /// close(), errors swallowed (a destructor must not throw).
  ~AsyncStepSink() override;
  AsyncStepSink(const AsyncStepSink&) = delete;
  AsyncStepSink& operator=(const AsyncStepSink&) = delete;

  void onStep(const StepRecord& record) override;
  void close() override;

 private:
  void writerLoop();
  /// Hands queued steps [first, first + n) of the ring to the sinks, without the lock.
  void feed(std::size_t first, std::size_t n);

  std::vector<std::unique_ptr<StepSink>> sinks_;
  std::vector<StepRecord> ring_;
  const std::size_t batch_;
  std::size_t head_ = 0;   // oldest queued step
  std::size_t count_ = 0;  // queued steps
  bool closing_ = false;
  bool closed_ = false;
  std::exception_ptr error_;  // what a sink threw on the writer
  std::mutex mutex_;
  std::condition_variable work_;  // the writer waits for a batch or closing_
  std::condition_variable room_;  // onStep waits for a free slot
  std::thread writer_;
};

}  // namespace rovercosim::logger
