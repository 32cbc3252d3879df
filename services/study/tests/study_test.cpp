// The study library: Tables 9 and 10 from the published polynomials, every column the report's
// plots read exists in a run's recording, and the run table uses every scenario of the suite.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "../src/sections.hpp"
#include "rovercosim/controller/load_optimizer.hpp"
#include "rovercosim/logger/columns.hpp"
#include "rovercosim/study/paper.hpp"
#include "rovercosim/study/reproduce.hpp"

namespace rovercosim::study {
namespace {

void checkTable(const std::string& curves_key, const std::string& table_key) {
  const nlohmann::json paper = loadPaper(ROVERCOSIM_SUITE_DIR);
  controller::LoadOptimizerParams p;
  for (const char* group : {"front_pass1", "middle_pass2", "rear_pass3"}) {
    p.drawbar_pull_curves.push_back(paper.at(curves_key).at(group).get<std::vector<double>>());
  }
  p.total_load_N = paper.at("rover_rcp").at("total_load_N_eq15").get<double>();
  p.wheels_per_curve = 2;
  const auto r = controller::optimizeLoad(p);
  const auto& table = paper.at(table_key);
  ASSERT_EQ(r.normal_forces_N.size(), 3u);
  // The published coefficients are rounded to three digits: 2 N per wheel.
  EXPECT_NEAR(r.normal_forces_N[0], table.at("front_N").get<double>(), 2.0);
  EXPECT_NEAR(r.normal_forces_N[1], table.at("middle_N").get<double>(), 2.0);
  EXPECT_NEAR(r.normal_forces_N[2], table.at("rear_N").get<double>(), 2.0);
  EXPECT_NEAR(r.nfd_sample_N, table.at("nfd_N").get<double>(), 1.5);
}

TEST(LoadOptimizer, ReproducesTable9FromEq14) { checkTable("eq14_soilB_slip50_polynomials", "table9_optimum_soilB_slip50"); }

TEST(LoadOptimizer, ReproducesTable10FromEq16) { checkTable("eq16_soilA_slip60_polynomials", "table10_optimum_soilA_slip60"); }

TEST(Paper, MissingFileIsNamed) {
  try {
    loadPaper("/nonexistent-suite");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-suite/paper.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW(findSuite("/nonexistent-suite"), std::invalid_argument);
  EXPECT_EQ(findSuite(ROVERCOSIM_SUITE_DIR), ROVERCOSIM_SUITE_DIR);
}

// Without --suite: the installed data beside bin/ first, then the source tree; this test binary
// has no share/ beside it, so the source tree's suite is found from any current folder.
TEST(Paper, SuiteIsFoundWithoutSuiteFromAnyFolder) {
  const auto dirs = defaultSuiteDirs();
  ASSERT_EQ(dirs.size(), 2u);
  EXPECT_NE(dirs[0].find("share/rovercosim/scenarios/study"), std::string::npos) << dirs[0];
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path("/");
  const std::string found = findSuite();
  std::filesystem::current_path(cwd);
  EXPECT_TRUE(std::filesystem::equivalent(found, ROVERCOSIM_SUITE_DIR)) << found;
}

// The bogie-torque line of the section 5 plot was empty for months: the report asked for a
// column (sl_torque_Nm) the recording does not have. Every column it asks for must exist.
TEST(Report, EveryColumnThePlotsReadIsInTheRecording) {
  ASSERT_FALSE(studyColumns().empty());
  for (const auto& name : studyColumns()) EXPECT_TRUE(logger::findColumn(name)) << name;
}

TEST(RunTable, UsesEveryScenarioOfTheSuiteAndNamesEachRunOnce) {
  std::set<std::string> used, names;
  for (const auto& r : detail::studyRuns()) {
    EXPECT_TRUE(names.insert(r.name).second) << "two runs named " << r.name;
    if (r.kind == detail::JobKind::kWheelTable) {  // a `wheel --table-out` job: a soil, no scenario
      EXPECT_FALSE(r.soil.empty()) << r.name;
      continue;
    }
    used.insert(r.scenario);
    EXPECT_TRUE(std::filesystem::is_regular_file(std::string(ROVERCOSIM_SUITE_DIR) + "/" + r.scenario + ".json"))
        << r.scenario;
  }
  // A table run reads the table a wheel-table job of the same table writes (runs/NAME/table.csv).
  for (const auto& r : detail::studyRuns()) {
    if (!r.set.contains("terrain.table.file")) continue;
    const std::string file = r.set["terrain.table.file"].get<std::string>();
    const std::string job = file.substr(0, file.find('/'));
    EXPECT_EQ(file, job + "/table.csv") << r.name;
    EXPECT_TRUE(std::any_of(detail::studyRuns().begin(), detail::studyRuns().end(), [&](const detail::StudyRun& t) {
      return t.kind == detail::JobKind::kWheelTable && t.name == job && (t.quick || !r.quick);
    })) << r.name << " reads " << file << ", which no wheel-table job (of its set) writes";
  }
  for (const auto& f : std::filesystem::directory_iterator(ROVERCOSIM_SUITE_DIR)) {
    if (f.path().extension() != ".json" || f.path().stem() == "paper") continue;
    EXPECT_TRUE(used.count(f.path().stem().string())) << f.path().filename() << " is in the suite but never run";
  }
}

}  // namespace
}  // namespace rovercosim::study
