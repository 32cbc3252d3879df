// AsyncStepSink: every step reaches every sink, in order, before close() returns (through a
// queue small enough to wrap and fill); sinks are closed once, after their last step; a sink's
// exception reaches the caller; the destructor finishes what close() would.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "rovercosim/logger/async_sink.hpp"

namespace rovercosim::logger {
namespace {

/// Records what it is fed; throws at step `throw_at`, sleeps now and then to let the queue fill.
class Probe final : public StepSink {
 public:
  struct Seen {
    std::vector<std::uint64_t> steps;
    int closes = 0;
    std::size_t steps_at_close = 0;
  };
  Probe(Seen& seen, std::uint64_t throw_at = UINT64_MAX) : seen_(seen), throw_at_(throw_at) {}
  void onStep(const StepRecord& r) override {
    if (r.kinematics.step == throw_at_) throw std::runtime_error("probe failed at step " + std::to_string(throw_at_));
    if (r.kinematics.step % 997 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    seen_.steps.push_back(r.kinematics.step);
  }
  void close() override {
    ++seen_.closes;
    seen_.steps_at_close = seen_.steps.size();
  }

 private:
  Seen& seen_;
  std::uint64_t throw_at_;
};

StepRecord stepRecord(std::uint64_t k) {
  StepRecord r;
  r.kinematics.step = k;
  r.contacts.step = k;
  return r;
}

std::vector<std::unique_ptr<StepSink>> probes(Probe::Seen& a, Probe::Seen& b, std::uint64_t b_throws_at = UINT64_MAX) {
  std::vector<std::unique_ptr<StepSink>> sinks;
  sinks.push_back(std::make_unique<Probe>(a));
  sinks.push_back(std::make_unique<Probe>(b, b_throws_at));
  return sinks;
}

TEST(AsyncStepSink, EveryStepInOrderThenOneClose) {
  constexpr std::uint64_t kSteps = 20'000;
  Probe::Seen a, b;
  AsyncStepSink sink(probes(a, b), 5, 3);  // wraps and fills many times
  for (std::uint64_t k = 0; k < kSteps; ++k) sink.onStep(stepRecord(k));
  sink.close();
  sink.close();  // idempotent
  for (const Probe::Seen* s : {&a, &b}) {
    ASSERT_EQ(s->steps.size(), kSteps);
    for (std::uint64_t k = 0; k < kSteps; ++k) ASSERT_EQ(s->steps[k], k);
    EXPECT_EQ(s->closes, 1);
    EXPECT_EQ(s->steps_at_close, kSteps);
  }
  EXPECT_THROW(sink.onStep(stepRecord(kSteps)), std::logic_error);
}

TEST(AsyncStepSink, FewerStepsThanABatchAreFedAtClose) {
  Probe::Seen a, b;
  AsyncStepSink sink(probes(a, b), 256, 32);
  for (std::uint64_t k = 0; k < 7; ++k) sink.onStep(stepRecord(k));
  sink.close();
  EXPECT_EQ(a.steps.size(), 7u);
  EXPECT_EQ(b.steps_at_close, 7u);
}

TEST(AsyncStepSink, ASinksExceptionReachesTheCaller) {
  Probe::Seen a, b;
  AsyncStepSink sink(probes(a, b, 100), 8, 1);
  bool thrown = false;
  try {
    for (std::uint64_t k = 0; k < 100'000; ++k) sink.onStep(stepRecord(k));
    sink.close();
  } catch (const std::runtime_error& e) {
    thrown = true;
    EXPECT_STREQ(e.what(), "probe failed at step 100");
  }
  EXPECT_TRUE(thrown);
  EXPECT_EQ(b.steps.size(), 100u);  // nothing after the failure
  EXPECT_EQ(b.closes, 0);           // a failed recording is not closed as if complete
}

TEST(AsyncStepSink, DestructorFinishesTheRecording) {
  Probe::Seen a, b;
  {
    AsyncStepSink sink(probes(a, b), 16, 4);
    for (std::uint64_t k = 0; k < 1000; ++k) sink.onStep(stepRecord(k));
  }
  EXPECT_EQ(a.steps.size(), 1000u);
  EXPECT_EQ(a.closes, 1);
}

TEST(AsyncStepSink, RejectsABatchLargerThanTheQueue) {
  EXPECT_THROW(AsyncStepSink({}, 4, 5), std::invalid_argument);
  EXPECT_THROW(AsyncStepSink({}, 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace rovercosim::logger
