// ROVERCOSIM_FAULT parsing (services/distributed/src/fault.hpp): accepted forms, rejected ones
// name the variable, and the environment only arms the named role.
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "fault.hpp"

namespace rovercosim::services::detail {
namespace {

TEST(FaultParams, ParsesModeRoleAndStep) {
  const FaultParams f = parseFault("stop:logger:731");
  EXPECT_EQ(f.mode, FaultMode::kStop);
  EXPECT_EQ(f.role, Role::kLogger);
  EXPECT_EQ(f.step, 731u);
  EXPECT_EQ(parseFault("exit:coordinator:0").mode, FaultMode::kExit);
  EXPECT_EQ(parseFault("kill:plant:12").role, Role::kPlant);
}

TEST(FaultParams, RejectsMalformedValuesNamingTheVariable) {
  for (const char* bad : {"", "exit", "exit:plant", "boom:plant:3", "exit:rover:3", "exit:plant:-1", "exit:plant:3x",
                          "exit:plant:"}) {
    try {
      parseFault(bad);
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("ROVERCOSIM_FAULT"), std::string::npos) << e.what();
    }
  }
}

TEST(FaultParams, EnvironmentArmsOnlyTheNamedRole) {
  ::setenv("ROVERCOSIM_FAULT", "kill:terrain:40", 1);
  EXPECT_TRUE(faultFromEnvironment(Role::kTerrain).has_value());
  EXPECT_FALSE(faultFromEnvironment(Role::kPlant).has_value());
  ::setenv("ROVERCOSIM_FAULT", "", 1);
  EXPECT_FALSE(faultFromEnvironment(Role::kTerrain).has_value());
  ::unsetenv("ROVERCOSIM_FAULT");
  EXPECT_FALSE(faultFromEnvironment(Role::kTerrain).has_value());
}

TEST(FaultParams, NotDueBeforeItsStep) {
  std::optional<FaultParams> f = parseFault("exit:plant:100");
  maybeInjectFault(f, 99);  // would end this process if it fired
  EXPECT_TRUE(f.has_value());
  std::optional<FaultParams> none;
  maybeInjectFault(none, 1000000);
  SUCCEED();
}

}  // namespace
}  // namespace rovercosim::services::detail
