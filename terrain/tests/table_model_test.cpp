// The table model: its parser names the file, line and column of a bad row; it passes through
// the measured rows and interpolates between them.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "soil_fixtures.hpp"

namespace rovercosim::terrain {
namespace {

using fixtures::soilA;

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kHeader = "slip,load_N,pass,sinkage_m,drawbar_pull_N,driving_torque_Nm\n";

TEST(WheelTable, ParseErrorsNameTheFileLineAndColumn) {
  const std::string good = std::string(kHeader) + "0.1,100,1,0.01,5,2\n0.1,200,1,0.02,9,4\n0.5,100,1,0.012,20,5\n0.5,200,1,0.025,35,8\n";
  EXPECT_EQ(parseWheelTable(good, "t.csv").size(), 4u);
  EXPECT_NE(messageOf([] { parseWheelTable("slip,load_N,pass,sinkage_m,drawbar_pull_N\n", "t.csv"); })
                .find("t.csv:1:1: missing column \"driving_torque_Nm\""),
            std::string::npos);
  const std::string nan = std::string(kHeader) + "0.1,100,1,nan,5,2\n";
  EXPECT_NE(messageOf([&] { parseWheelTable(nan, "t.csv"); }).find("t.csv:2:11: sinkage_m = \"nan\""), std::string::npos)
      << messageOf([&] { parseWheelTable(nan, "t.csv"); });
  const std::string mono = std::string(kHeader) + "0.1,100,1,0.02,5,2\n0.1,200,1,0.01,9,4\n0.5,100,1,0.012,20,5\n0.5,200,1,0.025,35,8\n";
  EXPECT_NE(messageOf([&] { parseWheelTable(mono, "t.csv"); }).find("non-monotone sinkage in load"), std::string::npos);
  const std::string few = std::string(kHeader) + "0.1,100,1,0.01,5,2\n0.5,100,1,0.012,20,5\n0.5,200,1,0.025,35,8\n";
  EXPECT_NE(messageOf([&] { parseWheelTable(few, "t.csv"); }).find("too few rows"), std::string::npos);
  EXPECT_NE(messageOf([] { parseWheelTable("# nothing\n", "t.csv"); }).find("no header"), std::string::npos);
}

TEST(TableModel, PassesThroughTheMeasuredRowsAndInterpolatesBetween) {
  // Rows from the Wong–Reece quasi-static solver: the table model reproduces them at their
  // points and stays between them in between.
  const TerrainParams p = soilA();
  std::vector<WheelTableRow> rows;
  const std::vector<double> loads = {50, 150, 250, 350};
  for (int pass = 1; pass <= 2; ++pass) {
    for (double slip : {0.2, 0.4, 0.6}) {
      for (const auto& q : quasiStaticCurve(p.soil, p.multipass, pass - 1, p.wheel, p.contact, slip, loads)) {
        rows.push_back({slip, q.load_N, pass, q.sinkage_m, q.drawbar_pull_N, q.resisting_torque_Nm});
      }
    }
  }
  const auto parsed = parseWheelTable(writeWheelTable(rows, {"test"}), "t.csv");
  ASSERT_EQ(parsed.size(), rows.size());
  TableModel m({parsed, 0.5}, p);
  for (const auto& r : rows) {
    const auto at = m.evaluate(r.pass, r.slip, r.sinkage_m);
    EXPECT_NEAR(at.normal_N, r.load_N, 1e-9);
    EXPECT_NEAR(at.drawbar_pull_N, r.drawbar_pull_N, 1e-9);
    EXPECT_NEAR(at.torque_Nm, r.driving_torque_Nm, 1e-9);
  }
  const auto mid = m.evaluate(1, 0.3, rows[1].sinkage_m);
  EXPECT_GT(mid.d_drawbar_d_slip, 0.0);
  EXPECT_EQ(m.evaluate(5, 0.4, 0.01).normal_N, m.evaluate(2, 0.4, 0.01).normal_N);  // passes clamp
}

}  // namespace
}  // namespace rovercosim::terrain
