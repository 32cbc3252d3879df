// Reproducers of bugs found by the fuzz targets (tests/fuzz). Each names the input file in
// regressions/<target>/ it was reduced from.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "rovercosim/runtime/scenario_json.hpp"
#include "scenario.pb.h"

namespace {

// fuzz_scenario, regressions/scenario/number_overflow_1e400.json: a JSON number outside the
// range of double makes nlohmann::json::parse throw json::out_of_range (error 406), which is
// not a parse_error, so it escaped messageFromJsonText as a non-std::invalid_argument
// exception (the CLI then exits 1 "error" instead of 2 "bad input", docs/product.md §6).
TEST(FuzzScenarioRegression, NumberOutOfDoubleRangeIsASchemaError) {
  for (const std::string text : {R"({"dt_s":1e400})", R"({"duration_s":-1e999})", R"({"rover":{"payload_position_m":1e309}})"}) {
    rovercosim::scenario::Scenario sc;
    try {
      rovercosim::runtime::messageFromJsonText(text, sc, "scenario");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("scenario"), std::string::npos) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not std::invalid_argument for " << text << ": " << e.what();
    }
  }
}

}  // namespace
