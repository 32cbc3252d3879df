// Runs `rovercosim optimize-load` (path in argv[1]) and checks it against the study's Tables 9-10.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rovercosim/study/paper.hpp"

namespace {

std::string g_exe;  // the rovercosim executable

struct Result {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

Result run(const std::string& args) {
  const std::string cmd = "'" + g_exe + "' optimize-load " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), pipe)) r.out += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

nlohmann::json paper() { return rovercosim::study::loadPaper(ROVERCOSIM_SUITE_DIR); }

std::string curveArgs(const nlohmann::json& curves) {
  std::ostringstream os;
  os.precision(17);
  for (const char* group : {"front_pass1", "middle_pass2", "rear_pass3"}) {
    os << " --curve=";
    const auto c = curves.at(group).get<std::vector<double>>();
    for (std::size_t k = 0; k < c.size(); ++k) os << (k ? "," : "") << c[k];
  }
  return os.str();
}

void checkTable(const char* curves_key, const char* table_key) {
  const auto j = paper();
  std::ostringstream args;
  args << curveArgs(j.at(curves_key)) << " --total-load "
       << j.at("rover_rcp").at("total_load_N_eq15").get<double>() << " --wheels-per-curve 2 --json";
  const Result r = run(args.str());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto out = nlohmann::json::parse(r.out);
  ASSERT_EQ(out.size(), 4u) << r.out;  // exactly the four documented keys
  const auto& table = j.at(table_key);
  const auto forces = out.at("normal_forces_N").get<std::vector<double>>();
  ASSERT_EQ(forces.size(), 3u);
  EXPECT_NEAR(forces[0], table.at("front_N").get<double>(), 2.0);
  EXPECT_NEAR(forces[1], table.at("middle_N").get<double>(), 2.0);
  EXPECT_NEAR(forces[2], table.at("rear_N").get<double>(), 2.0);
  EXPECT_NEAR(out.at("nfd_sample_N").get<double>(), table.at("nfd_N").get<double>(), 1.5);
  EXPECT_LT(out.at("nfd_N").get<double>(), out.at("nfd_sample_N").get<double>());
  EXPECT_GT(out.at("total_drawbar_pull_N").get<double>(), 0.0);
}

void expectUsage(const std::string& args, const std::string& names) {
  const Result r = run(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out;
  EXPECT_NE(r.out.find(names), std::string::npos) << args << "\n" << r.out;
}

}  // namespace

TEST(OptimizeLoadCli, Table9) { checkTable("eq14_soilB_slip50_polynomials", "table9_optimum_soilB_slip50"); }

TEST(OptimizeLoadCli, Table10) { checkTable("eq16_soilA_slip60_polynomials", "table10_optimum_soilA_slip60"); }

TEST(OptimizeLoadCli, DefaultsAndHumanReadableTable) {
  const auto j = paper();
  const Result r = run(curveArgs(j.at("eq14_soilB_slip50_polynomials")));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("sample"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1424.70"), std::string::npos) << r.out;  // the default total load
}

TEST(OptimizeLoadCli, HelpExplainsEveryOption) {
  const Result r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* opt : {"--curve", "--total-load", "--wheels-per-curve", "--json", "[N]"}) {
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt << "\n" << r.out;
  }
}

TEST(OptimizeLoadCli, BadInputExitsTwoNamingTheOption) {
  const std::string good = "--curve=-2.5e-4,0.215,1.73 ";
  expectUsage(good + "--total-load -5", "--total-load");
  expectUsage(good + "--total-load abc", "--total-load");
  expectUsage(good + "--wheels-per-curve 0", "--wheels-per-curve");
  expectUsage(good + "--curve=0.1,x,3", "--curve");
  expectUsage(good + "--curve=0.1,,3", "--curve");
  expectUsage("--total-load 100", "--curve");
  // F_D < 0 for any load: infeasible, naming the curve.
  expectUsage(good + "--curve=-1e-4,-0.1,-5", "--curve #2");
  expectUsage(good + "--curve=-1e-4,-0.1,-5", "infeasible");
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s PATH/TO/rovercosim [gtest flags]\n", argv[0]);
    return 2;
  }
  g_exe = argv[1];
  return RUN_ALL_TESTS();
}
