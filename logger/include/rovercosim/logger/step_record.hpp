// What crossed the four step topics for one step k, joined by the logger: the unit every
// recorder, summary, CSV row and plot works on.
#pragma once

#include "rovercosim/messages/topics.hpp"

namespace rovercosim::logger {

/// Everything that crossed the step topics for one step k.
struct StepRecord {
  messages::WheelKinematics kinematics;
  messages::WheelContacts contacts;
  messages::SensorReadings sensors;
  messages::ActuatorCommands commands;
};

/// Something that consumes the joined per-step records in step order: a recorder (CSV, MCAP),
/// the steady-state summary.
class StepSink {
 public:
  virtual ~StepSink() = default;
  /// One step's record; called in step order.
  virtual void onStep(const StepRecord& record) = 0;
  /// No more steps: flush and close whatever is written. Idempotent.
  virtual void close() {}
};

}  // namespace rovercosim::logger
