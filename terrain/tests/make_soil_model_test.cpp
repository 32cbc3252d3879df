// The soil-model interface: makeSoilModel builds the model a scenario names, and Wong–Reece
// behind the interface is the model it was.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "soil_fixtures.hpp"

namespace rovercosim::terrain {
namespace {

using fixtures::soilA;

TEST(SoilModels, MakeSoilModelBuildsTheModelNamed) {
  SoilModelConfig c;
  c.terrain = soilA();
  c.kind = SoilModelKind::kWongReece;
  EXPECT_EQ(makeSoilModel(c)->name(), "wong-reece");
  c.kind = SoilModelKind::kScm;
  EXPECT_EQ(makeSoilModel(c)->name(), "scm");
  for (SoilModelKind k : {SoilModelKind::kWongReece, SoilModelKind::kScm, SoilModelKind::kTable}) {
    EXPECT_EQ(soilModelKind(soilModelName(k)), k);
  }
  try {
    soilModelKind("bekker");
    FAIL() << "an unknown model name was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wong-reece"), std::string::npos) << e.what();
  }
}

TEST(WongReeceModel, IsTheEngineBehindTheInterface) {
  const TerrainParams p = soilA();
  WongReeceEngine direct(p);
  TerrainState state = direct.initialState();
  SoilModelConfig c;
  c.terrain = p;
  auto model = makeSoilModel(c);
  EXPECT_EQ(model->name(), "wong-reece");
  WheelInputs in{};
  WheelOutputs a{}, b{};
  for (int k = 0; k < 200; ++k) {
    for (int i = 0; i < kWheelCount; ++i) {
      in[i] = {.position_x_m = 0.01 * k + 0.3 * i, .position_y_m = 0.2 * (i % 2), .v_lon_m_s = 0.05, .v_lat_m_s = 0.001,
               .omega_rad_s = 0.4, .sinkage_m = 0.01 + 0.001 * i};
    }
    direct.step(state, in, a);
    model->step(in, b);
    for (int i = 0; i < kWheelCount; ++i) {
      ASSERT_EQ(a[i].force_lon_N, b[i].force_lon_N);
      ASSERT_EQ(a[i].force_normal_N, b[i].force_normal_N);
      ASSERT_EQ(a[i].jacobian, b[i].jacobian);
      ASSERT_EQ(a[i].passes, b[i].passes);
    }
  }
}

}  // namespace
}  // namespace rovercosim::terrain
