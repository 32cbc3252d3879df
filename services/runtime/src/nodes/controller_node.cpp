// The controller node: answers SensorReadings(k) with ActuatorCommands(k) from the scenario's
// load-distribution controller (controller/).
#include <cmath>
#include <thread>

#include "nodes.hpp"
#include "responder.hpp"
#include "rovercosim/controller/controllers.hpp"

namespace rovercosim::runtime::detail {
namespace {

using messages::ActuatorCommands;
using messages::SensorReadings;

controller::ControllerInput controllerInput(const SensorReadings& s) {
  controller::ControllerInput in;
  // Every field of the input the topic carries under the same name; only the pitch is computed.
  static_assert(messages::fieldsInCommon<SensorReadings, SensorReadings, controller::ControllerInput>() + 1 ==
                ::rovercosim::detail::memberCount<controller::ControllerInput>());
  messages::copyFieldsByName<SensorReadings>(s, in);
  // Pitch (nose up positive) of the body x axis out of the ground plane.
  const auto& q = s.body_orientation_wxyz;
  const double xz = 2.0 * (q[1] * q[3] - q[0] * q[2]);
  in.body_pitch_rad = std::asin(std::clamp(xz, -1.0, 1.0));
  return in;
}

class ControllerNode final : public Responder<SensorReadings, ActuatorCommands, Role::kController> {
 public:
  ControllerNode(const RunSetup& s, transport::Transport& t, std::chrono::nanoseconds delay)
      : Responder(s, t), controller_(controller::makeController(s.controller)), delay_(delay) {}

 private:
  void answer(const SensorReadings& s, ActuatorCommands& msg) override {
    if (delay_.count() > 0) std::this_thread::sleep_for(delay_);
    msg = ActuatorCommands{};
    msg.run_id = setup_.run_id;
    msg.step = s.step;
    msg.payload_position_m = setup_.plant.rover.payload_initial_x_m;
    if (s.time_s >= setup_.settle_s) {  // the controller starts when the rover has settled
      const controller::ControllerOutput out = controller_->step(controllerInput(s));
      static_assert(messages::fieldsInCommon<ActuatorCommands, controller::ControllerOutput, ActuatorCommands>() ==
                    ::rovercosim::detail::memberCount<controller::ControllerOutput>());
      messages::copyFieldsByName<ActuatorCommands>(out, msg);
    }
  }

  std::unique_ptr<controller::Controller> controller_;
  std::chrono::nanoseconds delay_;
};

}  // namespace

std::unique_ptr<StepNode> makeControllerNode(const RunSetup& setup, transport::Transport& t,
                                             std::chrono::nanoseconds answer_delay) {
  return std::make_unique<ControllerNode>(setup, t, answer_delay);
}

}  // namespace rovercosim::runtime::detail
