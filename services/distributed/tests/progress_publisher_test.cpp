// The logger's RunProgress publisher: throttled to its period of wall time, always on the last
// step, once more on close for steps not yet published; means from logger::RecentSteps.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>

#include "progress.hpp"
#include "rovercosim/transport/memory_transport.hpp"

namespace rovercosim::distributed::detail {
namespace {

using namespace std::chrono_literals;

runtime::RunSetup setupOf(std::uint64_t total_steps) {
  runtime::RunSetup s;
  s.run_id = 77;
  s.total_steps = total_steps;
  s.summary.wheel_radius_m = 0.2;
  return s;
}

logger::StepRecord recordOf(std::uint64_t step) {
  logger::StepRecord r;
  r.kinematics.step = step;
  r.kinematics.time_s = 0.001 * static_cast<double>(step + 1);
  for (std::size_t i = 0; i < r.contacts.force_normal_N.size(); ++i) {
    r.contacts.force_normal_N[i] = 200.0 + 10.0 * static_cast<double>(i);
    r.contacts.slip[i] = 0.25;
    r.commands.wheel_speed_rad_s[i] = 1.0;
  }
  r.sensors.body_velocity_m_s[0] = 0.1;  // rover slip 1 - 0.1 / (0.2 * 1) = 0.5
  return r;
}

struct Fixture {
  std::shared_ptr<transport::MemoryBus> bus = std::make_shared<transport::MemoryBus>();
  transport::MemoryTransport node{bus};
  transport::MemoryTransport observer{bus};
  std::unique_ptr<transport::Reader<messages::RunProgress>> reader = observer.reader<messages::RunProgress>();
};

TEST(ProgressPublisher, PublishesOnTheLastStepWhateverThePeriod) {
  Fixture f;
  ProgressPublisher publisher(f.node, setupOf(10), 1h);
  messages::RunProgress p;
  for (std::uint64_t k = 0; k < 9; ++k) publisher.onStep(recordOf(k));
  EXPECT_FALSE(f.reader->take(p)) << "published before its period";
  publisher.onStep(recordOf(9));
  ASSERT_TRUE(f.reader->take(p));
  EXPECT_EQ(p.run_id, 77u);
  EXPECT_EQ(p.step, 9u);
  EXPECT_EQ(p.total_steps, 10u);
  EXPECT_EQ(p.samples, 10u);
  EXPECT_DOUBLE_EQ(p.time_s, 0.010);
  EXPECT_DOUBLE_EQ(p.mean_slip, 0.25);
  EXPECT_NEAR(p.rover_slip, 0.5, 1e-12);
  EXPECT_GT(p.nfd_N, 0.0);
  publisher.close();
  EXPECT_FALSE(f.reader->take(p)) << "close published again with nothing new";
}

TEST(ProgressPublisher, CloseSendsTheStepsNotYetPublished) {
  Fixture f;
  ProgressPublisher publisher(f.node, setupOf(100), 1h);
  for (std::uint64_t k = 0; k < 5; ++k) publisher.onStep(recordOf(k));
  messages::RunProgress p;
  EXPECT_FALSE(f.reader->take(p));
  publisher.close();
  ASSERT_TRUE(f.reader->take(p));
  EXPECT_EQ(p.step, 4u);
  EXPECT_EQ(p.samples, 5u);
  publisher.close();  // idempotent
  EXPECT_FALSE(f.reader->take(p));
}

TEST(ProgressPublisher, PeriodThrottlesAndMeansStartAgain) {
  Fixture f;
  ProgressPublisher publisher(f.node, setupOf(1000), 0ms);  // every step is due
  publisher.onStep(recordOf(0));
  publisher.onStep(recordOf(1));
  messages::RunProgress p;
  ASSERT_TRUE(f.reader->take(p));  // keep-last 1: the newest
  EXPECT_EQ(p.step, 1u);
  EXPECT_EQ(p.samples, 1u) << "the means are over the steps since the previous sample";
}

}  // namespace
}  // namespace rovercosim::distributed::detail
