// The co-simulation's topics: one struct per topic, its field list, its name and QoS class.
// This is the one schema of the project. Everything else derives from it: the DDS converters
// (services/transport), the protobuf converters of the recordings (logger/), the sample checks
// (checks.hpp), and the DDS IDL and the step topics' protobuf, printed from the lists at build
// time (schema_text.hpp). Every step sample carries run_id and step: nothing is matched
// by arrival order. Frames: the ground (slope) frame, x forward along the slope, y left, z
// along the ground normal.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include "rovercosim/messages/rover.hpp"
#include "rovercosim/messages/wheel.hpp"

namespace rovercosim::messages {

using WheelArray = PerWheel<double>;
using BogieArray = PerBogie<double>;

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

/// Commands of the coordinator to all nodes.
enum class RunCommand : std::uint8_t { kNone = 0, kStart = 1, kStop = 2, kAbort = 3 };

/// Final outcome of a run.
enum class RunStatus : std::uint8_t { kCompleted = 0, kAborted = 1 };

/// Largest valid value of each enum (sent as an octet; a receiver rejects anything above).
template <class Enum> struct EnumTraits;
template <> struct EnumTraits<Role> { static constexpr std::uint8_t max = 4; };
template <> struct EnumTraits<NodeState> { static constexpr std::uint8_t max = 4; };
template <> struct EnumTraits<RunCommand> { static constexpr std::uint8_t max = 3; };
template <> struct EnumTraits<RunStatus> { static constexpr std::uint8_t max = 1; };

/// Run configuration, published once by the coordinator (durable).
struct RunConfig {
  std::uint64_t run_id = 0;
  std::string scenario_json;  ///< the validated scenario, canonical JSON
  std::uint64_t total_steps = 0;
  double dt_s = 0.0;
};

/// Commands of the coordinator to all nodes (durable, keep last).
struct RunControl {
  std::uint64_t run_id = 0;
  RunCommand command = RunCommand::kNone;
  std::uint64_t step = 0;  ///< step at which the command was issued
  std::string reason;      ///< for kAbort: what failed, naming the node
};

/// Heartbeat and state of one node (published periodically, every 100 ms).
struct NodeStatus {
  std::uint64_t run_id = 0;
  Role role = Role::kCoordinator;
  std::string node_name;  ///< unique per process, e.g. "terrain@host:pid"
  NodeState state = NodeState::kStarting;
  std::uint64_t step = 0;        ///< last step the node handled
  std::uint64_t sequence = 0;    ///< heartbeat counter
  std::string vendor;            ///< "fastdds", "cyclonedds" or "memory"
  std::string message;           ///< the node's report (JSON), or error text when kFailed
};

// A wheel topic: the step header, then an array per field of the per-wheel list LIST (wheel.hpp).
#define ROVERCOSIM_WHEEL_COLUMN_(f) WheelColumn<decltype(Wheel::f)> f{};
#define ROVERCOSIM_WHEEL_TOPIC_(Name, Wheel_, LIST) \
  struct Name {                                     \
    using Wheel = Wheel_;                           \
    std::uint64_t run_id = 0;                       \
    std::uint64_t step = 0;                         \
    double time_s = 0.0;                            \
    LIST(ROVERCOSIM_WHEEL_COLUMN_)                  \
  };
/// Plant -> terrain: wheel kinematics for state x_k, in the ground frame: one array per field of
/// WheelState, in wheel order.
ROVERCOSIM_WHEEL_TOPIC_(WheelKinematics, WheelState, ROVERCOSIM_WHEEL_STATE_FIELDS)
/// Terrain -> plant: contact wrenches for step k (answer to WheelKinematics of step k): one array
/// per field of WheelContact, in wheel order; the Jacobians wheel after wheel,
/// kInterfaceJacobianSize entries each.
ROVERCOSIM_WHEEL_TOPIC_(WheelContacts, WheelContact, ROVERCOSIM_WHEEL_CONTACT_FIELDS)
#undef ROVERCOSIM_WHEEL_TOPIC_
#undef ROVERCOSIM_WHEEL_COLUMN_

/// wheelOf(sample, i): wheel `i` of a wheel topic's sample as its struct; setWheel(sample, i, w):
/// the other way. Every field of the list, none by hand.
#define ROVERCOSIM_GET_WHEEL_FIELD_(f) w.f = columnValue<decltype(w.f)>(m.f, i);
#define ROVERCOSIM_SET_WHEEL_FIELD_(f) setColumnValue<decltype(w.f)>(m.f, i, w.f);
#define ROVERCOSIM_WHEEL_ACCESS_(Sample, Wheel, LIST)                                     \
  inline Wheel wheelOf(const Sample& m, int i) {                                         \
    Wheel w;                                                                             \
    LIST(ROVERCOSIM_GET_WHEEL_FIELD_)                                                    \
    return w;                                                                            \
  }                                                                                      \
  inline void setWheel(Sample& m, int i, const Wheel& w) { LIST(ROVERCOSIM_SET_WHEEL_FIELD_) }
ROVERCOSIM_WHEEL_ACCESS_(WheelKinematics, WheelState, ROVERCOSIM_WHEEL_STATE_FIELDS)
ROVERCOSIM_WHEEL_ACCESS_(WheelContacts, WheelContact, ROVERCOSIM_WHEEL_CONTACT_FIELDS)
#undef ROVERCOSIM_WHEEL_ACCESS_
#undef ROVERCOSIM_SET_WHEEL_FIELD_
#undef ROVERCOSIM_GET_WHEEL_FIELD_

/// Plant -> controller (and logger): sensor readings for state x_k.
struct SensorReadings {
  std::uint64_t run_id = 0;
  std::uint64_t step = 0;
  double time_s = 0.0;
  WheelArray leg_normal_N{};       ///< leg force-torque sensors: terrain reaction, normal
  WheelArray leg_tangential_N{};   ///< ... tangential (drawbar pull direction)
  WheelArray leg_lateral_N{};      ///< ... lateral
  WheelArray wheel_speed_rad_s{};  ///< wheel joint rates (relative to their bogie)
  BogieArray bogie_angle_rad{};
  BogieArray bogie_torque_Nm{};    ///< actual (lagged) actuator torque
  std::array<double, 3> body_position_m{};             ///< ground frame
  std::array<double, 4> body_orientation_wxyz{};       ///< unit quaternion, ground frame
  std::array<double, 3> body_velocity_m_s{};           ///< ground frame
  std::array<double, 3> body_angular_velocity_rad_s{}; ///< ground frame
  double winch_tension_N = 0.0;
  double payload_position_m = 0.0;  ///< along the body x axis
};

/// Controller -> plant: commands for step k (applied over [t_k, t_k+1]).
struct ActuatorCommands {
  std::uint64_t run_id = 0;
  std::uint64_t step = 0;
  WheelArray wheel_speed_rad_s{};
  BogieArray bogie_torque_Nm{};  ///< starboard, port, rear
  double payload_position_m = 0.0;
};

/// Final outcome of a run, published by the coordinator.
struct RunResult {
  std::uint64_t run_id = 0;
  RunStatus status = RunStatus::kCompleted;
  std::uint64_t steps = 0;
  std::string failed_node;
  std::string reason;
  std::string summary_json;
};

/// Progress of a run for observers (`rovercosim monitor`), published by the logger at most ~5 Hz
/// of wall time and once more when the recording ends. Best effort (QosClass::kObserver): the
/// run never waits for an observer; a lost sample is replaced by the next one.
struct RunProgress {
  std::uint64_t run_id = 0;
  std::uint64_t step = 0;         ///< last step recorded
  std::uint64_t total_steps = 0;
  double time_s = 0.0;            ///< simulation time of that step [s]
  std::uint64_t samples = 0;      ///< steps the means below are over (0: none since the last sample)
  double nfd_N = 0.0;             ///< eta (population form) of the mean wheel normal forces [N]
  double rover_slip = 0.0;        ///< 1 - v_body / (r * mean commanded wheel speed)
  double mean_slip = 0.0;         ///< mean of the six wheel slips
  double steps_per_s = 0.0;       ///< steps recorded per second of wall time since the last sample
};

// ---- field lists ------------------------------------------------------------------------------
// One list per topic, in declaration order (the order of the printed IDL and the field numbers
// 1, 2, ... of the printed protobuf). Each list calls, per field:
//   V(field)   scalar (integer or double)
//   A(field)   fixed-size array
//   S(field)   string
//   E(field)   enum, sent as an octet holding its value (EnumTraits<>::max is the largest)
#define ROVERCOSIM_FIELDS_RunConfig(V, A, S, E) V(run_id) S(scenario_json) V(total_steps) V(dt_s)
#define ROVERCOSIM_FIELDS_RunControl(V, A, S, E) V(run_id) E(command) V(step) S(reason)
#define ROVERCOSIM_FIELDS_NodeStatus(V, A, S, E) \
  V(run_id) E(role) S(node_name) E(state) V(step) V(sequence) S(vendor) S(message)
// The two wheel topics: their header, then an array per field of the per-wheel lists (wheel.hpp).
#define ROVERCOSIM_FIELDS_WheelKinematics(V, A, S, E) V(run_id) V(step) V(time_s) ROVERCOSIM_WHEEL_STATE_FIELDS(A)
#define ROVERCOSIM_FIELDS_WheelContacts(V, A, S, E) V(run_id) V(step) V(time_s) ROVERCOSIM_WHEEL_CONTACT_FIELDS(A)
#define ROVERCOSIM_FIELDS_SensorReadings(V, A, S, E)                                                 \
  V(run_id) V(step) V(time_s) A(leg_normal_N) A(leg_tangential_N) A(leg_lateral_N) A(wheel_speed_rad_s) \
  A(bogie_angle_rad) A(bogie_torque_Nm) A(body_position_m) A(body_orientation_wxyz) A(body_velocity_m_s) \
  A(body_angular_velocity_rad_s) V(winch_tension_N) V(payload_position_m)
#define ROVERCOSIM_FIELDS_ActuatorCommands(V, A, S, E) \
  V(run_id) V(step) A(wheel_speed_rad_s) A(bogie_torque_Nm) V(payload_position_m)
#define ROVERCOSIM_FIELDS_RunResult(V, A, S, E) \
  V(run_id) E(status) V(steps) S(failed_node) S(reason) S(summary_json)
#define ROVERCOSIM_FIELDS_RunProgress(V, A, S, E) \
  V(run_id) V(step) V(total_steps) V(time_s) V(samples) V(nfd_N) V(rover_slip) V(mean_slip) V(steps_per_s)

/// Calls X(Type) for every topic type.
#define ROVERCOSIM_FOR_EACH_TOPIC(X) \
  X(RunConfig) X(RunControl) X(NodeStatus) X(WheelKinematics) X(WheelContacts) \
  X(SensorReadings) X(ActuatorCommands) X(RunResult) X(RunProgress)
/// Calls X(Type) for the four step topics (one sample per step, recorded by the logger).
#define ROVERCOSIM_FOR_EACH_STEP_TOPIC(X) X(WheelKinematics) X(WheelContacts) X(SensorReadings) X(ActuatorCommands)

/// Calls visit(name, field) for every field of a topic sample, in list order. `field` is a
/// reference to the member (const for a const sample): scalars, std::array, std::string, enums.
#define ROVERCOSIM_VISIT_FIELD_(f) visit(std::string_view(#f), m.f);
#define ROVERCOSIM_FIELD_VISITOR_(Type)                                                            \
  template <class Visitor> void forEachField(Type& m, Visitor&& visit) {                           \
    ROVERCOSIM_FIELDS_##Type(ROVERCOSIM_VISIT_FIELD_, ROVERCOSIM_VISIT_FIELD_, ROVERCOSIM_VISIT_FIELD_, \
                             ROVERCOSIM_VISIT_FIELD_)                                              \
  }                                                                                                \
  template <class Visitor> void forEachField(const Type& m, Visitor&& visit) {                     \
    ROVERCOSIM_FIELDS_##Type(ROVERCOSIM_VISIT_FIELD_, ROVERCOSIM_VISIT_FIELD_, ROVERCOSIM_VISIT_FIELD_, \
                             ROVERCOSIM_VISIT_FIELD_)                                              \
  }
ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_FIELD_VISITOR_)
#undef ROVERCOSIM_FIELD_VISITOR_
#undef ROVERCOSIM_VISIT_FIELD_

/// Between a topic sample and a core's struct that carries some of its fields under the same
/// names (the plant's sensors and commands, the controller's input): fieldsInCommon counts the
/// fields of Topic's list that `To` can take from `From` by name, copyFieldsByName copies them.
/// A call site asserts that the count covers the core struct's members, so a field renamed on
/// one side does not go missing without a word.
#define ROVERCOSIM_COUNT_IF_BOTH_(f) \
  if constexpr (requires(const From& from, To& to) { to.f = from.f; }) ++n;
#define ROVERCOSIM_COPY_IF_BOTH_(f) \
  if constexpr (requires { to.f = from.f; }) to.f = from.f;
#define ROVERCOSIM_FIELDS_IN_COMMON_(Type)                                                        \
  if constexpr (std::is_same_v<Topic, Type>) {                                                    \
    ROVERCOSIM_FIELDS_##Type(ROVERCOSIM_COUNT_IF_BOTH_, ROVERCOSIM_COUNT_IF_BOTH_, ROVERCOSIM_COUNT_IF_BOTH_, \
                             ROVERCOSIM_COUNT_IF_BOTH_)                                           \
  }
#define ROVERCOSIM_COPY_BY_NAME_(Type)                                                            \
  if constexpr (std::is_same_v<Topic, Type>) {                                                    \
    ROVERCOSIM_FIELDS_##Type(ROVERCOSIM_COPY_IF_BOTH_, ROVERCOSIM_COPY_IF_BOTH_, ROVERCOSIM_COPY_IF_BOTH_, \
                             ROVERCOSIM_COPY_IF_BOTH_)                                            \
  }
template <class Topic, class From, class To> consteval std::size_t fieldsInCommon() {
  std::size_t n = 0;
  ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_FIELDS_IN_COMMON_)
  return n;
}
template <class Topic, class From, class To> void copyFieldsByName(const From& from, To& to) {
  ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_COPY_BY_NAME_)
}
#undef ROVERCOSIM_COPY_BY_NAME_
#undef ROVERCOSIM_FIELDS_IN_COMMON_
#undef ROVERCOSIM_COPY_IF_BOTH_
#undef ROVERCOSIM_COUNT_IF_BOTH_

// ---- topic names and QoS classes ------------------------------------------------------------

/// Quality of service classes. Each transport backend maps them to vendor QoS in one place.
enum class QosClass {
  kConfiguration,  ///< reliable, transient-local (durable), keep-last 1
  kStepData,       ///< reliable, volatile; writers keep the last kStepHistoryDepth, readers keep all
  kStatus,         ///< reliable, volatile, keep-last 32 (heartbeats)
  kObserver,       ///< best-effort, volatile, keep-last 1: a slow or absent reader never slows a writer
};

/// Step topics (kStepData): what a writer keeps for its readers, in samples. A reader that is
/// not one of the run's roles (a monitoring tool, a stopped process) and falls this far behind
/// loses the oldest samples instead of holding the writer (docs/distributed.md, "Outside
/// readers"). The run's roles never fall that far: plant, terrain and controller are in lock
/// step, and the plant waits while the logger's recorded step is kLoggerWindowSteps behind.
/// Small on purpose: a writer's proxy of a reader that never acknowledges holds this many
/// changes, and every write shifts and grows that list (Fast DDS 2.9 `ReaderProxy`); at 2048 a
/// slow or stopped outside reader cost a 4 s real-time run 1.2-1.8 s of CPU in the writers, at
/// 256 0.6-1.0 s (docs/NOTES.md, issue 28).
inline constexpr std::int32_t kStepHistoryDepth = 256;
/// The most steps the plant of a distributed run may be ahead of the step the logger last said
/// it recorded. Less than kStepHistoryDepth, with room for the steps in flight.
inline constexpr std::uint64_t kLoggerWindowSteps = 128;
/// Every node of a distributed run beats (NodeStatus, with its step) at least every this many
/// steps, besides its periodic heartbeat, so the step a coordinator names for a failed node is
/// that fresh even at thousands of steps per second.
inline constexpr std::uint64_t kStatusEverySteps = 128;
/// The logger beats every this many recorded steps: its beats are the plant's window, so a
/// plant at full speed rarely meets it.
inline constexpr std::uint64_t kLoggerStatusEverySteps = 32;
static_assert(kLoggerWindowSteps + 2 * kLoggerStatusEverySteps < static_cast<std::uint64_t>(kStepHistoryDepth),
              "the logger's window must fit in the step writers' history");

/// Compile-time description of a topic: its type name, topic name and QoS class.
template <class T> struct TopicTraits;
#define ROVERCOSIM_TOPIC_(Type, Name, Qos)                 \
  template <> struct TopicTraits<Type> {                    \
    static constexpr std::string_view type_name = #Type;    \
    static constexpr std::string_view name = Name;          \
    static constexpr QosClass qos = QosClass::Qos;          \
  };
ROVERCOSIM_TOPIC_(RunConfig, "rovercosim/run_config", kConfiguration)
ROVERCOSIM_TOPIC_(RunControl, "rovercosim/run_control", kConfiguration)
ROVERCOSIM_TOPIC_(NodeStatus, "rovercosim/node_status", kStatus)
ROVERCOSIM_TOPIC_(WheelKinematics, "rovercosim/wheel_kinematics", kStepData)
ROVERCOSIM_TOPIC_(WheelContacts, "rovercosim/wheel_contacts", kStepData)
ROVERCOSIM_TOPIC_(SensorReadings, "rovercosim/sensor_readings", kStepData)
ROVERCOSIM_TOPIC_(ActuatorCommands, "rovercosim/actuator_commands", kStepData)
ROVERCOSIM_TOPIC_(RunResult, "rovercosim/run_result", kConfiguration)
ROVERCOSIM_TOPIC_(RunProgress, "rovercosim/run_progress", kObserver)
#undef ROVERCOSIM_TOPIC_

/// The roles in Role order, and their names ("coordinator", "plant", ...).
inline constexpr std::array<std::string_view, 5> kRoleNames = {"coordinator", "plant", "terrain", "controller",
                                                               "logger"};
/// Name of a role, as on the command line (`--role plant`).
inline std::string roleName(Role role) {
  const auto i = static_cast<std::size_t>(role);
  return i < kRoleNames.size() ? std::string(kRoleNames[i]) : "role#" + std::to_string(i);
}
/// Inverse of roleName; throws std::invalid_argument naming `field` and the allowed names.
inline Role roleFromName(std::string_view name, std::string_view field = "role") {
  for (std::size_t i = 0; i < kRoleNames.size(); ++i) {
    if (kRoleNames[i] == name) return static_cast<Role>(i);
  }
  throw std::invalid_argument(std::string(field) + " = \"" + std::string(name) +
                              "\", allowed: coordinator, plant, terrain, controller, logger");
}

}  // namespace rovercosim::messages
