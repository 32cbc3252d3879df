// Telemetry tests on real run recordings (made by the CTest fixture run_fixture.sh): CSV export
// equals the run's timeseries.csv, cut files read back to their last complete step, compare
// finds one changed value, summary equals summary.json and refuses windows outside the run,
// info's times and rates, the embedded scenario reruns the run, plots exist, replay onto DDS.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "rovercosim/logger/columns.hpp"
#include "rovercosim/logger/telemetry.hpp"
#include "rovercosim/transport/domain_id.hpp"
#include "rovercosim/transport/factory.hpp"

namespace fs = std::filesystem;
namespace rl = rovercosim::logger;
namespace sv = rovercosim::messages;

namespace {

const fs::path kWork = ROVERCOSIM_TELEMETRY_WORK_DIR;
const std::string kExe = ROVERCOSIM_EXE;

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Result {
  int code = -1;
  std::string out;
};

// Runs the rovercosim executable with `args` (shell words), capturing stdout+stderr.
Result runCli(const std::string& args) {
  const std::string cmd = "'" + kExe + "' " + args + " 2>&1";
  Result r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path tmpPath(const std::string& name) {
  const fs::path dir = kWork / ("tmp_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

const fs::path kRunA = kWork / "run_a" / "telemetry.mcap";
const fs::path kRunB = kWork / "run_b" / "telemetry.mcap";

bool sameSensors(const sv::SensorReadings& a, const sv::SensorReadings& b) {
  return a.run_id == b.run_id && a.step == b.step && a.time_s == b.time_s && a.leg_normal_N == b.leg_normal_N &&
         a.leg_tangential_N == b.leg_tangential_N && a.leg_lateral_N == b.leg_lateral_N &&
         a.wheel_speed_rad_s == b.wheel_speed_rad_s && a.bogie_angle_rad == b.bogie_angle_rad &&
         a.bogie_torque_Nm == b.bogie_torque_Nm && a.body_position_m == b.body_position_m &&
         a.body_orientation_wxyz == b.body_orientation_wxyz && a.body_velocity_m_s == b.body_velocity_m_s &&
         a.body_angular_velocity_rad_s == b.body_angular_velocity_rad_s && a.winch_tension_N == b.winch_tension_N &&
         a.payload_position_m == b.payload_position_m;
}

bool sameCommands(const sv::ActuatorCommands& a, const sv::ActuatorCommands& b) {
  return a.run_id == b.run_id && a.step == b.step && a.wheel_speed_rad_s == b.wheel_speed_rad_s &&
         a.bogie_torque_Nm == b.bogie_torque_Nm && a.payload_position_m == b.payload_position_m;
}

bool sameStep(const rl::StepRecord& a, const rl::StepRecord& b) {
  std::vector<double> va, vb;
  rl::columnValues(a, va);
  rl::columnValues(b, vb);
  return va == vb && a.contacts.jacobian == b.contacts.jacobian && a.kinematics.heading_rad == b.kinematics.heading_rad &&
         a.kinematics.sinkage_rate_m_s == b.kinematics.sinkage_rate_m_s && sameSensors(a.sensors, b.sensors) &&
         sameCommands(a.commands, b.commands);
}

}  // namespace

TEST(TelemetryRecording, HeaderDescribesTheRun) {
  const rl::Recording rec = rl::readRecording(kRunA.string());
  ASSERT_TRUE(rec.has_header);
  EXPECT_FALSE(rec.file.truncated);
  EXPECT_EQ(rec.header.scenario_name, "telemetry-short");
  EXPECT_EQ(rec.header.vendors, "memory");
  EXPECT_EQ(rec.header.mode, "monolithic");
  EXPECT_EQ(rec.header.software_version, rl::softwareVersion());
  EXPECT_GT(rec.header.start_time_unix_ns, 1'600'000'000'000'000'000ull);
  EXPECT_NE(rec.header.scenario_json.find("table2-case2"), std::string::npos);
  EXPECT_EQ(rec.header.total_steps, rec.steps.size());
  EXPECT_EQ(rec.partial_steps, 0u);
  const auto summary = nlohmann::json::parse(readFile(kWork / "run_a" / "summary.json"));
  EXPECT_EQ(std::to_string(rec.header.run_id), summary["run_id"].get<std::string>());
  const std::uint64_t frames = (rec.steps.size() + rl::sceneEverySteps(rec.header.summary.dt_s) - 1) /
                               rl::sceneEverySteps(rec.header.summary.dt_s);
  for (const auto& [topic, n] : rec.messages_per_topic) {
    const bool scene = topic == rl::kTopicScene || topic == rl::kTopicTransforms;
    EXPECT_EQ(n, topic == rl::kTopicRunHeader ? 1u : scene ? frames : rec.steps.size()) << topic;
  }
  EXPECT_EQ(rec.messages_per_topic.size(), 7u);
}

TEST(TelemetryExport, CsvEqualsTheRunsTimeseries) {
  const fs::path out = tmpPath("export.csv");
  const Result r = runCli("telemetry export '" + kRunA.string() + "' --csv '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string expected = readFile(kWork / "run_a" / "timeseries.csv");
  ASSERT_FALSE(expected.empty());
  EXPECT_TRUE(readFile(out) == expected) << "export differs from timeseries.csv";
}

TEST(TelemetryExport, SignalValuesFollowTheCsvColumns) {
  const rl::Recording rec = rl::readRecording(kRunA.string());
  ASSERT_GT(rec.steps.size(), 10u);
  std::ostringstream header, row;
  rl::writeCsvHeader(header);
  rl::writeCsvRow(row, rec.steps[7]);
  std::vector<double> values;
  rl::columnValues(rec.steps[7], values);
  ASSERT_EQ(values.size(), rl::columnNames().size());
  std::istringstream cells(row.str());
  std::size_t i = 0;
  for (std::string cell; std::getline(cells, cell, ',');) {
    ASSERT_LT(i, values.size());
    double v = 0.0;
    std::from_chars(cell.data(), cell.data() + cell.size() - (cell.back() == '\n' ? 1 : 0), v);
    EXPECT_EQ(v, values[i]) << rl::columnNames()[i];
    ++i;
  }
  EXPECT_EQ(i, values.size());
}

TEST(TelemetryTruncation, CutFilesReadBackToTheLastCompleteStep) {
  const std::string bytes = readFile(kRunA);
  const rl::Recording full = rl::readRecording(kRunA.string());
  ASSERT_GE(full.file.chunk_indexes.size(), 2u) << "recording should span several chunks";
  std::vector<std::uint64_t> offsets = {0, 4, 8, 9, 30, 200};
  for (const auto& ci : full.file.chunk_indexes) {
    for (std::int64_t d : {-1, 0, 1, 17}) offsets.push_back(ci.chunk_start_offset + ci.chunk_length + d);
    offsets.push_back(ci.chunk_start_offset + ci.chunk_length / 2);
  }
  for (std::uint64_t k = 1; k < 40; ++k) offsets.push_back(bytes.size() * k / 40);
  offsets.push_back(bytes.size() - 1);
  const fs::path cut = tmpPath("cut.mcap");
  int said_cut = 0;
  for (std::size_t n = 0; n < offsets.size(); ++n) {
    const std::uint64_t off = std::min<std::uint64_t>(offsets[n], bytes.size() - 1);
    {
      std::ofstream out(cut, std::ios::binary | std::ios::trunc);
      out.write(bytes.data(), static_cast<std::streamsize>(off));
    }
    // Even a cut inside the magic is a readable (empty) cut recording, not an error.
    const rl::Recording rec = rl::readRecording(cut.string());
    EXPECT_TRUE(rec.file.truncated) << "offset " << off;
    ASSERT_LE(rec.steps.size(), full.steps.size());
    // Everything read is the recording's prefix, value for value.
    for (std::size_t k = 0; k < rec.steps.size(); ++k) {
      ASSERT_TRUE(sameStep(rec.steps[k], full.steps[k])) << "offset " << off << " step " << k;
    }
    // Every step whose chunk ended before the cut is there (one may straddle two chunks).
    std::uint64_t end_ns = 0;
    bool any = false;
    for (const auto& ci : full.file.chunk_indexes) {
      if (ci.chunk_start_offset + ci.chunk_length <= off) end_ns = std::max(end_ns, ci.message_end_time_ns), any = true;
    }
    if (any) {
      std::size_t before = 0;
      for (const auto& s : full.steps) before += std::llround(s.kinematics.time_s * 1e9) < static_cast<long long>(end_ns);
      EXPECT_GE(rec.steps.size(), before) << "offset " << off;
      EXPECT_LE(rec.steps.size(), before + 1) << "offset " << off;
    }
    if (n % 8 == 0 && off >= 8) {
      const Result r = runCli("telemetry info '" + cut.string() + "'");
      EXPECT_EQ(r.code, 0) << r.out;
      EXPECT_NE(r.out.find("file was cut"), std::string::npos) << "offset " << off << ": " << r.out;
      ++said_cut;
    }
  }
  EXPECT_GT(said_cut, 3);
  const Result whole = runCli("telemetry info '" + kRunA.string() + "'");
  EXPECT_EQ(whole.code, 0);
  EXPECT_EQ(whole.out.find("file was cut"), std::string::npos) << whole.out;
  EXPECT_NE(whole.out.find("rovercosim/sensor_readings"), std::string::npos) << whole.out;
}

TEST(TelemetryCompare, IdenticalRunsCompareEqual) {
  const Result r = runCli("telemetry compare '" + kRunA.string() + "' '" + kRunB.string() + "' --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["signals_over_tolerance"], 0);
  EXPECT_TRUE(j["within_tolerance"].get<bool>());
  EXPECT_GT(j["compared_steps"].get<int>(), 100);
}

TEST(TelemetryCompare, FindsOneChangedValue) {
  rl::Recording rec = rl::readRecording(kRunA.string());
  ASSERT_GT(rec.steps.size(), 500u);
  const std::size_t k = 321;
  const double delta = 1e-6;
  rec.steps[k].commands.bogie_torque_Nm[1] += delta;  // port_torque_cmd_Nm, no derived column
  const fs::path copy = tmpPath("changed.mcap");
  {
    rl::McapRecorder w(copy.string(), rec.header);
    for (const auto& s : rec.steps) w.onStep(s);
    w.close();
  }
  const Result r = runCli("telemetry compare '" + kRunA.string() + "' '" + copy.string() + "' --json");
  ASSERT_EQ(r.code, 1) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["signals_over_tolerance"], 1);
  const auto& sig = j["signals"]["port_torque_cmd_Nm"];
  EXPECT_TRUE(sig["exceeds"].get<bool>());
  EXPECT_EQ(sig["at_step"].get<std::uint64_t>(), rec.steps[k].kinematics.step);
  EXPECT_NEAR(sig["max_abs_diff"].get<double>(), delta, 1e-12);
  // Past the tolerance only: a tolerance above the change accepts it.
  const Result loose = runCli("telemetry compare '" + kRunA.string() + "' '" + copy.string() + "' --tolerance 1e-5");
  EXPECT_EQ(loose.code, 0) << loose.out;
}

TEST(TelemetryCompare, BadInputExitsTwoNamingIt) {
  const Result missing = runCli("telemetry compare '" + kRunA.string() + "' /nonexistent/b.mcap");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("B"), std::string::npos);
  EXPECT_NE(missing.out.find("/nonexistent/b.mcap"), std::string::npos);
  const fs::path junk = tmpPath("junk.mcap");
  std::ofstream(junk) << "not an mcap file at all";
  const Result notmcap = runCli("telemetry info '" + junk.string() + "'");
  EXPECT_EQ(notmcap.code, 2) << notmcap.out;
  EXPECT_NE(notmcap.out.find(junk.string()), std::string::npos) << notmcap.out;
  const Result tol = runCli("telemetry compare '" + kRunA.string() + "' '" + kRunB.string() + "' --tolerance -1");
  EXPECT_EQ(tol.code, 2);
  EXPECT_NE(tol.out.find("--tolerance"), std::string::npos);
  const Result fmt = runCli("telemetry plot '" + kRunA.string() + "' --format gif");
  EXPECT_EQ(fmt.code, 2);
  EXPECT_NE(fmt.out.find("--format"), std::string::npos);
  const Result rate = runCli("replay '" + kRunA.string() + "' --dds fastdds --rate fast");
  EXPECT_EQ(rate.code, 2);
  EXPECT_NE(rate.out.find("--rate"), std::string::npos);
}

TEST(TelemetrySummary, EqualsTheRunsSummaryJson) {
  const Result r = runCli("telemetry summary '" + kRunA.string() + "' --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto mine = nlohmann::json::parse(r.out);
  const auto run = nlohmann::json::parse(readFile(kWork / "run_a" / "summary.json"));
  std::size_t compared = 0;
  for (const char* key : {"steps", "sim_time_s", "steady_state", "mean_slip", "rover_slip", "body_speed_m_s", "nfd_N",
                          "nfd_sample_N", "drawbar_pull_N", "winch_tension_N", "wheel_normal_forces_N", "wheel_slip",
                          "wheel_sinkage_m", "wheel_drawbar_pull_N", "wheel_max_passes", "bogie_torque_Nm",
                          "status", "run_id", "dt_s", "scenario"}) {
    ASSERT_TRUE(run.contains(key)) << key;
    EXPECT_EQ(mine[key], run[key]) << key;
    ++compared;
  }
  EXPECT_EQ(compared, 20u);
  EXPECT_GT(run["steady_state"]["samples"].get<int>(), 0);
  // Another window gives other numbers.
  const Result w = runCli("telemetry summary '" + kRunA.string() + "' --json --start 0.1 --end 0.2");
  ASSERT_EQ(w.code, 0) << w.out;
  const auto other = nlohmann::json::parse(w.out);
  EXPECT_EQ(other["steady_state"]["start_s"].get<double>(), 0.1);
  EXPECT_NE(other["nfd_N"], run["nfd_N"]);
  const Result bad = runCli("telemetry summary '" + kRunA.string() + "' --start 0.5 --end 0.2");
  EXPECT_EQ(bad.code, 2);
}

namespace {

/// `telemetry summary` of run_a with `window`: exit 2, the output names `option`, no statistics.
void expectWindowRefused(const std::string& window, const std::string& option) {
  const Result r = runCli("telemetry summary '" + kRunA.string() + "' " + window);
  EXPECT_EQ(r.code, 2) << window << ": " << r.out;
  EXPECT_NE(r.out.find(option), std::string::npos) << window << ": " << r.out;
  EXPECT_EQ(r.out.find("eta"), std::string::npos) << window << ": " << r.out;
}

}  // namespace

// Issue 16: a window outside the recording printed "eta = 0 N ... mean slip = 0" and exit 0.
TEST(TelemetrySummary, WindowOutsideTheRecordingExitsTwoGivingItsRange) {
  // run_a: 1 s at dt 0.001, steps at 0 .. 0.999 s, covering 0 .. 1 s.
  expectWindowRefused("--start 9 --end 10", "--end");
  expectWindowRefused("--start 9 --end 10", "0.000 .. 1.000 s");
  expectWindowRefused("--start -1 --end 0.5", "--start");
  expectWindowRefused("--json --start 2 --end 3", "--end");
  // The whole recording, edges given as the run's times, is a window.
  const Result whole = runCli("telemetry summary '" + kRunA.string() + "' --json --start 0 --end 1");
  ASSERT_EQ(whole.code, 0) << whole.out;
  EXPECT_EQ(nlohmann::json::parse(whole.out)["steady_state"]["samples"].get<std::uint64_t>(), 1000u);
}

// Issue 16: `info` said "duration 0.999 s" for a 1 s run (last step time minus first).
TEST(TelemetryInfo, SaysTheSimulatedTimeCoveredWallClockAndRates) {
  const Result text = runCli("telemetry info '" + kRunA.string() + "'");
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_NE(text.out.find("duration 1.000 s (simulation time 0.000 .. 1.000 s"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("wall clock: "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find(" UTC .. "), std::string::npos) << text.out;
  const Result r = runCli("telemetry info '" + kRunA.string() + "' --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["duration_s"].get<double>(), 1.0);  // to the ns, not 1.000000000000001
  EXPECT_NEAR(j["sim_time_s"]["end"].get<double>(), 1.0, 1e-9);
  const rl::Recording rec = rl::readRecording(kRunA.string());
  const auto& wall = j["wall_clock"];
  ASSERT_TRUE(wall.is_object()) << r.out;
  EXPECT_GE(wall["start_unix_ns"].get<std::uint64_t>(), rec.header.start_time_unix_ns);
  EXPECT_GE(wall["end_unix_ns"].get<std::uint64_t>(), wall["start_unix_ns"].get<std::uint64_t>());
  std::size_t rated = 0;
  for (const auto& c : j["channels"]) {
    if (c["topic"].get<std::string>() == rl::kTopicRunHeader) {
      EXPECT_TRUE(c["rate_per_sim_s"].is_null()) << c;
      continue;
    }
    const std::string topic = c["topic"].get<std::string>();
    // One per step of 1 ms; the 3D scene at 20 frames per simulated second.
    const bool scene = topic == rl::kTopicScene || topic == rl::kTopicTransforms;
    EXPECT_NEAR(c["rate_per_sim_s"].get<double>(), scene ? 20.0 : 1000.0, 1e-6) << c;
    ++rated;
  }
  EXPECT_EQ(rated, 6u);
}

// `telemetry scenario` gives back a scenario file that reruns the recorded run exactly.
TEST(TelemetryScenario, ExtractedScenarioRerunsTheRun) {
  const Result r = runCli("telemetry scenario '" + kRunA.string() + "'");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto extracted = nlohmann::json::parse(r.out);
  const rl::Recording rec = rl::readRecording(kRunA.string());
  EXPECT_EQ(extracted, nlohmann::json::parse(rec.header.scenario_json));
  EXPECT_EQ(extracted["name"], "telemetry-short");
  const fs::path scenario = tmpPath("extracted.json");
  std::ofstream(scenario) << r.out;
  const fs::path rerun = tmpPath("rerun");
  const Result run = runCli("run '" + scenario.string() + "' --mode monolithic --out '" + rerun.string() + "'");
  ASSERT_EQ(run.code, 0) << run.out;
  const Result same = runCli("telemetry compare '" + kRunA.string() + "' '" + (rerun / "telemetry.mcap").string() + "'");
  EXPECT_EQ(same.code, 0) << same.out;
  const auto a = nlohmann::json::parse(readFile(kWork / "run_a" / "summary.json"));
  const auto b = nlohmann::json::parse(readFile(rerun / "summary.json"));
  for (const char* key : {"steps", "nfd_N", "mean_slip", "drawbar_pull_N", "wheel_normal_forces_N"}) {
    EXPECT_EQ(a[key], b[key]) << key;
  }
}

TEST(TelemetryScenario, RecordingWithoutScenarioExitsTwoNamingTheFile) {
  // Cut inside the first chunk: a readable recording that holds no run header.
  const std::string bytes = readFile(kRunA);
  const fs::path cut = tmpPath("no_header.mcap");
  std::ofstream(cut, std::ios::binary).write(bytes.data(), 30);
  const Result r = runCli("telemetry scenario '" + cut.string() + "'");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(cut.string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no scenario"), std::string::npos) << r.out;
}

TEST(TelemetryPlots, TorqueStepRunHasTheStandardPlots) {
  const fs::path dir = kWork / "run_ts" / "plots";
  for (const char* name : {"normal_forces", "nfd", "slip", "drawbar_pull"}) {
    const fs::path png = dir / (std::string(name) + ".png");
    const fs::path svg = dir / (std::string(name) + ".svg");
    ASSERT_TRUE(fs::exists(png)) << png;
    ASSERT_TRUE(fs::exists(svg)) << svg;
    const std::string p = readFile(png);
    EXPECT_GT(p.size(), 5000u) << png;
    EXPECT_EQ(p.substr(1, 3), "PNG") << png;
    const std::string s = readFile(svg);
    EXPECT_NE(s.find("Simulation time t [s]"), std::string::npos) << svg;
    EXPECT_NE(s.find("<path"), std::string::npos) << svg;
  }
  EXPECT_NE(readFile(dir / "normal_forces.svg").find("Normal force F_N [N]"), std::string::npos);
  EXPECT_NE(readFile(dir / "drawbar_pull.svg").find("Drawbar pull F_DP [N]"), std::string::npos);
  EXPECT_NE(readFile(dir / "slip.svg").find("Slip s [1]"), std::string::npos);
  EXPECT_NE(readFile(dir / "nfd.svg").find("[N]"), std::string::npos);
}

TEST(TelemetryPlots, SeveralRecordingsAddDrawbarPullVsEta) {
  const fs::path out = tmpPath("plots");
  const Result r = runCli("telemetry plot '" + kRunA.string() + "' '" + (kWork / "run_ts" / "telemetry.mcap").string() +
                              "' --out '" + out.string() + "' --format svg");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string s = readFile(out / "drawbar_vs_nfd.svg");
  EXPECT_NE(s.find("Normal force dispersion"), std::string::npos);
  EXPECT_NE(s.find("torque-step"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "nfd.png"));
  EXPECT_TRUE(fs::exists(out / "nfd.svg"));
}

TEST(TelemetryReplay, ReaderReceivesEveryRecordedSample) {
  const rl::Recording rec = rl::readRecording(kRunA.string());
  ASSERT_FALSE(rec.steps.empty());
  const rovercosim::transport::DomainLock domain_lock;  // an id no parallel test holds
  const int domain = domain_lock.id();
  auto transport = rovercosim::transport::makeTransport("fastdds", domain);
  auto sensors = transport->reader<sv::SensorReadings>();
  auto commands = transport->reader<sv::ActuatorCommands>();
  const fs::path log = tmpPath("replay.log");
  const std::string cmd = "'" + kExe + "' replay '" + kRunA.string() + "' --dds fastdds --domain " +
                          std::to_string(domain) + " --rate 4 --linger 4 --topics sensors,commands > '" + log.string() +
                          "' 2>&1";
  std::thread replay([&] { std::system(cmd.c_str()); });
  std::vector<sv::SensorReadings> got_s;
  std::vector<sv::ActuatorCommands> got_c;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while ((got_s.size() < rec.steps.size() || got_c.size() < rec.steps.size()) &&
         std::chrono::steady_clock::now() < deadline) {
    sensors->waitForData(std::chrono::milliseconds(20));
    for (sv::SensorReadings s; sensors->take(s);) got_s.push_back(s);
    for (sv::ActuatorCommands c; commands->take(c);) got_c.push_back(c);
  }
  replay.join();
  ASSERT_EQ(got_s.size(), rec.steps.size()) << readFile(log);
  ASSERT_EQ(got_c.size(), rec.steps.size()) << readFile(log);
  for (std::size_t k = 0; k < rec.steps.size(); ++k) {
    ASSERT_TRUE(sameSensors(got_s[k], rec.steps[k].sensors)) << "sensors step " << k;
    ASSERT_TRUE(sameCommands(got_c[k], rec.steps[k].commands)) << "commands step " << k;
  }
}

// The glance a progress line or observer shows is the summary's statistics over the steps it
// covers: the same steps give the same eta and slips.
TEST(TelemetrySummary, RecentStepsGlanceEqualsTheSummaryOfTheSameSteps) {
  const rl::Recording rec = rl::readRecording(kRunA.string());
  ASSERT_GT(rec.steps.size(), 100u);
  rl::SummaryConfig config = rl::summaryConfigOf(rec);
  const std::size_t first = rec.steps.size() / 2, last = rec.steps.size() - 1;
  config.steady_start_s = rec.steps[first].kinematics.time_s;
  config.steady_end_s = rec.steps[last].kinematics.time_s;
  config.windows.clear();
  const rl::RunSummary summary = rl::summarizeRecording(rec, config);
  rl::RecentSteps recent(config.wheel_radius_m);
  for (std::size_t i = 0; i < first; ++i) recent.add(rec.steps[i]);
  EXPECT_EQ(recent.take().samples, first);  // what came before is taken away
  for (std::size_t i = first; i <= last; ++i) recent.add(rec.steps[i]);
  const rl::StepGlance g = recent.take();
  ASSERT_EQ(g.samples, summary.steady_samples);
  EXPECT_EQ(g.step, rec.steps[last].kinematics.step);
  EXPECT_NEAR(g.nfd_N, summary.nfd_N, 1e-9 * (1.0 + summary.nfd_N));
  EXPECT_NEAR(g.rover_slip, summary.rover_slip, 1e-12);
  EXPECT_NEAR(g.mean_slip, summary.mean_slip, 1e-12);
  EXPECT_GT(g.nfd_N, 0.0);
  EXPECT_EQ(recent.take().samples, 0u);
}

// `telemetry scene` draws a recorded scene frame (the nearest to --time) into a PNG.
TEST(TelemetryScene, DrawsTheFrameNearestTheTimeIntoAPng) {
  const fs::path png = tmpPath("scene.png");
  const Result r = runCli("telemetry scene '" + kRunA.string() + "' --time 0.52 --out '" + png.string() + "'");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("the frame at t = 0.50 s"), std::string::npos) << r.out;  // frames every 0.05 s
  const std::string bytes = readFile(png);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_EQ(runCli("telemetry scene '" + kRunA.string() + "' --view 10,95 --out '" + png.string() + "'").code, 2);
  EXPECT_EQ(runCli("telemetry scene '" + (kWork / "missing.mcap").string() + "'").code, 2);
}
