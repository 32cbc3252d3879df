// Validation of the plant parameters: every check names the field, its value and the range.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rovercosim/plant/params.hpp"

namespace rovercosim::plant {
namespace {

void requireRange(const char* field, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    std::ostringstream msg;
    msg << field << " = " << value << " is outside the allowed range [" << lo << ", " << hi << "]";
    throw std::invalid_argument(msg.str());
  }
}

void requireOrder(const char* what, double lower, double upper) {
  if (!(lower < upper)) {
    std::ostringstream msg;
    msg << what << " must hold (got " << lower << " vs " << upper << ")";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

void RoverParams::validate() const {
  requireRange("rover.front_wheel_x_m", front_wheel_x_m, -2.0, 2.0);
  requireRange("rover.middle_wheel_x_m", middle_wheel_x_m, -2.0, 2.0);
  requireRange("rover.rear_wheel_x_m", rear_wheel_x_m, -2.0, 2.0);
  requireRange("rover.side_pivot_x_m", side_pivot_x_m, -2.0, 2.0);
  requireRange("rover.side_pivot_height_m", side_pivot_height_m, 0.0, 2.0);
  requireRange("rover.side_pivot_y_m", side_pivot_y_m, 0.0, 2.0);
  requireRange("rover.rear_pivot_height_m", rear_pivot_height_m, 0.0, 2.0);
  requireRange("rover.track_half_width_m", track_half_width_m, 0.05, 2.0);
  requireRange("rover.wheel_radius_m", wheel_radius_m, 0.01, 1.0);
  requireRange("rover.wheel_width_m", wheel_width_m, 0.01, 1.0);
  requireRange("rover.wheel_mass_kg", wheel_mass_kg, 0.01, 100.0);
  requireRange("rover.side_bogie_mass_kg", side_bogie_mass_kg, 0.01, 100.0);
  requireRange("rover.rear_bogie_mass_kg", rear_bogie_mass_kg, 0.01, 100.0);
  requireRange("rover.side_bogie_com_x_m", side_bogie_com_x_m, -2.0, 2.0);
  requireRange("rover.side_bogie_com_height_m", side_bogie_com_height_m, -1.0, 2.0);
  requireRange("rover.rear_bogie_com_height_m", rear_bogie_com_height_m, -1.0, 2.0);
  requireRange("rover.side_bogie_box_length_m", side_bogie_box_length_m, 0.001, 3.0);
  requireRange("rover.side_bogie_box_width_m", side_bogie_box_width_m, 0.001, 3.0);
  requireRange("rover.side_bogie_box_height_m", side_bogie_box_height_m, 0.001, 3.0);
  requireRange("rover.rear_bogie_box_length_m", rear_bogie_box_length_m, 0.001, 3.0);
  requireRange("rover.rear_bogie_box_width_m", rear_bogie_box_width_m, 0.001, 3.0);
  requireRange("rover.rear_bogie_box_height_m", rear_bogie_box_height_m, 0.001, 3.0);
  requireRange("rover.body_box_length_m", body_box_length_m, 0.01, 5.0);
  requireRange("rover.body_box_width_m", body_box_width_m, 0.01, 5.0);
  requireRange("rover.body_box_height_m", body_box_height_m, 0.01, 5.0);
  requireRange("rover.base_mass_kg", base_mass_kg, 1.0, 10000.0);
  requireRange("rover.com_x_m", com_x_m, -2.0, 2.0);
  requireRange("rover.com_height_m", com_height_m, 0.0, 3.0);
  requireRange("rover.body_origin_height_m", body_origin_height_m, 0.0, 3.0);
  requireRange("rover.movable_mass_kg", movable_mass_kg, 0.0, 1000.0);
  requireRange("rover.front_attachment_x_m", front_attachment_x_m, -2.0, 2.0);
  requireRange("rover.front_attachment_height_m", front_attachment_height_m, 0.0, 3.0);
  requireRange("rover.payload_height_m", payload_height_m, 0.0, 3.0);
  requireRange("rover.payload_min_x_m", payload_min_x_m, -2.0, 2.0);
  requireRange("rover.payload_max_x_m", payload_max_x_m, payload_min_x_m, 2.0);
  requireRange("rover.payload_initial_x_m", payload_initial_x_m, payload_min_x_m, payload_max_x_m);
  requireRange("rover.payload_rate_limit_m_s", payload_rate_limit_m_s, 0.0, 10.0);
  // Topology the statics and the tree assume: front > pivot > middle > rear.
  requireOrder("rover.middle_wheel_x_m < rover.side_pivot_x_m", middle_wheel_x_m, side_pivot_x_m);
  requireOrder("rover.side_pivot_x_m < rover.front_wheel_x_m", side_pivot_x_m, front_wheel_x_m);
  requireOrder("rover.rear_wheel_x_m < rover.middle_wheel_x_m", rear_wheel_x_m, middle_wheel_x_m);
  const double fixed_mass = 6.0 * wheel_mass_kg + 2.0 * side_bogie_mass_kg + rear_bogie_mass_kg;
  if (!(base_mass_kg - fixed_mass > 1.0)) {
    std::ostringstream msg;
    msg << "rover.base_mass_kg = " << base_mass_kg << " leaves no main-body mass: it must exceed "
        << fixed_mass + 1.0 << " kg (wheels, bogies + 1 kg)";
    throw std::invalid_argument(msg.str());
  }
}

void MotorParams::validate() const {
  requireRange("motor.velocity_gain_Nm_s_per_rad", velocity_gain_Nm_s_per_rad, 0.0, 1e5);
  requireRange("motor.integral_gain_Nm_per_rad", integral_gain_Nm_per_rad, 0.0, 1e7);
  requireRange("motor.torque_limit_Nm", torque_limit_Nm, 0.0, 1e4);
}

void BogieActuatorParams::validate() const {
  requireRange("bogie.time_constant_s", time_constant_s, 0.0, 100.0);
  requireRange("bogie.torque_limit_Nm", torque_limit_Nm, 0.0, 1e4);
}

void WinchParams::validate() const {
  requireRange("winch.speed_m_s", speed_m_s, -10.0, 10.0);
  requireRange("winch.attachment_x_m", attachment_x_m, -3.0, 3.0);
  requireRange("winch.attachment_height_m", attachment_height_m, -1.0, 3.0);
}

void SensorNoiseParams::validate() const {
  requireRange("noise.force_std_N", force_std_N, 0.0, 1e5);
  requireRange("noise.force_bias_N", force_bias_N, -1e5, 1e5);
  requireRange("noise.angle_std_rad", angle_std_rad, 0.0, 1.0);
  requireRange("noise.angle_bias_rad", angle_bias_rad, -1.0, 1.0);
  requireRange("noise.wheel_speed_std_rad_s", wheel_speed_std_rad_s, 0.0, 100.0);
  requireRange("noise.tension_std_N", tension_std_N, 0.0, 1e5);
}

void PlantParams::validate() const {
  rover.validate();
  motor.validate();
  bogie.validate();
  winch.validate();
  noise.validate();
  // Steeper than 60 degrees is outside what the terrain models are meant for.
  requireRange("slope_rad", slope_rad, -1.0472, 1.0472);
  requireRange("gravity_m_s2", gravity_m_s2, 0.0, 100.0);
  requireRange("initial_x_m", initial_x_m, -1e6, 1e6);
  requireRange("initial_y_m", initial_y_m, -1e6, 1e6);
  requireRange("initial_yaw_rad", initial_yaw_rad, -7.0, 7.0);
  requireRange("initial_sinkage_m", initial_sinkage_m, -1.0, rover.wheel_radius_m);
}

}  // namespace rovercosim::plant
