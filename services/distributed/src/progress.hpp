// The logger's RunProgress publisher (internal to the distributed library): a step sink that
// sums the recorded steps (logger::RecentSteps) and, at most every `period` of wall time, on the
// last step and on close, publishes their means on rovercosim/run_progress for observers such as
// `rovercosim monitor`. The topic is best effort (QosClass::kObserver): a write never waits for a
// reader, and a failed write is counted, never thrown into the step loop.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>

#include "rovercosim/logger/summary.hpp"
#include "rovercosim/runtime/run_setup.hpp"
#include "rovercosim/transport/transport.hpp"

namespace rovercosim::distributed::detail {

class ProgressPublisher final : public logger::StepSink {
 public:
  ProgressPublisher(transport::Transport& transport, const runtime::RunSetup& setup,
                    std::chrono::milliseconds period = std::chrono::milliseconds(200));
  void onStep(const logger::StepRecord& record) override;
  /// Publishes the steps recorded since the last sample, if any (the run ended or aborted).
  void close() override;
  /// Writes that threw (best effort: ignored otherwise).
  std::uint64_t failedWrites() const { return failed_writes_; }

 private:
  void publish(std::chrono::steady_clock::time_point now);

  std::unique_ptr<transport::Writer<messages::RunProgress>> writer_;
  std::uint64_t run_id_;
  std::uint64_t total_steps_;
  std::chrono::milliseconds period_;
  logger::RecentSteps recent_;
  std::uint64_t pending_ = 0;  ///< steps added since the last sample
  std::chrono::steady_clock::time_point last_publish_;
  bool started_ = false;
  bool closed_ = false;
  std::uint64_t failed_writes_ = 0;
};

}  // namespace rovercosim::distributed::detail
