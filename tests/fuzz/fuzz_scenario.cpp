// Fuzz target: scenario JSON text -> rovercosim::scenario::Scenario (messageFromJsonText), then
// the whole run set-up (setupFromScenarioJson). Bad input must end in std::invalid_argument
// (SchemaError derives from it); anything else escaping, a crash, a hang, UB or a leak is a bug.
// Oracle beyond "no crash": a set-up that succeeds must be reproducible from its own canonical
// JSON, because every process of a distributed run rebuilds it from that text (docs/product.md §1).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "rovercosim/runtime/scenario_json.hpp"
#include "rovercosim/runtime/run_setup.hpp"
#include "scenario.pb.h"

namespace {

// Relative soil file names resolve here: a directory that does not exist, so the fuzzer cannot
// wander through the file system via relative names.
constexpr const char* kBaseDir = "/nonexistent/rovercosim-fuzz";

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_scenario: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rovercosim::scenario::Scenario scenario;
  try {
    rovercosim::runtime::messageFromJsonText(text, scenario, "scenario");
  } catch (const std::invalid_argument&) {
    // Rejected with a message: the expected outcome for most inputs.
  }

  rovercosim::runtime::RunSetup setup;
  try {
    setup = rovercosim::runtime::setupFromScenarioJson(text, "scenario", kBaseDir);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  // Canonical JSON must build again, to the same canonical JSON and step count.
  rovercosim::runtime::RunSetup again;
  try {
    again = rovercosim::runtime::setupFromScenarioJson(setup.scenario_json, "canonical", kBaseDir);
  } catch (const std::invalid_argument& e) {
    fail("canonical JSON of an accepted scenario is rejected", std::string(e.what()) + "\n" + setup.scenario_json);
  }
  if (again.scenario_json != setup.scenario_json) {
    fail("canonical JSON is not a fixed point", setup.scenario_json + "\n!=\n" + again.scenario_json);
  }
  if (again.total_steps != setup.total_steps || again.dt_s != setup.dt_s) {
    fail("canonical JSON gives a different step count or dt", setup.scenario_json);
  }
  return 0;
}
