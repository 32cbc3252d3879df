// The scenario layer's edits: a dotted key set in nested objects and lists, refused naming the
// key when it cannot be; the file keys made absolute against the scenario's folder, in JSON and
// in a parsed scenario, without creating what the scenario left out.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "rovercosim/runtime/scenario_edit.hpp"
#include "rovercosim/runtime/scenario_json.hpp"
#include "scenario.pb.h"

namespace rovercosim::runtime {
namespace {

TEST(DottedKey, SetsNestedKeysAndListEntries) {
  nlohmann::json j = nlohmann::json::parse(R"({"controller": {"schedule": [{"time_s": 0, "torque_Nm": 0}]}})");
  setDottedKey(j, "controller.schedule.0.torque_Nm", 20.0);
  setDottedKey(j, "rover.payload_position_m", 0.3);
  setDottedKey(j, "slope_deg", 12.0);
  EXPECT_EQ(j["controller"]["schedule"][0]["torque_Nm"].get<double>(), 20.0);
  EXPECT_EQ(j["rover"]["payload_position_m"].get<double>(), 0.3);
  EXPECT_EQ(j["slope_deg"].get<double>(), 12.0);
  try {
    setDottedKey(j, "controller.schedule.3.torque_Nm", 1.0);
    FAIL() << "index out of range accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("controller.schedule.3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(setDottedKey(j, "slope_deg.x", 1.0), std::invalid_argument);
  EXPECT_THROW(setDottedKey(j, "rover..x", 1.0), std::invalid_argument);
}

TEST(FileKeys, RelativeNamesResolveAgainstTheFolderAbsoluteOnesStay) {
  nlohmann::json j = nlohmann::json::parse(R"({"soil": {"file": "soils/a.json"},
      "terrain": {"table": {"file": "/data/t.csv"}, "scm": {"load_state": "../ruts.bin", "save_state": ""}}})");
  resolveFileKeys(j, "/work/scenarios");
  EXPECT_EQ(j["soil"]["file"], "/work/scenarios/soils/a.json");
  EXPECT_EQ(j["terrain"]["table"]["file"], "/data/t.csv");
  EXPECT_EQ(j["terrain"]["scm"]["load_state"], "/work/ruts.bin");
  EXPECT_EQ(j["terrain"]["scm"]["save_state"], "");  // empty: no file
  nlohmann::json odd = nlohmann::json::parse(R"({"soil": {"file": 5}, "terrain": 3})");
  resolveFileKeys(odd, "/work");  // what is not a name is the schema check's to report
  EXPECT_EQ(odd["soil"]["file"], 5);
}

TEST(FileKeys, TheSameInAParsedScenarioWithoutCreatingSubMessages) {
  scenario::Scenario sc;
  sc.mutable_terrain()->mutable_scm()->set_save_state("out/ruts.bin");
  resolveFileKeys(sc, "/work");
  EXPECT_EQ(sc.terrain().scm().save_state(), "/work/out/ruts.bin");
  EXPECT_FALSE(sc.has_soil()) << "resolving created the soil block";
  EXPECT_FALSE(sc.terrain().has_table());
  // Every listed key is a key of the schema: a full scenario resolves without a logic error.
  scenario::Scenario full;
  messageFromJsonText(R"({"soil": {"file": "a.json"}, "terrain": {"table": {"file": "t.csv"}}})", full, "scenario");
  resolveFileKeys(full, "/w");
  EXPECT_EQ(full.soil().file(), "/w/a.json");
  EXPECT_EQ(full.terrain().table().file(), "/w/t.csv");
}

}  // namespace
}  // namespace rovercosim::runtime
