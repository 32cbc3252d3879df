// Telemetry recordings of a run: the MCAP recorder fed by the logger (one protobuf channel per
// step topic plus a run header), and the reader that turns a recording, complete or cut by a
// crash, back into the per-step records the summary, CSV export, plots, compare and replay use.
//
// Times in the file: log_time = simulation time of the sample [ns] (t_k = k dt; commands carry
// the time of the step they are applied from), publish_time = wall clock when the logger wrote
// it [ns since 1970 UTC], sequence = step index k (the run header has sequence 0, log time 0).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rovercosim/logger/mcap_reader.hpp"
#include "rovercosim/logger/mcap_writer.hpp"
#include "rovercosim/logger/scene.hpp"
#include "rovercosim/logger/summary.hpp"

namespace rovercosim::logger {

/// Channel topics of a recording: the run header, and the step topics under their DDS names.
inline constexpr std::string_view kTopicRunHeader = "rovercosim/run_header";
inline constexpr std::string_view kTopicWheelKinematics = messages::TopicTraits<messages::WheelKinematics>::name;
inline constexpr std::string_view kTopicWheelContacts = messages::TopicTraits<messages::WheelContacts>::name;
inline constexpr std::string_view kTopicSensorReadings = messages::TopicTraits<messages::SensorReadings>::name;
inline constexpr std::string_view kTopicActuatorCommands = messages::TopicTraits<messages::ActuatorCommands>::name;
/// The 3D scene (foxglove.SceneUpdate) and its frames (foxglove.FrameTransforms), scene.hpp.
inline constexpr std::string_view kTopicScene = "rovercosim/scene";
inline constexpr std::string_view kTopicTransforms = "rovercosim/tf";

/// What a recording says about its run (message RunHeader of idl/telemetry.proto.in).
struct RunHeaderInfo {
  std::uint64_t run_id = 0;
  std::string scenario_name;
  std::string scenario_json;          ///< validated scenario, canonical JSON
  std::string software_version;       ///< rovercosim version that wrote the file
  std::string vendors = "memory";     ///< transport(s) of the run
  std::string mode = "monolithic";    ///< "monolithic" or "distributed"
  std::uint64_t start_time_unix_ns = 0;  ///< wall-clock start [ns since 1970 UTC]
  std::uint64_t total_steps = 0;      ///< steps the run was configured for
  double settle_s = 0.0;              ///< wheels held and actuators off before this time [s]
  SummaryConfig summary;              ///< dt, the steady-state windows [s], wheel radius [m]
};

/// Version string of this build of rovercosim (the project version).
std::string softwareVersion();

/// A channel of a recording or a live view: topic and protobuf schema.
struct TelemetryChannel {
  std::string topic;
  ProtobufSchema schema;
};

/// The channels of a run's telemetry, in this order: run header, the four step topics (kinematics,
/// contacts, sensors, commands), and with `scene` the scene and its transforms.
std::vector<TelemetryChannel> telemetryChannels(bool scene);

/// The run header serialized (rovercosim.telemetry.RunHeader); a zero start time or an empty
/// version are filled in (now, this build).
std::string encodeRunHeader(const RunHeaderInfo& header);

/// One step's four samples serialized as a recording stores them, into `out` (kinematics,
/// contacts, sensors, commands); the strings are reused (no allocation once warmed up).
void encodeStep(const StepRecord& record, std::array<std::string, 4>& out);

/// Steps between two scene frames of a recording: 20 frames per simulated second (at least 1).
std::uint64_t sceneEverySteps(double dt_s);

/// Writes one run's telemetry.mcap: schemas (FileDescriptorSet) and channels at construction,
/// the run header first, then four messages per step, and with a scene geometry the 3D scene
/// every sceneEverySteps(dt) steps (scene.hpp). Chunks are committed and fflush'ed at
/// least every params.chunk_wall_time_s of wall time while steps arrive (crash loss bounded).
class McapRecorder final : public StepSink {
 public:
  /// Creates `path`; throws std::runtime_error when it cannot be written.
  McapRecorder(const std::string& path, const RunHeaderInfo& header, McapWriterParams params = {},
               std::optional<SceneGeometry> scene = std::nullopt);
  /// Records the four samples of one step.
  void onStep(const StepRecord& record) override;
  /// Commits the open chunk and writes the summary section and footer. Idempotent.
  void close() override;
  /// Messages written so far (header included).
  std::uint64_t messagesWritten() const { return writer_.statistics().message_count; }
  /// Bytes committed to the file so far [bytes].
  std::uint64_t bytesWritten() const { return writer_.bytesWritten(); }

 private:
  McapWriter writer_;
  std::array<std::uint16_t, 4> ch_step_{};  // kinematics, contacts, sensors, commands
  std::array<std::string, 4> payloads_;     // serialized samples, reused
  std::optional<SceneBuilder> scene_;
  std::uint16_t ch_scene_ = 0, ch_tf_ = 0;
  std::uint64_t scene_every_ = 1;
};

/// A recording read back: header, the steps for which all four samples are present (in step
/// order), and what the file reader found (truncation, counts).
struct Recording {
  bool has_header = false;        ///< the run_header message was read
  RunHeaderInfo header;
  std::vector<StepRecord> steps;  ///< complete steps, ascending step index
  std::uint64_t partial_steps = 0;  ///< steps with some but not all four samples (cut files)
  McapReadResult file;            ///< schemas, channels, statistics, truncation (messages cleared)
  std::map<std::string, std::uint64_t> messages_per_topic;  ///< messages read per topic
  std::uint64_t first_log_time_ns = 0, last_log_time_ns = 0;  ///< over step messages [ns]
  /// Wall clock over every rovercosim message, header included [ns since 1970 UTC]; 0 when
  /// the writer stored none (publish_time 0).
  std::uint64_t first_publish_time_ns = 0, last_publish_time_ns = 0;
};

/// Simulation time a recording covers. Step k stands for [t_k, t_k + dt): an 8 s run has steps
/// at 0 .. 7.999 s and covers 0 .. 8 s.
struct RecordingSpan {
  std::uint64_t steps = 0;             ///< complete steps
  double first_step_s = 0.0, last_step_s = 0.0;  ///< times of the first and last complete step
  double dt_s = 0.0;                   ///< step (summaryConfigOf)
  double start_s = 0.0, end_s = 0.0;   ///< covered: first_step_s .. last_step_s + dt_s
  double duration_s() const { return end_s - start_s; }
};

/// Reads `path` (tolerates a file cut at any byte). Throws std::invalid_argument naming the
/// file when it is missing, not MCAP, or holds none of the rovercosim channels.
Recording readRecording(const std::string& path);

/// Span of the complete steps of `recording` (all zero when it holds none).
RecordingSpan recordingSpan(const Recording& recording);

/// Steady-state window and constants for the summary of a recording: the header's, or when
/// the header is missing the whole recording with dt from the step times.
SummaryConfig summaryConfigOf(const Recording& recording);

/// Summary of a recording over the window of `config` (same numbers as the run's summary.json;
/// sim_time_s = steps * dt as the runner reports it).
RunSummary summarizeRecording(const Recording& recording, const SummaryConfig& config);

}  // namespace rovercosim::logger
