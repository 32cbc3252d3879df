// Controllers in real runs: `rovercosim run SCENARIO --mode monolithic --out DIR` on the
// scenarios/controllers-*.json files, compared through DIR/summary.json (issue 6).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

struct RunResult {
  int exit_code = -1;
  std::string output;       ///< stdout + stderr of the run
  nlohmann::json summary;   ///< DIR/summary.json (null if not written)
};

fs::path tempRoot() {
  static const fs::path root = [] {
    fs::path p = fs::temp_directory_path() / ("rovercosim-controllers-" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return root;
}

RunResult runCommand(const std::string& scenario_path, const std::string& tag) {
  const fs::path out = tempRoot() / tag;
  fs::remove_all(out);
  const std::string cmd = std::string("'") + ROVERCOSIM_EXE + "' run '" + scenario_path +
                          "' --mode monolithic --out '" + out.string() + "' 2>&1";
  RunResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), pipe) != nullptr) r.output += buf.data();
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(out / "summary.json");
  if (in) r.summary = nlohmann::json::parse(in, nullptr, false);
  return r;
}

/// Removes the run folders when the test program ends.
class TempRootCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(tempRoot(), ec);
  }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new TempRootCleanup);

/// Runs scenarios/NAME.json once per test program (several tests share a run).
const RunResult& runScenario(const std::string& name) {
  static std::map<std::string, RunResult> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  const std::string path = std::string(ROVERCOSIM_SCENARIOS_DIR) + "/" + name + ".json";
  return cache.emplace(name, runCommand(path, name)).first->second;
}

/// Writes a scenario text to a temporary file and runs it.
RunResult runScenarioText(const std::string& text, const std::string& tag) {
  const fs::path path = tempRoot() / (tag + ".json");
  std::ofstream(path) << text;
  return runCommand(path.string(), tag);
}

double number(const RunResult& r, const char* key) {
  EXPECT_TRUE(r.summary.is_object()) << r.output;
  if (!r.summary.is_object() || !r.summary.contains(key)) {
    ADD_FAILURE() << "summary.json has no " << key << "\n" << r.output;
    return std::nan("");
  }
  return r.summary.at(key).get<double>();
}

void expectCompleted(const RunResult& r) {
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(r.summary.is_object()) << r.output;
  EXPECT_EQ(r.summary.value("status", std::string{}), "completed") << r.output;
}

/// Both scenarios' runs (shared as runScenario's), each expected to complete.
std::pair<const RunResult&, const RunResult&> completedRuns(const std::string& a, const std::string& b) {
  const RunResult& ra = runScenario(a);
  const RunResult& rb = runScenario(b);
  expectCompleted(ra);
  expectCompleted(rb);
  return {ra, rb};
}

void expectConfigError(const std::string& scenario_text, const std::string& key, const std::string& tag) {
  const RunResult r = runScenarioText(scenario_text, tag);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(key), std::string::npos) << "expected the key " << key << " in:\n" << r.output;
  EXPECT_TRUE(r.summary.is_null()) << "nothing may start on a bad configuration";
}

}  // namespace

// --- Table 2 case 2 (12 deg): nfd-feedback against passive ---------------------------------

TEST(ControllersRun, Case2NfdFeedbackEndsWithEtaBelow40N) {
  const RunResult& fb = runScenario("controllers-case2-nfd-feedback");
  expectCompleted(fb);
  const double eta = number(fb, "nfd_N");
  EXPECT_LT(eta, 40.0) << fb.output;
  EXPECT_GT(eta, 0.0);
}

TEST(ControllersRun, Case2NfdFeedbackLowersEtaBelowPassive) {
  const auto [passive, fb] = completedRuns("controllers-case2-passive", "controllers-case2-nfd-feedback");
  EXPECT_LT(number(fb, "nfd_N"), 0.5 * number(passive, "nfd_N"));
  // The loop respects the actuator: |T| <= torque_limit_Nm = 60 N m at the end.
  ASSERT_TRUE(fb.summary.contains("bogie_torque_Nm")) << fb.output;
  for (const auto& t : fb.summary.at("bogie_torque_Nm")) EXPECT_LE(std::abs(t.get<double>()), 60.0 + 1e-9);
}

// Study section 5 / Table 3: a more even load needs less slip to climb the same slope.
TEST(ControllersRun, Case2NfdFeedbackLowersSteadySlipBelowPassive) {
  const auto [passive, fb] = completedRuns("controllers-case2-passive", "controllers-case2-nfd-feedback");
  const double slip_passive = number(passive, "mean_slip");
  const double slip_fb = number(fb, "mean_slip");
  EXPECT_LT(slip_fb, slip_passive) << "passive " << slip_passive << ", nfd-feedback " << slip_fb;
  EXPECT_LT(number(fb, "rover_slip"), number(passive, "rover_slip"));
}

// --- multipass, soil B, 50 % slip (winch at 0.175 * 0.4 * 0.5 m/s) --------------------------

// Both with the study's 60 N m side-bogie actuators. "Uniform" is the eta minimum of a
// constant-torque sweep (42 N m). The study's section 8 result: on passed soil the optimal
// distribution is not the most uniform one and pulls more. With the density update of the
// moduli (issue 20) the model shows it: the optimum settles near 36 N m, 0.7 N (0.25 %) above
// the uniform run's 276.8 N and level with the best constant torque (docs/controllers.md).
// Asked here: more pull than uniform by at least 0.1 %, and a less even distribution.
TEST(ControllersRun, MultipassOptimalPullsMoreThanTheMostUniformDistribution) {
  const auto [opt, uni] = completedRuns("controllers-multipass-optimal", "controllers-multipass-uniform");
  const double pull_opt = number(opt, "winch_tension_N");
  const double pull_uni = number(uni, "winch_tension_N");
  EXPECT_GT(pull_uni, 0.0);
  EXPECT_GT(pull_opt - pull_uni, 1e-3 * pull_uni) << "optimal " << pull_opt << " N, uniform " << pull_uni << " N";
  EXPECT_GT(number(opt, "nfd_N"), number(uni, "nfd_N")) << "the optimum is not the most uniform distribution";
  // The optimal controller tracks its target within the actuator limit, and the trailing
  // wheels run on passed soil (multipass is what makes the optimum non-uniform).
  ASSERT_TRUE(opt.summary.contains("bogie_torque_Nm")) << opt.output;
  for (const auto& t : opt.summary.at("bogie_torque_Nm")) EXPECT_LE(std::abs(t.get<double>()), 60.0 + 1e-9);
  ASSERT_TRUE(opt.summary.contains("wheel_max_passes")) << opt.output;
  EXPECT_GE(opt.summary.at("wheel_max_passes").at(4).get<int>(), 2) << "rear wheel not on twice-passed soil";
}

// --- bad controller configuration: exit 2, key named, nothing starts ------------------------

TEST(ControllersRun, UnknownModeExits2NamingTheKey) {
  expectConfigError(R"({"controller": {"mode": "bang-bang"}})", "controller.mode", "bad-mode");
}

TEST(ControllersRun, NonPositiveTorqueLimitExits2NamingTheKey) {
  expectConfigError(R"({"controller": {"mode": "nfd-feedback", "torque_limit_Nm": 0}})",
                    "controller.torque_limit_Nm", "bad-torque-zero");
  expectConfigError(R"({"controller": {"mode": "schedule", "torque_limit_Nm": -5}})",
                    "controller.torque_limit_Nm", "bad-torque-negative");
}

TEST(ControllersRun, UnsortedScheduleExits2NamingTheKey) {
  expectConfigError(R"({"controller": {"mode": "schedule", "schedule": [
                        {"time_s": 3.0, "torque_Nm": 20.0}, {"time_s": 2.0, "torque_Nm": 50.0}]}})",
                    "controller.schedule[1].time_s", "bad-schedule-order");
  expectConfigError(R"({"controller": {"mode": "schedule", "schedule": [
                        {"time_s": 2.0, "torque_Nm": 20.0}, {"time_s": 2.0, "torque_Nm": 50.0}]}})",
                    "controller.schedule[1].time_s", "bad-schedule-duplicate");
}

TEST(ControllersRun, ScheduleTorqueAboveLimitExits2NamingTheKey) {
  expectConfigError(R"({"controller": {"mode": "schedule", "torque_limit_Nm": 40, "schedule": [
                        {"time_s": 1.0, "torque_Nm": 50.0}]}})",
                    "controller.schedule[0].torque_Nm", "bad-schedule-torque");
}
