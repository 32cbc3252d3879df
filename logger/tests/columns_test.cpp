// The per-step table: one list of columns serves the CSV header, the CSV rows and the values the
// plots and `telemetry compare` read; every column a plot asks for exists.
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "rovercosim/logger/columns.hpp"
#include "rovercosim/logger/plots.hpp"

namespace rovercosim::logger {
namespace {

StepRecord sampleRecord() {
  StepRecord r;
  r.kinematics.step = 123456;  // above 1e5: an integer column must not turn into "1.23456e+05"
  r.kinematics.time_s = 123.456;
  for (int i = 0; i < kWheelCount; ++i) {
    r.kinematics.position_x_m[i] = 0.1 * i + 1.0 / 3.0;
    r.contacts.force_normal_N[i] = 200.0 + 17.0 * i;
    r.contacts.force_lon_N[i] = 10.0 - i;
    r.contacts.slip[i] = 0.5 + 0.01 * i;
    r.contacts.passes[i] = i % 3;
  }
  r.sensors.bogie_torque_Nm = {20.0, 20.0, -1.5};
  r.commands.bogie_torque_Nm = {50.0, 50.0, 0.0};
  return r;
}

TEST(Columns, NamesAreUniqueAndTheHeaderIsTheList) {
  const auto& names = columnNames();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  std::ostringstream header;
  writeCsvHeader(header);
  std::string joined;
  for (const auto& n : names) joined += (joined.empty() ? "" : ",") + n;
  EXPECT_EQ(header.str(), joined + "\n");
  EXPECT_EQ(names.front(), "step");
  EXPECT_TRUE(findColumn("starboard_torque_Nm"));
  EXPECT_FALSE(findColumn("sl_torque_Nm"));
  EXPECT_THROW(requireColumn("sl_torque_Nm", "test"), std::invalid_argument);
}

TEST(Columns, CsvRowReadsBackToTheColumnValues) {
  const StepRecord r = sampleRecord();
  std::ostringstream row;
  writeCsvRow(row, r);
  std::vector<double> values;
  columnValues(r, values);
  std::istringstream in(row.str());
  std::size_t i = 0;
  for (std::string cell; std::getline(in, cell, ',');) {
    ASSERT_LT(i, values.size());
    EXPECT_EQ(std::stod(cell), values[i]) << columnNames()[i] << " = " << cell;
    if (stepColumns()[i].integer) {
      EXPECT_EQ(cell.find_first_of(".e"), std::string::npos) << columnNames()[i] << " = " << cell;
    }
    ++i;
  }
  EXPECT_EQ(i, values.size());
  EXPECT_EQ(values[*findColumn("RR_passes")], 2.0);
  EXPECT_EQ(values[*findColumn("rear_torque_Nm")], -1.5);
  EXPECT_EQ(values[*findColumn("port_torque_cmd_Nm")], 50.0);
  EXPECT_EQ(values[*findColumn("total_drawbar_N")], 10.0 + 9 + 8 + 7 + 6 + 5);
}

TEST(Columns, EveryColumnTheStandardPlotsDrawExists) {
  for (const auto& name : standardPlotColumns()) EXPECT_TRUE(findColumn(name)) << name;
}

}  // namespace
}  // namespace rovercosim::logger
