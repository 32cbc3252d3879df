// Readiness by role (step_node.hpp, missingRoles): a step endpoint counts the roles of what it
// matched, so an outside endpoint never stands in for one of the run's own nodes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rovercosim/runtime/step_node.hpp"

namespace rovercosim::runtime {
namespace {

std::string missing(const std::vector<std::string>& tags, std::initializer_list<Role> need, const RunSetup& setup) {
  return missingRoles("rovercosim/wheel_contacts", tags, need, setup, "readers");
}

TEST(MissingRoles, EveryRoleTaggedIsReady) {
  const RunSetup setup;
  EXPECT_EQ(missing({"plant", "logger"}, {Role::kPlant, Role::kLogger}, setup), "");
  EXPECT_EQ(missing({"logger", "", "plant", "observer"}, {Role::kPlant, Role::kLogger}, setup), "");
}

TEST(MissingRoles, AnOutsideReaderDoesNotStandInForTheLogger) {
  // The run that lost 72 samples: the terrain's writer saw the plant and an outside reader.
  const RunSetup setup;
  const std::string why = missing({"plant", ""}, {Role::kPlant, Role::kLogger}, setup);
  EXPECT_NE(why.find("no readers of logger"), std::string::npos) << why;
  EXPECT_NE(why.find("matched: plant, 1 untagged or observer"), std::string::npos) << why;
  EXPECT_NE(missing({"plant", "observer"}, {Role::kPlant, Role::kLogger}, setup), "");
}

TEST(MissingRoles, AnUntaggedEndpointPlaysAnExternalRoleOnly) {
  RunSetup setup;
  EXPECT_NE(missing({"", "logger"}, {Role::kController, Role::kLogger}, setup), "");  // internal controller
  setup.external_controller = true;
  EXPECT_EQ(missing({"", "logger"}, {Role::kController, Role::kLogger}, setup), "");
  EXPECT_EQ(missing({"controller", "logger"}, {Role::kController, Role::kLogger}, setup), "");  // tagged also counts
  // One untagged endpoint counts once: an external terrain and controller need two.
  setup.external_terrain = true;
  const std::string why = missing({""}, {Role::kTerrain, Role::kController}, setup);
  EXPECT_NE(why.find("controller (external)"), std::string::npos) << why;
  EXPECT_EQ(missing({"", ""}, {Role::kTerrain, Role::kController}, setup), "");
  // "observer" is a tool of ours, never a role.
  EXPECT_NE(missing({"observer"}, {Role::kTerrain}, setup), "");
}

}  // namespace
}  // namespace rovercosim::runtime
