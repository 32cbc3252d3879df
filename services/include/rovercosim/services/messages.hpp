// Domain structs of the co-simulation topics. These are the project's own types: the numerical
// cores never see them, and the DDS backends convert them to and from the vendors' generated
// types at the transport boundary only (services/transport). One struct per topic, mirroring
// idl/rovercosim.idl field by field. Every step sample carries run_id and step: nothing is
// matched by arrival order.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace rovercosim::services {

/// Number of wheels. Wheel order everywhere: FL FR ML MR RL RR
/// (front-left = port front, front-right = starboard front, middle, rear).
inline constexpr int kWheelCount = 6;
/// Number of bogies. Order: starboard (right), port (left), rear.
inline constexpr int kBogieCount = 3;
/// Entries of one wheel's interface Jacobian: 4 outputs x 4 inputs, row-major.
/// Rows: force_lon_N, force_lat_N, force_normal_N, resisting_torque_Nm.
/// Columns: v_lon_m_s, v_lat_m_s, omega_rad_s, sinkage_rate_m_s.
inline constexpr int kJacobianSize = 16;

using WheelArray = std::array<double, kWheelCount>;

/// Roles of the processes in a run.
enum class Role : std::uint8_t { kCoordinator = 0, kPlant = 1, kTerrain = 2, kController = 3, kLogger = 4 };

/// Life cycle of a node as it reports it on the status topic.
enum class NodeState : std::uint8_t {
  kStarting = 0,  ///< process up, waiting for the run configuration
  kReady = 1,     ///< configured and matched, waiting for start
  kRunning = 2,
  kDone = 3,      ///< finished its part of the run cleanly
  kFailed = 4,    ///< stopped on an error (message says why)
};

/// Run configuration, published once by the coordinator (durable).
struct RunConfig {
  std::uint64_t run_id = 0;
  std::string scenario_json;  ///< the validated scenario, canonical JSON
  std::uint64_t total_steps = 0;
  double dt_s = 0.0;
};

/// Commands of the coordinator to all nodes (durable, keep last).
enum class RunCommand : std::uint8_t { kNone = 0, kStart = 1, kStop = 2, kAbort = 3 };
struct RunControl {
  std::uint64_t run_id = 0;
  RunCommand command = RunCommand::kNone;
  std::uint64_t step = 0;  ///< step at which the command was issued
  std::string reason;      ///< for kAbort: what failed, naming the node
};

/// Heartbeat and state of one node (published periodically, e.g. every 100 ms).
struct NodeStatus {
  std::uint64_t run_id = 0;
  Role role = Role::kCoordinator;
  std::string node_name;  ///< unique per process, e.g. "terrain@host:pid"
  NodeState state = NodeState::kStarting;
  std::uint64_t step = 0;        ///< last step the node handled
  std::uint64_t sequence = 0;    ///< heartbeat counter
  std::string vendor;            ///< "fastdds", "cyclonedds" or "memory"
  std::string message;           ///< error text when kFailed
};

/// Plant -> terrain: wheel kinematics for state x_k, in the ground (slope) frame:
/// x forward along the slope, y left, z along the ground normal.
struct WheelKinematics {
  std::uint64_t run_id = 0;
  std::uint64_t step = 0;
  double time_s = 0.0;
  WheelArray position_x_m{};       ///< wheel centre projected on the ground plane
  WheelArray position_y_m{};
  WheelArray heading_rad{};        ///< direction of the wheel's longitudinal axis about z
  WheelArray v_lon_m_s{};          ///< wheel-centre velocity along the wheel's longitudinal axis
  WheelArray v_lat_m_s{};          ///< contact-patch velocity along the lateral (axle, projected) axis
  WheelArray omega_rad_s{};        ///< absolute spin rate about the axle, positive forward
  WheelArray sinkage_m{};          ///< depth of the lowest rim point below the soil surface
  WheelArray sinkage_rate_m_s{};   ///< d(sinkage)/dt
};

/// Terrain -> plant: contact wrenches for step k (answer to WheelKinematics of step k).
struct WheelContacts {
  std::uint64_t run_id = 0;
  std::uint64_t step = 0;
  double time_s = 0.0;
  WheelArray force_lon_N{};            ///< drawbar pull, along the wheel's longitudinal axis
  WheelArray force_lat_N{};            ///< lateral force, along the wheel's lateral axis
  WheelArray force_normal_N{};         ///< along the ground normal
  WheelArray resisting_torque_Nm{};    ///< about the axle, opposing forward spin
  WheelArray slip{};                   ///< longitudinal slip used, in [-1, 1]
  WheelArray sinkage_m{};              ///< echo of the sinkage the forces belong to
  std::array<std::int32_t, kWheelCount> passes{};  ///< previous passes on the cell read
  std::array<double, kWheelCount * kJacobianSize> jacobian{};  ///< see kJacobianSize
};

/// Plant -> controller (and logger): sensor readings for state x_k.
struct SensorReadings {
  std::uint64_t run_id = 0;
  std::uint64_t step = 0;
  double time_s = 0.0;
  WheelArray leg_normal_N{};       ///< leg force-torque sensors: terrain reaction, normal
  WheelArray leg_tangential_N{};   ///< ... tangential (drawbar pull direction)
  WheelArray leg_lateral_N{};      ///< ... lateral
  WheelArray wheel_speed_rad_s{};  ///< wheel joint rates (relative to their bogie)
  std::array<double, kBogieCount> bogie_angle_rad{};
  std::array<double, kBogieCount> bogie_torque_Nm{};  ///< actual (lagged) actuator torque
  std::array<double, 3> body_position_m{};            ///< ground frame
  std::array<double, 4> body_orientation_wxyz{};      ///< unit quaternion, ground frame
  std::array<double, 3> body_velocity_m_s{};          ///< ground frame
  std::array<double, 3> body_angular_velocity_rad_s{};///< ground frame
  double winch_tension_N = 0.0;
  double payload_position_m = 0.0;  ///< along the body x axis
};

/// Controller -> plant: commands for step k (applied over [t_k, t_k+1]).
struct ActuatorCommands {
  std::uint64_t run_id = 0;
  std::uint64_t step = 0;
  WheelArray wheel_speed_rad_s{};
  std::array<double, kBogieCount> bogie_torque_Nm{};  ///< starboard, port, rear
  double payload_position_m = 0.0;
};

/// Final outcome of a run, published by the coordinator.
enum class RunStatus : std::uint8_t { kCompleted = 0, kAborted = 1 };
struct RunResult {
  std::uint64_t run_id = 0;
  RunStatus status = RunStatus::kCompleted;
  std::uint64_t steps = 0;
  std::string failed_node;
  std::string reason;
  std::string summary_json;
};

}  // namespace rovercosim::services
