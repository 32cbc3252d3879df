// Field lists of the topic structs, in declaration order, shared by the vendor converters so
// every backend converts every field (X-macros). Each list calls
//   V(field)                    plain scalar (integers, doubles)
//   A(field)                    fixed array
//   S(field)                    string
//   E(field, EnumType, max)     enum sent as an octet holding its value, valid range [0, max]
// Keep in sync with services/include/rovercosim/services/messages.hpp and idl/rovercosim.idl;
// the transport tests round-trip every field and fail if one is missed.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "rovercosim/services/messages.hpp"

#define ROVERCOSIM_FIELDS_RunConfig(V, A, S, E) V(run_id) S(scenario_json) V(total_steps) V(dt_s)
#define ROVERCOSIM_FIELDS_RunControl(V, A, S, E) \
  V(run_id) E(command, RunCommand, 3) V(step) S(reason)
#define ROVERCOSIM_FIELDS_NodeStatus(V, A, S, E) \
  V(run_id) E(role, Role, 4) S(node_name) E(state, NodeState, 4) V(step) V(sequence) S(vendor) S(message)
#define ROVERCOSIM_FIELDS_WheelKinematics(V, A, S, E)                                              \
  V(run_id) V(step) V(time_s) A(position_x_m) A(position_y_m) A(heading_rad) A(v_lon_m_s) A(v_lat_m_s) \
  A(omega_rad_s) A(sinkage_m) A(sinkage_rate_m_s)
#define ROVERCOSIM_FIELDS_WheelContacts(V, A, S, E)                                                 \
  V(run_id) V(step) V(time_s) A(force_lon_N) A(force_lat_N) A(force_normal_N) A(resisting_torque_Nm) \
  A(slip) A(sinkage_m) A(passes) A(jacobian)
#define ROVERCOSIM_FIELDS_SensorReadings(V, A, S, E)                                                 \
  V(run_id) V(step) V(time_s) A(leg_normal_N) A(leg_tangential_N) A(leg_lateral_N) A(wheel_speed_rad_s) \
  A(bogie_angle_rad) A(bogie_torque_Nm) A(body_position_m) A(body_orientation_wxyz) A(body_velocity_m_s) \
  A(body_angular_velocity_rad_s) V(winch_tension_N) V(payload_position_m)
#define ROVERCOSIM_FIELDS_ActuatorCommands(V, A, S, E) \
  V(run_id) V(step) A(wheel_speed_rad_s) A(bogie_torque_Nm) V(payload_position_m)
#define ROVERCOSIM_FIELDS_RunResult(V, A, S, E) \
  V(run_id) E(status, RunStatus, 1) V(steps) S(failed_node) S(reason) S(summary_json)

namespace rovercosim::transport::detail {

/// Decodes an enum octet; a value outside [0, max] (a newer or broken peer) throws
/// std::invalid_argument naming the field.
template <class Enum>
Enum decodeEnum(std::uint8_t value, std::uint8_t max, std::string_view field) {
  if (value > max) {
    throw std::invalid_argument(std::string(field) + " = " + std::to_string(value) +
                                " received, allowed range [0, " + std::to_string(max) + "]");
  }
  return static_cast<Enum>(value);
}

}  // namespace rovercosim::transport::detail
