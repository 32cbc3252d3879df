// RCP rover plant: 3D rigid multibody on a kinematic tree in reduced coordinates (floating
// body, 3 bogie joints, 6 wheel joints), CRBA + RNEA, linearly-implicit Euler with the
// terrain's interface Jacobian. Pure library: STL + Eigen only. See docs/plant.md.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>

#include <Eigen/Core>

#include "rovercosim/messages/rover.hpp"
#include "rovercosim/messages/wheel.hpp"
#include "rovercosim/plant/fixed_lu.hpp"
#include "rovercosim/plant/params.hpp"
#include "rovercosim/plant/spatial.hpp"

namespace rovercosim::plant {

inline constexpr int kNumBodies = 10;  ///< body 0 main body, 1..3 bogies, 4..9 wheels
inline constexpr int kNq = 16;         ///< position coordinates: p(3) quat wxyz(4) bogie(3) wheel(6)
inline constexpr int kNv = 15;         ///< velocity coordinates: body twist [omega; v] in body frame(6) bogie(3) wheel(6)
inline constexpr int kBogieQ = 7;      ///< first bogie angle index in q
inline constexpr int kWheelQ = 10;     ///< first wheel angle index in q
inline constexpr int kBogieV = 6;      ///< first bogie rate index in u
inline constexpr int kWheelV = 9;      ///< first wheel rate index in u

/// Generalised position vector (m, unit quaternion, rad).
using VecQ = Eigen::Matrix<double, kNq, 1>;
/// Generalised velocity vector (rad/s, m/s).
using VecV = Eigen::Matrix<double, kNv, 1>;
/// Generalised-velocity-space matrix (mass matrix in kg, kg m, kg m^2 entries).
using MatV = Eigen::Matrix<double, kNv, kNv>;
/// Linear (rows 0..2) and angular (rows 3..5) velocity Jacobian of a point: 6 x nv.
using PointJacobian = Eigen::Matrix<double, 6, kNv>;

// The terrain's reaction on a wheel is a WheelContact (messages/wheel.hpp), evaluated at state
// x_k in the wheel's contact frame: force_lon_N along e_lon (forward) at the wheel centre,
// force_lat_N along e_lat (left) at the contact patch, force_normal_N along the ground normal at
// the centre, resisting_torque_Nm about the axle opposing forward spin (applies -T * axle), and
// the Jacobian; the plant does not read its slip, sinkage and passes. The wheels' kinematics it
// computes are WheelStates.

/// Commands from the controller for one step.
struct PlantCommands {
  std::array<double, kWheelCount> wheel_speed_rad_s{};  ///< servo set-points (joint rates)
  std::array<double, kBogieCount> bogie_torque_Nm{};    ///< starboard, port, rear; + = nose-down (sides)
  double payload_position_m = 0.0;                     ///< sliding-payload layout x set-point (kSlidingPayload only)
};

/// Sensor readings at state x_k (ground frame G unless stated).
struct SensorOutput {
  std::array<double, kWheelCount> leg_normal_N{};          ///< normal reaction applied over the previous step
  std::array<double, kWheelCount> leg_tangential_N{};      ///< longitudinal reaction applied over the previous step
  std::array<double, kWheelCount> leg_lateral_N{};         ///< lateral reaction applied over the previous step
  std::array<double, kWheelCount> wheel_speed_rad_s{};     ///< wheel joint rates
  std::array<double, kBogieCount> bogie_angle_rad{};       ///< bogie joint angles (+ = nose-down for sides)
  std::array<double, kBogieCount> bogie_torque_Nm{};       ///< actual (lagged) bogie torques
  std::array<double, 3> body_position_m{};                ///< body origin
  std::array<double, 4> body_orientation_wxyz{};          ///< body -> G rotation quaternion
  std::array<double, 3> body_velocity_m_s{};              ///< body origin velocity
  std::array<double, 3> body_angular_velocity_rad_s{};    ///< body angular velocity
  double winch_tension_N = 0.0;                           ///< rope tension (drawbar pull) over the previous step
  double payload_position_m = 0.0;                        ///< payload layout x (mean x of the movable masses)
};

/// Inertial data of one body, in its own frame.
struct BodyInertia {
  double mass_kg = 0.0;                                ///< mass
  spatial::Vec3 com_m = spatial::Vec3::Zero();         ///< centre of mass in the body frame
  spatial::Mat3 inertia_com_kg_m2 = spatial::Mat3::Zero();  ///< rotational inertia about the CoM
};

/// Constant model: topology, joint frames, inertias, validated params. Read-only after construction.
class PlantModel {
 public:
  /// Validates params (throws std::invalid_argument) and derives the tree.
  explicit PlantModel(const PlantParams& params);

  PlantParams params;                                   ///< copy of the validated params
  std::array<int, kNumBodies> parent{};                 ///< parent body (-1 = ground for body 0)
  std::array<int, kNumBodies> joint_axis{};             ///< joint axis (0 = x, 1 = y) for bodies 1..9
  std::array<spatial::Vec3, kNumBodies> joint_offset_m{};  ///< joint origin in the parent frame (zero angle)
  std::array<BodyInertia, kNumBodies> inertia{};        ///< body inertias (body 0 without movable masses)
  std::array<spatial::Mat6, kNumBodies> spatial_inertia{};  ///< same, as spatial inertias
  std::array<spatial::RigidInertia, kNumBodies> rigid_inertia{};  ///< same, by parameters
  std::array<int, kWheelCount> wheel_bogie{};            ///< bogie body carrying each wheel
  spatial::Vec3 gravity_G_m_s2 = spatial::Vec3::Zero(); ///< gravity vector in G
  spatial::Vec3 front_attachment_B_m = spatial::Vec3::Zero();  ///< front attachment in body frame
  spatial::Vec3 rear_attachment_B_m = spatial::Vec3::Zero();   ///< rear attachment in body frame
  spatial::Vec3 winch_attachment_B_m = spatial::Vec3::Zero();  ///< rope attachment in body frame
};

/// Everything integrated or carried between steps: exactly what a checkpoint needs.
struct PlantState {
  VecQ q = VecQ::Zero();   ///< p_G_body (m), quat wxyz body->G, bogie angles, wheel angles (rad)
  VecV u = VecV::Zero();   ///< body twist in body frame [omega; v], bogie rates, wheel rates
  std::array<double, kBogieCount> bogie_torque_Nm{};   ///< actual bogie actuator torques (lag states)
  double payload_position_m = 0.0;                    ///< sliding-payload layout x
  std::array<WheelContact, kWheelCount> last_contact{};  ///< contact forces applied over the last step (Jacobian unused)
  std::array<double, kWheelCount> wheel_torque_Nm{};   ///< servo torques applied over the last step
  std::array<double, kWheelCount> wheel_servo_integral_Nm{};  ///< integral part of each wheel servo
  std::array<int, kWheelCount> wheel_servo_saturation{};  ///< servo at its limit over the last step: -1, 0, +1 (active-set start)
  double winch_tension_N = 0.0;                       ///< rope tension over the last step
  std::mt19937_64 rng;                                ///< sensor-noise generator
  double time_s = 0.0;                                ///< simulation time
};

/// A wheel's contact frame in G: its centre, axle, the ground normal, the rolling and lateral
/// directions in the ground plane.
struct ContactFrame {
  spatial::Vec3 centre_m, axle, n, e_lon, e_lat;
};

/// Preallocated scratch for the algorithms (no heap use in the hot path).
struct PlantWorkspace {
  std::array<spatial::Mat3, kNumBodies> R_G{};     ///< body -> G rotations
  std::array<spatial::Vec3, kNumBodies> p_G_m{};   ///< body origins in G
  std::array<spatial::Transform, kNumBodies> X_up{};  ///< parent -> body transforms (body 0: G -> body)
  std::array<spatial::Mat6, kNumBodies> I{};       ///< body spatial inertias (body 0 with movable masses)
  std::array<spatial::RigidInertia, kNumBodies> Ir{};  ///< body inertias by parameters (body 0 with movable masses)
  std::array<spatial::RigidInertia, kNumBodies> Icr{}; ///< composite inertias by parameters (CRBA)
  std::array<spatial::Mat6, kNumBodies> Ic{};      ///< composite inertias (CRBA)
  std::array<spatial::Vec6, kNumBodies> v{}, a{}, f{};  ///< RNEA velocities, accelerations, forces
  MatV M = MatV::Zero();                           ///< mass matrix
  MatV A = MatV::Zero();                           ///< step system matrix without the wheel servos
  MatV S = MatV::Zero();                           ///< step system matrix with the servos of the active set
  VecV bias = VecV::Zero();                        ///< C(q, u) + g(q)
  VecV rhs = VecV::Zero();                         ///< step right-hand side
  VecV tau = VecV::Zero();                         ///< step: generalised forces but the wheel servos
  std::array<Eigen::Matrix<double, 4, kNv>, kWheelCount> G{};   ///< wheel kinematic maps w = G u
  std::array<Eigen::Matrix<double, kNv, 4>, kWheelCount> B{};   ///< generalised-force maps tau = B F
  std::array<ContactFrame, kWheelCount> contact_frames{};        ///< with G and B
  PointJacobian J = PointJacobian::Zero();         ///< point Jacobian scratch
  FixedLu<kNv> lu;                                 ///< factorisation of the step matrix
  /// What the kinematics above (R_G ... I, Ir) and the wheel maps G, B were computed for: a step
  /// publishes x_k and then integrates from it, so the same configuration is asked for three
  /// times. Everything they depend on is in the key: the model, q and the payload position.
  struct KinematicsKey {
    const void* model = nullptr;
    VecQ q = VecQ::Constant(std::numeric_limits<double>::quiet_NaN());
    double payload_position_m = std::numeric_limits<double>::quiet_NaN();
    bool wheel_maps = false;  ///< G, B and the contact frames are filled for this key too
  } kinematics_key;
};

/// Why a step did not integrate.
enum class StepError {
  kNone,
  kNonFiniteContact,   ///< a contact input of wheel `index` is NaN/inf (`field` names it)
  kNonFiniteCommand,   ///< a command is NaN/inf (`field`, `index`)
  kBadTimeStep,        ///< dt not finite or outside (0, 0.1] s
  kSingularSystem,     ///< the step matrix could not be solved
  kNonFiniteState,     ///< the state is non-finite before or after the step
};

/// Result of step(): ok, or which input/quantity was bad. The state is unchanged when !ok().
struct StepStatus {
  StepError error = StepError::kNone;  ///< kNone = ok
  int index = -1;                      ///< wheel/bogie index when relevant
  const char* field = "";              ///< name of the offending field
  /// True when the step integrated.
  [[nodiscard]] bool ok() const { return error == StepError::kNone; }
  /// Human-readable description (allocates; not for the hot path).
  [[nodiscard]] std::string describe() const;
};

/// Initial state: level on the ground plane (slope frame), every wheel at initial sinkage, at rest.
PlantState initialState(const PlantModel& model);

/// Wheel kinematic outputs at state x_k.
void computeWheelKinematics(const PlantModel& model, PlantWorkspace& ws, const PlantState& state,
                            PerWheel<WheelState>& out);

/// Sensor readings at state x_k (advances the state's rng when noise is on).
void computeSensors(const PlantModel& model, PlantWorkspace& ws, PlantState& state, SensorOutput& out);

/// One linearly-implicit Euler step of dt_s with the contact inputs evaluated at x_k.
StepStatus step(const PlantModel& model, PlantWorkspace& ws, PlantState& state,
                const std::array<WheelContact, kWheelCount>& contact, const PlantCommands& commands,
                double dt_s);

// ---- helpers for tests and calibration ----

/// Forward kinematics: fills ws.R_G, ws.p_G_m, ws.X_up and ws.I (body inertia with movable masses).
/// Returns at once when ws already holds them for this model, q and payload position.
void updateKinematics(const PlantModel& model, PlantWorkspace& ws, const PlantState& state);

/// Mass matrix M(q) by CRBA into ws.M (calls updateKinematics).
void computeMassMatrix(const PlantModel& model, PlantWorkspace& ws, const PlantState& state);

/// Inverse dynamics by RNEA: tau = M(q) udot + C(q, u) + g(q) (calls updateKinematics).
VecV inverseDynamics(const PlantModel& model, PlantWorkspace& ws, const PlantState& state, const VecV& udot);

/// Velocity Jacobian (rows 0..2 linear, 3..5 angular, in G) of a point fixed to `body` at point_G_m;
/// needs updateKinematics first.
void pointJacobian(const PlantModel& model, const PlantWorkspace& ws, int body, const spatial::Vec3& point_G_m,
                   PointJacobian& J);

/// Total mass of the rover (kg).
double totalMass(const PlantModel& model);

/// Movable point masses (body frame positions, masses) for a payload layout x.
std::array<std::pair<spatial::Vec3, double>, 2> movableMasses(const PlantModel& model, double payload_position_m);

/// Whole-rover centre of mass in G at the given state (m).
spatial::Vec3 centerOfMass(const PlantModel& model, PlantWorkspace& ws, const PlantState& state);

/// Kinetic energy 0.5 u^T M u (J).
double kineticEnergy(const PlantModel& model, PlantWorkspace& ws, const PlantState& state);

/// Gravitational potential energy -sum m g_G . c (J), zero at the G origin.
double potentialEnergy(const PlantModel& model, PlantWorkspace& ws, const PlantState& state);

/// Hand statics on flat ground (isostatic, planar, symmetric) in wheel order FL FR ML MR RL RR (N).
/// bogie_torque_Nm: nose-down torque on each side bogie; payload defaults to the initial one.
std::array<double, kWheelCount> staticNormalForces(const PlantModel& model, double bogie_torque_Nm = 0.0,
                                                  std::optional<double> payload_position_m = std::nullopt);

}  // namespace rovercosim::plant
