// ROVERCOSIM_FAULT parsing (services/distributed/src/fault.hpp): accepted forms, rejected ones
// name the variable, and the environment only arms the named role. The coordinator's blame rule
// for silent nodes (silence.hpp).
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "fault.hpp"
#include "silence.hpp"

namespace rovercosim::distributed::detail {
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

// Timeout 1 s, silences within 0.3 s of the longest are shared, a shared one waits 0.6 s.
TEST(SilenceJudge, BlamesALoneSilenceAtOnce) {
  SilenceJudge judge(1.0, 0.3, 0.6);
  EXPECT_FALSE(judge.judge({0.05, 0.99, 0.02, 0.08}, 10.0).has_value());
  const auto lost = judge.judge({0.05, 1.01, 0.02, 0.60}, 10.02);
  ASSERT_TRUE(lost.has_value());
  EXPECT_EQ(*lost, 1u);
}

TEST(SilenceJudge, WaitsOutASharedSilenceAndBlamesTheNodeThatStaysSilent) {
  // Node 3 died; its death stalled what the coordinator hears from everybody for about 1 s.
  SilenceJudge judge(1.0, 0.3, 0.6);
  EXPECT_FALSE(judge.judge({1.00, 0.99, 1.00, 1.01}, 20.0).has_value());  // plant is not the longest
  EXPECT_FALSE(judge.judge({1.20, 1.19, 1.20, 1.21}, 20.2).has_value());  // still within the grace
  const auto lost = judge.judge({0.02, 0.05, 0.01, 1.31}, 20.3);           // the others speak again
  ASSERT_TRUE(lost.has_value());
  EXPECT_EQ(*lost, 3u);
}

TEST(SilenceJudge, ASilenceThatStaysSharedBlamesTheLongestAfterTheGrace) {
  SilenceJudge judge(1.0, 0.3, 0.6);
  EXPECT_FALSE(judge.judge({1.01, 1.05, 0.90, 0.95}, 5.0).has_value());
  EXPECT_FALSE(judge.judge({1.50, 1.54, 1.39, 1.44}, 5.49).has_value());
  const auto lost = judge.judge({1.61, 1.65, 1.50, 1.55}, 5.61);
  ASSERT_TRUE(lost.has_value());
  EXPECT_EQ(*lost, 1u);
  EXPECT_EQ(judge.sharedBy({1.61, 1.65, 1.50, 1.55}, 1), 4u);
}

TEST(SilenceJudge, AnEndedSharedSilenceDoesNotShortenTheNextGrace) {
  SilenceJudge judge(1.0, 0.3, 0.6);
  EXPECT_FALSE(judge.judge({1.01, 1.02, 0.1, 0.1}, 1.0).has_value());
  EXPECT_FALSE(judge.judge({0.01, 0.02, 0.1, 0.1}, 1.2).has_value());  // both came back
  EXPECT_FALSE(judge.judge({1.01, 1.02, 0.1, 0.1}, 5.0).has_value());  // a new shared silence
  EXPECT_FALSE(judge.judge({1.30, 1.31, 0.1, 0.1}, 5.3).has_value());
  EXPECT_TRUE(judge.judge({1.61, 1.62, 0.1, 0.1}, 5.61).has_value());
}

}  // namespace
}  // namespace rovercosim::distributed::detail
