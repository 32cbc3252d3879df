#include "progress.hpp"

#include <exception>

namespace rovercosim::distributed::detail {

ProgressPublisher::ProgressPublisher(transport::Transport& transport, const runtime::RunSetup& setup,
                                     std::chrono::milliseconds period)
    : writer_(transport.writer<messages::RunProgress>()),
      run_id_(setup.run_id),
      total_steps_(setup.total_steps),
      period_(period),
      recent_(setup.summary.wheel_radius_m),
      last_publish_(std::chrono::steady_clock::now()) {}

void ProgressPublisher::onStep(const logger::StepRecord& record) {
  const auto now = std::chrono::steady_clock::now();
  if (!started_) {  // the rate counts from the first step, not from the wait for START
    started_ = true;
    last_publish_ = now;
  }
  recent_.add(record);
  ++pending_;
  const bool last = record.kinematics.step + 1 >= total_steps_;
  if (last || now - last_publish_ >= period_) publish(now);
}

void ProgressPublisher::close() {
  if (closed_) return;
  closed_ = true;
  if (pending_ > 0) publish(std::chrono::steady_clock::now());
}

void ProgressPublisher::publish(std::chrono::steady_clock::time_point now) {
  const logger::StepGlance glance = recent_.take();
  const double wall_s = std::chrono::duration<double>(now - last_publish_).count();
  messages::RunProgress p;
  p.run_id = run_id_;
  p.step = glance.step;
  p.total_steps = total_steps_;
  p.time_s = glance.time_s;
  p.samples = glance.samples;
  p.nfd_N = glance.nfd_N;
  p.rover_slip = glance.rover_slip;
  p.mean_slip = glance.mean_slip;
  p.steps_per_s = wall_s > 0.0 ? static_cast<double>(pending_) / wall_s : 0.0;
  pending_ = 0;
  last_publish_ = now;
  try {
    writer_->write(p);  // best effort: never blocks on a reader
  } catch (const std::exception&) {
    ++failed_writes_;  // an observer's topic never stops the recording
  }
}

}  // namespace rovercosim::distributed::detail
