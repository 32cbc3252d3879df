// Constant, validated parameters of the RCP rover plant. All lengths in metres, masses in kg,
// angles in radians, times in seconds. Layout coordinates ("layout x/height") describe the
// rover at rest on flat ground with zero sinkage and zero bogie angles: x forward, y left,
// height above the ground plane.
#pragma once

#include <cstdint>

namespace rovercosim::plant {

/// Where the two movable masses sit (or one sliding payload of their combined mass).
enum class MassConfig { kFront, kMiddle, kRear, kSlidingPayload };

/// What carries the front attachment: the main body (docs/product.md §2.3's "front tip of the body"),
/// or the two side bogies, half of the attached mass each, so it loads the front and middle
/// wheels through the bogie lever instead of through the side pivots (docs/calibration.md,
/// "Mass mounting"). The rear attachment and the sliding payload are always on the body.
enum class FrontMount { kBody, kSideBogies };

/// The movable masses the calibrated CoM layout (RoverParams::com_x_m, com_height_m) refers to:
/// the study's two 11.25 kg masses [kg].
inline constexpr double kReferenceMovableMassKg = 11.25;

/// Rover geometry, masses and inertias (see docs/plant.md for the table and figure).
struct RoverParams {
  // Layout calibrated against the study (docs/calibration.md, "Third pass").
  double front_wheel_x_m = 0.696;        ///< layout x of the front wheel centres (calibrated)
  double middle_wheel_x_m = 0.377;       ///< layout x of the middle wheel centres (calibrated)
  double rear_wheel_x_m = -0.448;        ///< layout x of the rear wheel centres (= rear pivot x, calibrated)
  double side_pivot_x_m = 0.443;         ///< layout x of the side-bogie pivots (calibrated)
  double side_pivot_height_m = 0.054;    ///< layout height of the side-bogie pivots (calibrated)
  double side_pivot_y_m = 0.425;         ///< |y| of the side-bogie pivots
  double rear_pivot_height_m = 0.30;     ///< layout height of the rear-bogie roll pivot (at x = rear_wheel_x_m, y = 0)
  double track_half_width_m = 0.425;     ///< |y| of all six wheel centres
  double wheel_radius_m = 0.175;         ///< wheel radius
  double wheel_width_m = 0.15;           ///< wheel width
  double wheel_mass_kg = 2.55;           ///< mass of one wheel (solid cylinder)
  double side_bogie_mass_kg = 5.0;       ///< mass of one side bogie (without its wheels)
  double rear_bogie_mass_kg = 5.0;       ///< mass of the rear bogie (without its wheels)
  double side_bogie_com_x_m = 0.5365;    ///< layout x of a side bogie's CoM (midway between its wheels)
  double side_bogie_com_height_m = 0.213;  ///< layout height of a side bogie's CoM
  double rear_bogie_com_height_m = 0.2375; ///< layout height of the rear bogie's CoM (x = rear_wheel_x_m, y = 0)
  double side_bogie_box_length_m = 0.55;   ///< side bogie inertia box, x extent
  double side_bogie_box_width_m = 0.05;    ///< side bogie inertia box, y extent
  double side_bogie_box_height_m = 0.08;   ///< side bogie inertia box, z extent
  double rear_bogie_box_length_m = 0.08;   ///< rear bogie inertia box, x extent
  double rear_bogie_box_width_m = 0.85;    ///< rear bogie inertia box, y extent
  double rear_bogie_box_height_m = 0.08;   ///< rear bogie inertia box, z extent
  double body_box_length_m = 1.2;          ///< main body inertia box, x extent
  double body_box_width_m = 0.6;           ///< main body inertia box, y extent
  double body_box_height_m = 0.25;         ///< main body inertia box, z extent
  /// The rover without its movable masses: w_t/g − 2 × 11.25 kg = 122.73 kg (study: w_t =
  /// 1424.7 N at g = 9.81 with the two 11.25 kg masses, "nearly 125 kg" without them).
  double base_mass_kg = 1424.7 / 9.81 - 2.0 * kReferenceMovableMassKg;
  /// Whole-rover CoM layout x with two kReferenceMovableMassKg masses in Middle config (the
  /// body CoM is solved for it; calibrated). Heavier movable masses add to it, the body stays.
  double com_x_m = 0.241;
  double com_height_m = 0.201;             ///< the same CoM's layout height (calibrated)
  double body_origin_height_m = 0.30;      ///< layout height of the main body frame origin (x = 0, y = 0)
  double movable_mass_kg = kReferenceMovableMassKg;  ///< each of the two movable masses (a payload adds weight)
  double front_attachment_x_m = 0.646;     ///< layout x of the front attachment (calibrated)
  double front_attachment_height_m = 0.30; ///< layout height of the front attachment
  FrontMount front_attachment_mount = FrontMount::kSideBogies;  ///< what carries the front attachment
  MassConfig mass_config = MassConfig::kMiddle;  ///< placement of the movable masses
  double payload_height_m = 0.35;          ///< layout height of the sliding payload (2 x movable_mass_kg)
  double payload_min_x_m = -0.59;          ///< lowest allowed payload layout x
  double payload_max_x_m = 0.60;           ///< highest allowed payload layout x
  double payload_initial_x_m = 0.005;      ///< payload layout x at t = 0
  double payload_rate_limit_m_s = 0.05;    ///< max payload speed along x

  /// Whole rover: base_mass_kg + 2 movable_mass_kg (w_t/g = 145.23 kg with the default masses).
  double totalMassKg() const { return base_mass_kg + 2.0 * movable_mass_kg; }

  /// Throws std::invalid_argument naming the field, value and allowed range.
  void validate() const;
};

/// Wheel motors: angular-velocity servos with torque saturation.
struct MotorParams {
  /// Velocity servo: torque = K_v (w_cmd - w) + integral, the integral growing at K_i (w_cmd - w)
  /// (a geared motor's speed loop: zero steady-state speed error, holds a wheel on a slope).
  double velocity_gain_Nm_s_per_rad = 200.0;  ///< K_v; 0 makes the wheels passive
  double integral_gain_Nm_per_rad = 2000.0;   ///< K_i; 0 gives a pure damping servo
  /// |torque| limit (also bounds the integral). 100 N m: on the Table 2 slopes at the study's
  /// 87 % slip a middle wheel carrying ~500 N needs ~50 N m; 40 N m stalled it.
  double torque_limit_Nm = 100.0;
  /// Throws std::invalid_argument naming the field, value and allowed range.
  void validate() const;
};

/// Torque actuators between the body and the bogies (starboard, port, rear).
struct BogieActuatorParams {
  double time_constant_s = 0.05;  ///< first-order lag on the commanded torque (0 = none)
  double torque_limit_Nm = 60.0;  ///< |commanded torque| limit
  /// Throws std::invalid_argument naming the field, value and allowed range.
  void validate() const;
};

/// Drawbar-pull winch: a rope parallel to ground x holding the attachment point's x speed.
struct WinchParams {
  bool enabled = false;               ///< off by default
  double speed_m_s = 0.027;           ///< held ground-frame x speed v_t
  double attachment_x_m = 0.0;        ///< layout x of the rope attachment (default: body origin)
  double attachment_height_m = 0.30;  ///< layout height of the rope attachment (default: body origin)
  /// Throws std::invalid_argument naming the field, value and allowed range.
  void validate() const;
};

/// Optional Gaussian noise and constant bias on the sensors (seeded, deterministic).
struct SensorNoiseParams {
  bool enabled = false;             ///< off by default
  std::uint64_t seed = 1;           ///< seed of the std::mt19937_64 carried in the state
  double force_std_N = 0.0;         ///< leg force noise standard deviation
  double force_bias_N = 0.0;        ///< leg force bias
  double angle_std_rad = 0.0;       ///< bogie angle noise standard deviation
  double angle_bias_rad = 0.0;      ///< bogie angle bias
  double wheel_speed_std_rad_s = 0.0;  ///< wheel speed noise standard deviation
  double tension_std_N = 0.0;       ///< winch tension noise standard deviation
  /// Throws std::invalid_argument naming the field, value and allowed range.
  void validate() const;
};

/// Everything the plant needs that is constant during a run.
struct PlantParams {
  RoverParams rover;
  MotorParams motor;
  BogieActuatorParams bogie;
  WinchParams winch;
  SensorNoiseParams noise;
  double slope_rad = 0.0;          ///< ground inclination about y (x points uphill)
  double gravity_m_s2 = 9.81;      ///< gravitational acceleration magnitude
  double initial_x_m = 0.0;        ///< ground-frame x of the body origin at t = 0
  double initial_y_m = 0.0;        ///< ground-frame y of the body origin at t = 0
  double initial_yaw_rad = 0.0;    ///< heading of the body about the ground normal at t = 0
  double initial_sinkage_m = 0.0;  ///< every wheel's sinkage at t = 0
  /// Throws std::invalid_argument naming the field, value and allowed range.
  void validate() const;
};

}  // namespace rovercosim::plant
