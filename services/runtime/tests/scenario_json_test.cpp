// Schema-driven JSON loading: every kind of bad input names its key.
#include <gtest/gtest.h>

#include "options.pb.h"
#include "rovercosim/runtime/scenario_json.hpp"
#include "rovercosim/runtime/soil_loader.hpp"
#include "rovercosim/terrain/soil_model.hpp"
#include "rovercosim/terrain/wong_reece_wheel.hpp"
#include "scenario.pb.h"

namespace rovercosim::runtime {
namespace {

std::string errorOf(const std::string& text) {
  scenario::Scenario s;
  try {
    messageFromJsonText(text, s, "scenario");
  } catch (const SchemaError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonSchema, DefaultsAreApplied) {
  scenario::Scenario s;
  messageFromJsonText(R"({"soil": {"builtin": "A"}})", s, "scenario");
  EXPECT_DOUBLE_EQ(s.dt_s(), 0.001);
  EXPECT_DOUBLE_EQ(s.contact().c1(), terrain::ContactModelParams{}.c1);  // one calibrated default
  EXPECT_EQ(s.rover().mass_config(), "middle");
  EXPECT_EQ(s.controller().mode(), "passive");
  EXPECT_FALSE(s.soil().has_custom());  // has required keys: not created by default
}

TEST(JsonSchema, ErrorsNameTheKey) {
  EXPECT_NE(errorOf(R"({"dt_s": 0.001, "bogus": 1})").find("scenario.bogus: unknown key"), std::string::npos);
  EXPECT_NE(errorOf(R"({"dt_s": -1})").find("scenario.dt_s: -1 is outside the allowed range (0, 0.01] s"), std::string::npos);
  EXPECT_NE(errorOf(R"({"dt_s": "fast"})").find("scenario.dt_s: expected a number, got string"), std::string::npos);
  EXPECT_NE(errorOf(R"({"slope_deg": 90})").find("scenario.slope_deg"), std::string::npos);
  EXPECT_NE(errorOf(R"({"rover": {"mass_config": "top"}})").find("scenario.rover.mass_config: 'top' is not one of"), std::string::npos);
  EXPECT_NE(errorOf(R"({"contact": {"quadrature_points": 2.5}})").find("scenario.contact.quadrature_points: expected a whole number"), std::string::npos);
  EXPECT_NE(errorOf(R"({"controller": {"schedule": [{"time_s": 1}]}})").find("scenario.controller.schedule[0].torque_Nm: required key is missing"), std::string::npos);
  EXPECT_NE(errorOf(R"({"soil": {"custom": {"n": 1}}})").find("scenario.soil.custom.c_Pa: required key is missing"), std::string::npos);
  EXPECT_NE(errorOf("{\"dt_s\": ").find("scenario: malformed JSON"), std::string::npos);
  EXPECT_NE(errorOf("[1, 2]").find("scenario: expected an object, got array"), std::string::npos);
}

TEST(JsonSchema, RoundTripsThroughCanonicalJson) {
  scenario::Scenario a, b;
  messageFromJsonText(R"({"name": "x", "slope_deg": 12, "controller": {"mode": "schedule",
      "schedule": [{"time_s": 0, "torque_Nm": 0}, {"time_s": 3, "torque_Nm": 20}]}})", a, "scenario");
  messageFromJson(messageToJson(a), b, "scenario");
  EXPECT_EQ(a.SerializeAsString(), b.SerializeAsString());
}

TEST(JsonSchema, TerrainModelChoicesAreTheSoilModelTable) {
  // The schema lists the names terrain.model accepts; the terrain library's table is the one the
  // runs use. They must be the same words in the same order.
  const auto* field = scenario::Terrain::descriptor()->FindFieldByName("model");
  ASSERT_NE(field, nullptr);
  std::string table;
  for (const auto& [kind, name] : terrain::kSoilModelNames) table += (table.empty() ? "" : "|") + std::string(name);
  EXPECT_EQ(field->options().GetExtension(schema::choices), table);
  EXPECT_EQ(field->options().GetExtension(schema::default_string),
            terrain::soilModelName(terrain::SoilModelKind::kWongReece));
}

TEST(SoilLoader, BuiltinCustomAndUnknown) {
  EXPECT_EQ(loadSoil("B").k_phi, 820e3);
  scenario::SoilChoice choice;
  messageFromJsonText(R"({"custom": {"n": 1, "c_Pa": 100, "phi_deg": 30, "k_c": 0, "k_phi": 1e6, "K_m": 0.01}})",
                      choice, "soil");
  const auto soil = soilFromChoice(choice, "soil");
  EXPECT_NEAR(soil.friction_angle_rad, 30.0 * 3.14159265358979 / 180.0, 1e-12);
  EXPECT_THROW(loadSoil("no-such-soil"), std::invalid_argument);
  scenario::SoilChoice none;
  EXPECT_THROW(soilFromChoice(none, "soil"), SchemaError);
}

}  // namespace
}  // namespace rovercosim::runtime
