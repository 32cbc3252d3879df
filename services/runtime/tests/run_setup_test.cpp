// A run's setup from its scenario: steps and the default steady window, windows that would not
// measure anything refused naming their key, files resolved against the scenario's folder, the
// canonical JSON every node derives the same setup from, and the soil model's configuration.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "rovercosim/runtime/run_setup.hpp"
#include "rovercosim/runtime/scenario_json.hpp"

namespace rovercosim::runtime {
namespace {

RunSetup setupOf(const std::string& json, const std::string& base_dir = ".") {
  return setupFromScenarioJson(json, "scenario", base_dir);
}

std::string errorOf(const std::string& json, const std::string& base_dir = ".") {
  try {
    setupOf(json, base_dir);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RunSetup, StepsAndTheDefaultWindowFollowDurationAndSettling) {
  const RunSetup s = setupOf(R"({"soil": {"builtin": "A"}, "dt_s": 0.002, "duration_s": 6, "settle_s": 1})");
  EXPECT_EQ(s.total_steps, 3000u);
  EXPECT_DOUBLE_EQ(s.settle_s, 1.0);
  // The last 40 % of the driving time: 6 - 0.4 * (6 - 1) = 4 s to the end.
  EXPECT_DOUBLE_EQ(s.summary.steady_start_s, 4.0);
  EXPECT_DOUBLE_EQ(s.summary.steady_end_s, 6.0);
  EXPECT_DOUBLE_EQ(s.summary.dt_s, 0.002);
  EXPECT_DOUBLE_EQ(s.summary.wheel_radius_m, s.terrain.wheel.radius_m);
  EXPECT_EQ(s.scenario_name, "unnamed");
}

TEST(RunSetup, TheMainWindowStartsAfterTheLastTorqueStep) {
  // The last 40 % of the driving time would start at 8 - 0.4 * (8 - 1) = 5.2 s; the last step is at 6 s.
  const std::string schedule = R"({"soil": {"builtin": "A"}, "duration_s": 8, "controller": {"mode": "schedule",
      "schedule": [{"time_s": 0, "torque_Nm": 0}, {"time_s": 3, "torque_Nm": 20}, {"time_s": 6, "torque_Nm": 50}]}})";
  EXPECT_DOUBLE_EQ(setupOf(schedule).summary.steady_start_s, 6.0);
  const std::string spanning = R"({"soil": {"builtin": "A"}, "duration_s": 8, "controller": {"mode": "schedule",
      "schedule": [{"time_s": 0, "torque_Nm": 0}, {"time_s": 3, "torque_Nm": 20}]},
      "steady_state": {"windows": [{"name": "both", "start_s": 2, "end_s": 4}]}})";
  EXPECT_NE(errorOf(spanning).find("scenario.steady_state.windows[0]: spans an input change (controller.schedule.1 at 3 s)"),
            std::string::npos)
      << errorOf(spanning);
}

TEST(RunSetup, WindowsThatMeasureNothingAreRefusedNamingTheKey) {
  const std::string base = R"({"soil": {"builtin": "A"}, "duration_s": 5, "steady_state": )";
  EXPECT_NE(errorOf(base + R"({"start_s": 3, "end_s": 2}})").find("scenario.steady_state: start_s (3 s) must be smaller"),
            std::string::npos);
  EXPECT_NE(errorOf(base + R"({"start_s": 3, "end_s": 7}})").find("scenario.steady_state.end_s: 7 s is past the end"),
            std::string::npos);
  EXPECT_NE(errorOf(base + R"({"windows": [{"name": "", "start_s": 2, "end_s": 3}]}})")
                .find("scenario.steady_state.windows[0].name: must not be empty"),
            std::string::npos);
  EXPECT_NE(errorOf(base + R"({"windows": [{"name": "a", "start_s": 2, "end_s": 3}, {"name": "a", "start_s": 3, "end_s": 4}]}})")
                .find("scenario.steady_state.windows[1].name: \"a\" is used twice"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"soil": {"builtin": "A"}, "duration_s": 2, "settle_s": 2})").find("scenario.settle_s"),
            std::string::npos);
}

TEST(RunSetup, FilesResolveAgainstTheScenarioFolder) {
  const auto dir = std::filesystem::temp_directory_path() / ("rovercosim-run-setup-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ruts.bin") << "x";
  const std::string scm = R"({"soil": {"builtin": "A"}, "terrain": {"model": "scm", "scm": {"load_state": "ruts.bin"}}})";
  const RunSetup s = setupOf(scm, dir.string());
  EXPECT_EQ(s.scm_load_state, (dir / "ruts.bin").string());
  EXPECT_EQ(s.terrain_model, terrain::SoilModelKind::kScm);
  EXPECT_NE(errorOf(scm, (dir / "elsewhere").string()).find("scenario.terrain.scm.load_state: no such file"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(RunSetup, TheCanonicalJsonGivesTheSameSetupAgain) {
  const RunSetup a = setupOf(R"({"name": "x", "soil": {"builtin": "B"}, "slope_deg": 9, "duration_s": 4,
      "terrain": {"model": "scm"}})");
  const RunSetup b = setupOf(a.scenario_json);
  EXPECT_EQ(a.scenario_json, b.scenario_json);
  EXPECT_EQ(b.scenario_name, "x");
  EXPECT_EQ(b.total_steps, a.total_steps);
  EXPECT_EQ(b.terrain.soil.k_phi, a.terrain.soil.k_phi);
  const terrain::SoilModelConfig c = soilModelConfig(b);
  EXPECT_EQ(c.kind, terrain::SoilModelKind::kScm);
  EXPECT_DOUBLE_EQ(c.dt_s, b.dt_s);
  EXPECT_EQ(terrainJson(b).at("model"), "scm");
  EXPECT_EQ(terrainJson(b).at("soil"), b.terrain.soil.name);
}

}  // namespace
}  // namespace rovercosim::runtime
