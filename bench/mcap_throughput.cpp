// MCAP writer/reader throughput for the telemetry load the logger sees: ~300-byte protobuf
// payloads, 4 messages per simulated millisecond (1 kHz step x 4 topics).
// Second part: the real recorder (logger::McapRecorder, protobuf of telemetry.proto) fed with
// full StepRecords, as the logger node does: messages/s, MB/s and recording size per simulated s.
// Usage: bench_mcap [SIM_SECONDS=60] [PAYLOAD_BYTES=300] [OUT_FILE=/tmp/bench_mcap.mcap]
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "rovercosim/logger/mcap_reader.hpp"
#include "rovercosim/logger/mcap_writer.hpp"
#include "rovercosim/logger/telemetry.hpp"

namespace rl = rovercosim::logger;

namespace {

// Real recorder on StepRecords whose values change every step (no repeated payloads).
bool benchRecorder(double sim_seconds, const std::string& path) {
  const auto steps = static_cast<std::uint64_t>(sim_seconds * 1000.0);
  rl::RunHeaderInfo header;
  header.scenario_name = "bench";
  header.scenario_json = std::string(1500, ' ');  // about the size of a canonical scenario
  header.total_steps = steps;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  rl::StepRecord r;
  const auto fill = [&](auto& a) { for (auto& v : a) v = u(rng); };
  const auto t0 = std::chrono::steady_clock::now();
  std::uint64_t messages = 0;
  {
    rl::McapRecorder rec(path, header);
    for (std::uint64_t k = 0; k < steps; ++k) {
      const double t = static_cast<double>(k) * 1e-3;
      r.kinematics.step = r.contacts.step = r.sensors.step = r.commands.step = k;
      r.kinematics.time_s = r.contacts.time_s = r.sensors.time_s = t;
      fill(r.kinematics.position_x_m), fill(r.kinematics.v_lon_m_s), fill(r.kinematics.omega_rad_s);
      fill(r.kinematics.sinkage_m), fill(r.contacts.force_normal_N), fill(r.contacts.force_lon_N);
      fill(r.contacts.slip), fill(r.contacts.jacobian), fill(r.sensors.leg_normal_N);
      fill(r.sensors.body_position_m), fill(r.commands.wheel_speed_rad_s), fill(r.commands.bogie_torque_Nm);
      rec.onStep(r);
    }
    rec.close();
    messages = rec.messagesWritten();
  }
  const double write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto file_bytes = static_cast<double>(std::filesystem::file_size(path));
  const auto t1 = std::chrono::steady_clock::now();
  const rl::Recording back = rl::readRecording(path);
  const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  std::printf("bench_mcap recorder: McapRecorder, StepRecords at 1 kHz (4 protobuf messages per step)\n");
  std::printf("  messages                 %llu (%.0f bytes per step)\n", static_cast<unsigned long long>(messages),
              file_bytes / static_cast<double>(steps));
  std::printf("  record                   %.3f s  %.3g msg/s  %.1f MB/s  (%.0fx real time)\n", write_s,
              static_cast<double>(messages) / write_s, file_bytes / write_s / 1e6, sim_seconds / write_s);
  std::printf("  read + decode            %.3f s  %.3g steps/s\n", read_s, static_cast<double>(back.steps.size()) / read_s);
  std::printf("  recording size           %.2f MB  = %.1f kB per simulated s\n", file_bytes / 1e6,
              file_bytes / sim_seconds / 1e3);
  std::filesystem::remove(path);
  return back.steps.size() == steps && !back.file.truncated;
}

}  // namespace

int main(int argc, char** argv) {
  const double sim_seconds = argc > 1 ? std::stod(argv[1]) : 60.0;
  const std::size_t payload_bytes = argc > 2 ? std::stoul(argv[2]) : 300;
  const std::string path = argc > 3 ? argv[3] : (std::filesystem::temp_directory_path() / "bench_mcap.mcap").string();
  constexpr int kTopics = 4;
  constexpr std::uint64_t kStepNs = 1'000'000;  // 1 ms simulated step
  const auto steps = static_cast<std::uint64_t>(sim_seconds * 1000.0);

  // Payloads vary per message so nothing downstream can cheat on repeated bytes.
  std::mt19937 rng(42);
  std::vector<std::vector<std::uint8_t>> payloads(64, std::vector<std::uint8_t>(payload_bytes));
  for (auto& p : payloads) for (auto& b : p) b = static_cast<std::uint8_t>(rng());

  rl::McapWriterParams params;  // defaults: 1 MiB or 0.5 s of log time per chunk
  const auto t0 = std::chrono::steady_clock::now();
  std::uint64_t messages = 0;
  {
    rl::McapWriter w(path, "", "rovercosim-bench", params);
    const auto schema = w.addSchema("bench.Payload", "protobuf", std::string(2000, '\x01'));
    std::uint16_t ch[kTopics];
    for (int t = 0; t < kTopics; ++t) ch[t] = w.addChannel(schema, "/bench/topic" + std::to_string(t));
    for (std::uint64_t k = 0; k < steps; ++k) {
      for (int t = 0; t < kTopics; ++t) {
        const auto& p = payloads[messages % payloads.size()];
        w.write(ch[t], static_cast<std::uint32_t>(k), k * kStepNs, k * kStepNs, p);
        ++messages;
      }
    }
    w.close();
  }
  const double write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto file_bytes = static_cast<double>(std::filesystem::file_size(path));
  const double payload_total = static_cast<double>(messages * payload_bytes);

  const auto t1 = std::chrono::steady_clock::now();
  const auto r = rl::readMcapFile(path);
  const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();

  std::printf("bench_mcap: %.1f simulated s, %d topics x 1 kHz, %zu-byte payloads\n", sim_seconds, kTopics,
              payload_bytes);
  std::printf("  messages                 %llu (%llu chunks)\n", static_cast<unsigned long long>(messages),
              static_cast<unsigned long long>(r.chunk_count));
  std::printf("  write                    %.3f s  %.3g msg/s  %.1f MB/s (file bytes)  %.1f MB/s (payload)\n",
              write_s, static_cast<double>(messages) / write_s, file_bytes / write_s / 1e6,
              payload_total / write_s / 1e6);
  std::printf("  read (sequential, CRCs)  %.3f s  %.3g msg/s  %.1f MB/s\n", read_s,
              static_cast<double>(r.messages.size()) / read_s, file_bytes / read_s / 1e6);
  std::printf("  file size                %.2f MB  = %.1f kB per simulated s  (%.1f%% over payload)\n",
              file_bytes / 1e6, file_bytes / sim_seconds / 1e3, 100.0 * (file_bytes / payload_total - 1.0));
  std::printf("  real-time factor budget  writer alone could keep up with %.0fx real time\n",
              sim_seconds / write_s);
  const bool ok = !r.truncated && r.messages.size() == messages;
  std::filesystem::remove(path);
  return (benchRecorder(sim_seconds, path) && ok) ? 0 : 1;
}
