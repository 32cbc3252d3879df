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
  EXPECT_EQ(parseFault("hold:logger:5").mode, FaultMode::kHold);
}

TEST(FaultParams, RejectsMalformedValuesNamingTheVariable) {
  for (const char* bad : {"", "exit", "exit:plant", "boom:plant:3", "exit:rover:3", "exit:plant:-1", "exit:plant:3x",
                          "exit:plant:", "hold:coordinator:3"}) {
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

TEST(FaultParams, AHoldIsAnnouncedOnceAndKeepsHolding) {
  std::optional<FaultParams> f = parseFault("hold:terrain:10");
  maybeInjectFault(f, 9);
  ASSERT_TRUE(f.has_value());
  EXPECT_FALSE(f->holding);
  maybeInjectFault(f, 10);  // returns: the caller stops stepping
  ASSERT_TRUE(f.has_value());
  EXPECT_TRUE(f->holding);
  maybeInjectFault(f, 11);
  EXPECT_TRUE(f->holding);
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
SilenceTimes times() {
  SilenceTimes t;  // the coordinator's, with a 1 s heartbeat timeout
  t.timeout_s = 1.0;
  t.fresh_s = 0.3;
  t.shared_window_s = 0.3;
  t.grace_s = 0.6;
  t.blind_limit_s = 3.0;
  return t;
}

using Kind = SilenceVerdict::Kind;

/// A verdict that blames `node`, with `silent` roles silent (any number when not given).
void expectLost(const SilenceVerdict& v, std::size_t node, std::size_t silent = 0) {
  ASSERT_EQ(v.kind, Kind::kLost);
  EXPECT_EQ(v.node, node);
  if (silent > 0) EXPECT_EQ(v.silent, silent);
}

TEST(SilenceJudge, BlamesALoneSilenceWhileOthersAreHeard) {
  SilenceJudge judge(times());
  EXPECT_EQ(judge.judge({0.05, 0.99, 0.02, 0.08}, 10.0).kind, Kind::kNone);
  expectLost(judge.judge({0.05, 1.01, 0.02, 0.60}, 10.02), 1, 1);
}

TEST(SilenceJudge, BlamesNobodyWhileNobodyIsHeardAndTheVictimOnceTheOthersSpeak) {
  // The logger (3) died; its death stalled what the coordinator hears from everybody for 1.6 s
  // (the old Fast DDS shared-memory stall). The longest silence is not evidence: the plant's.
  SilenceJudge judge(times());
  EXPECT_EQ(judge.judge({1.02, 0.99, 1.00, 1.01}, 20.0).kind, Kind::kNone);
  EXPECT_EQ(judge.judge({1.62, 1.59, 1.60, 1.61}, 20.6).kind, Kind::kNone);  // past the grace: still nobody heard
  EXPECT_EQ(judge.judge({1.32, 1.61, 1.62, 1.63}, 20.62).kind, Kind::kNone);  // the stall ends...
  expectLost(judge.judge({0.02, 0.05, 0.01, 1.71}, 20.7), 3);      // ...and they speak again
}

TEST(SilenceJudge, NobodyHeardPastTheBlindLimitIsTheCoordinatorsOwnLoss) {
  SilenceJudge judge(times());
  EXPECT_EQ(judge.judge({2.90, 2.95, 2.99, 2.97}, 7.0).kind, Kind::kNone);
  const SilenceVerdict v = judge.judge({3.01, 3.05, 3.10, 3.02}, 7.02);
  EXPECT_EQ(v.kind, Kind::kBlind);
  EXPECT_EQ(v.silent, 4u);
}

TEST(SilenceJudge, OfSeveralSilentTheOneThatStoppedFirstByAClearMargin) {
  // Terrain (1) stopped first; the plant (0) stopped 0.5 s later; the controller is heard.
  SilenceJudge judge(times());
  expectLost(judge.judge({1.05, 1.55, 0.02, 0.5}, 3.0), 1, 2);
}

TEST(SilenceJudge, SilencesThatBeganTogetherAreWaitedOutBeforeTheFirstIsNamed) {
  SilenceJudge judge(times());
  EXPECT_EQ(judge.judge({1.01, 1.05, 0.02, 0.05}, 5.0).kind, Kind::kNone);
  EXPECT_EQ(judge.judge({1.50, 1.54, 0.03, 0.05}, 5.49).kind, Kind::kNone);
  expectLost(judge.judge({1.61, 1.65, 0.01, 0.05}, 5.61), 1, 2);
}

TEST(SilenceJudge, AnEndedSharedSilenceDoesNotShortenTheNextGrace) {
  SilenceJudge judge(times());
  EXPECT_EQ(judge.judge({1.01, 1.02, 0.1, 0.1}, 1.0).kind, Kind::kNone);
  EXPECT_EQ(judge.judge({0.01, 0.02, 0.1, 0.1}, 1.2).kind, Kind::kNone);  // both came back
  EXPECT_EQ(judge.judge({1.01, 1.02, 0.1, 0.1}, 5.0).kind, Kind::kNone);  // a new shared silence
  EXPECT_EQ(judge.judge({1.30, 1.31, 0.1, 0.1}, 5.3).kind, Kind::kNone);
  EXPECT_EQ(judge.judge({1.61, 1.62, 0.1, 0.1}, 5.61).kind, Kind::kLost);
}

TEST(SilenceJudge, SharedSilenceIsTheSecondLongest) {
  EXPECT_DOUBLE_EQ(sharedSilence({1.5, 0.1, 0.4, 0.2}), 0.4);
  EXPECT_DOUBLE_EQ(sharedSilence({0.3}), 0.0);
}

}  // namespace
}  // namespace rovercosim::distributed::detail
