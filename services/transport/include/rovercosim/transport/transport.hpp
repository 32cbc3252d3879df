// The one transport interface of the co-simulation. Backends: in-memory (monolithic runs and
// tests), Fast DDS and Cyclone DDS (services/transport). Node code only ever sees this.
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "rovercosim/services/messages.hpp"

namespace rovercosim::services {

/// Quality of service classes. The mapping to vendor QoS lives in one place per backend and
/// is described by qosDescription().
enum class QosClass {
  kConfiguration,  ///< reliable, transient-local (durable), keep-last 1
  kStepData,       ///< reliable, volatile, keep-all: the logger must not lose a sample
  kStatus,         ///< reliable, volatile, keep-last 32 (heartbeats)
};

/// Compile-time description of a topic: its name and QoS class.
template <class T> struct TopicTraits;
#define ROVERCOSIM_TOPIC(Type, Name, Qos)                      \
  template <> struct TopicTraits<Type> {                        \
    static constexpr std::string_view name = Name;              \
    static constexpr QosClass qos = QosClass::Qos;              \
  };
ROVERCOSIM_TOPIC(RunConfig, "rovercosim/run_config", kConfiguration)
ROVERCOSIM_TOPIC(RunControl, "rovercosim/run_control", kConfiguration)
ROVERCOSIM_TOPIC(NodeStatus, "rovercosim/node_status", kStatus)
ROVERCOSIM_TOPIC(WheelKinematics, "rovercosim/wheel_kinematics", kStepData)
ROVERCOSIM_TOPIC(WheelContacts, "rovercosim/wheel_contacts", kStepData)
ROVERCOSIM_TOPIC(SensorReadings, "rovercosim/sensor_readings", kStepData)
ROVERCOSIM_TOPIC(ActuatorCommands, "rovercosim/actuator_commands", kStepData)
ROVERCOSIM_TOPIC(RunResult, "rovercosim/run_result", kConfiguration)
#undef ROVERCOSIM_TOPIC

/// Calls X(Type) for every topic type.
#define ROVERCOSIM_FOR_EACH_TOPIC(X) \
  X(RunConfig) X(RunControl) X(NodeStatus) X(WheelKinematics) X(WheelContacts) \
  X(SensorReadings) X(ActuatorCommands) X(RunResult)

/// Writes samples of one topic.
template <class T> class Writer {
 public:
  virtual ~Writer() = default;
  /// Publishes a sample; blocks only as reliable flow control requires.
  virtual void write(const T& sample) = 0;
  /// Number of matched readers right now.
  virtual std::size_t matchedReaders() const = 0;
};

/// Reads samples of one topic, in the order they were written by each writer.
template <class T> class Reader {
 public:
  virtual ~Reader() = default;
  /// Takes the next sample if there is one (non-blocking).
  virtual bool take(T& sample) = 0;
  /// Blocks until a sample is available or the timeout passes; true if one is available.
  virtual bool waitForData(std::chrono::nanoseconds timeout) = 0;
  /// Number of matched writers right now.
  virtual std::size_t matchedWriters() const = 0;
};

/// A participant on one domain. Creates typed writers and readers.
class Transport {
 public:
  virtual ~Transport() = default;
  /// "memory", "fastdds" or "cyclonedds".
  virtual std::string vendor() const = 0;
  /// Domain id of this participant (0 for memory).
  virtual int domainId() const = 0;

#define ROVERCOSIM_DECLARE_FACTORY(Type)                                \
  virtual std::unique_ptr<Writer<Type>> createWriter(const Type*) = 0;  \
  virtual std::unique_ptr<Reader<Type>> createReader(const Type*) = 0;
  ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_DECLARE_FACTORY)
#undef ROVERCOSIM_DECLARE_FACTORY

  /// Typed convenience: transport.writer<WheelKinematics>().
  template <class T> std::unique_ptr<Writer<T>> writer() { return createWriter(static_cast<const T*>(nullptr)); }
  template <class T> std::unique_ptr<Reader<T>> reader() { return createReader(static_cast<const T*>(nullptr)); }
};

/// Human-readable description of the QoS of a class (for docs and `--help`).
std::string qosDescription(QosClass qos);

}  // namespace rovercosim::services
