// Study reproduction (issue 7): the quick reproduction must keep every result it checks inside
// its tolerance (the tolerances live in services/study/src/section_*.cpp, copied from issue 7), and
// the sweep machinery must run, combine and reject bad input.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>

#include "rovercosim/study/sweep.hpp"

namespace fs = std::filesystem;
using rovercosim::study::parseSweepValues;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("rovercosim-repro-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

int shell(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(SweepValues, ListAndRange) {
  EXPECT_EQ(parseSweepValues("1,2.5,-3"), (std::vector<double>{1, 2.5, -3}));
  const auto r = parseSweepValues("0:1:0.25");
  ASSERT_EQ(r.size(), 5u);
  EXPECT_DOUBLE_EQ(r.back(), 1.0);
  EXPECT_THROW(parseSweepValues("1,x"), std::invalid_argument);
  EXPECT_THROW(parseSweepValues("0:1"), std::invalid_argument);
  EXPECT_THROW(parseSweepValues("0:1:0"), std::invalid_argument);
  EXPECT_THROW(parseSweepValues("1:0:1"), std::invalid_argument);
  EXPECT_THROW(parseSweepValues("1,"), std::invalid_argument);
}

TEST(Sweep, BadKeyExitsTwoNamingIt) {
  const fs::path dir = scratch("badkey");
  const std::string cmd = std::string(ROVERCOSIM_EXE) + " sweep " + ROVERCOSIM_SUITE_DIR +
                          "/table3-case2-T0.json --param rover.no_such_key --values 1,2 --out " + dir.string() +
                          " 2> " + (dir / "err.txt").string();
  EXPECT_EQ(shell(cmd), 2);
  EXPECT_NE(slurp(dir / "err.txt").find("no_such_key"), std::string::npos) << slurp(dir / "err.txt");
  EXPECT_FALSE(fs::exists(dir / "run-0" / "summary.json")) << "a run started despite the bad key";
  fs::remove_all(dir);
}

TEST(Sweep, RunsEveryValueAndCombinesOneRowEach) {
  const fs::path dir = scratch("sweep");
  // A short slope run: the sweep machinery is under test here, not the physics.
  std::ofstream(dir / "short.json") << R"({"name": "short", "duration_s": 1.6, "settle_s": 1.0, "slope_deg": 5,
    "soil": {"builtin": "A"}, "steady_state": {"start_s": 1.2, "end_s": 1.6}})";
  const std::string cmd = std::string(ROVERCOSIM_EXE) + " sweep " + (dir / "short.json").string() +
                          " --param slope_deg --values 0:6:3 --jobs 2 --out " + (dir / "out").string() + " 2> " +
                          (dir / "err.txt").string();
  ASSERT_EQ(shell(cmd), 0) << slurp(dir / "err.txt");
  std::ifstream csv(dir / "out" / "sweep.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("slope_deg,status,nfd_N", 0), 0u) << header;
  std::set<std::string> seen;
  while (std::getline(csv, line)) {
    seen.insert(line.substr(0, line.find(',')));
    EXPECT_NE(line.find(",completed,"), std::string::npos) << line;
  }
  EXPECT_EQ(seen, (std::set<std::string>{"0", "3", "6"}));
  fs::remove_all(dir);
}

// The CI version of `rovercosim reproduce`: every result of the quick set inside its tolerance.
TEST(QuickReproduction, ResultsInsideToleranceExceptTheListedKnownMisses) {
  const fs::path dir = scratch("quick");
  const std::string cmd = std::string(ROVERCOSIM_EXE) + " reproduce --quick --no-plots --jobs 2 --suite " +
                          ROVERCOSIM_SUITE_DIR + " --out " + dir.string() + " 2> " + (dir / "log.txt").string();
  const int rc = shell(cmd);
  ASSERT_TRUE(fs::exists(dir / "results.json")) << slurp(dir / "log.txt");
  const nlohmann::json r = nlohmann::json::parse(slurp(dir / "results.json"));
  // Known misses (tests/reproduction/known_misses.txt) must miss; everything else must pass.
  std::set<std::string> known;
  {
    std::istringstream lines(slurp(fs::path(ROVERCOSIM_KNOWN_MISSES)));
    for (std::string line; std::getline(lines, line);) {
      if (line.empty() || line[0] == '#') continue;
      known.insert(line.substr(0, line.find_first_of(" \t")));
    }
  }
  std::set<std::string> ids;
  int misses = 0;
  for (const auto& c : r.at("checks")) {
    const std::string id = c.at("id").get<std::string>();
    ids.insert(id);
    const bool pass = c.at("pass").get<bool>();
    if (known.count(id)) {
      EXPECT_FALSE(pass) << id << " now passes: remove it from tests/reproduction/known_misses.txt";
    } else {
      EXPECT_TRUE(pass) << id << ": ours " << c.at("ours").get<std::string>() << ", study "
                        << c.at("study_value").get<std::string>() << ", tolerance "
                        << c.at("tolerance").get<std::string>();
    }
    misses += pass ? 0 : 1;
  }
  EXPECT_EQ(rc, misses ? 1 : 0) << "exit code must say whether a result missed";
  // The quick set must really contain the checks it claims (a lost check would pass silently).
  for (const char* id : {"table9.front", "table9.middle", "table9.rear", "table10.front", "table10.middle", "table10.rear",
                         "table3.case2.T0.eta", "table3.case2.T20.eta", "table3.case2.T50.eta", "table3.case2.T0.slip",
                         "table3.case2.T20.slip", "table3.case2.T50.slip", "table3.case2.slip_falls",
                         "section6.rear_gt_front", "section6.front_gt_front-9Nm", "fig9-default.eta",
                         "fig9-com-forward-60Nm.eta", "single_wheel.soilB.slip50.pass2_above_pass1",
                         "single_wheel.soilB.slip50.pass3_above_pass1", "single_wheel.sublinear_B_vs_A.slip50"}) {
    EXPECT_TRUE(ids.count(id)) << "missing check " << id;
  }
  // The soil-model section: every test ran on every built-in model (numbers, no tolerance).
  for (const char* test : {"table3-case2-T0", "table3-case2-T20", "table3-case2-T50", "section6-rear", "section6-front"}) {
    for (const char* model : {"wong-reece", "scm", "table"}) {
      const auto& row = r.at("soil_models").at(test).at(model);
      EXPECT_TRUE(row.at("nfd_N").is_number() && row.at("drawbar_pull_N").is_number())
          << test << " on " << model << ": " << row.dump();
    }
  }
  EXPECT_TRUE(fs::exists(dir / "validation.md"));
  if (!HasFailure()) fs::remove_all(dir);
}
