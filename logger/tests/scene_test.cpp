// The 3D scene of a recording: the entities of a step in their frames, a wheel per wheel at its
// centre and an arrow as long as its normal force, the bogie links from pivots to wheels, ruts
// that grow with travel (not with a wheel spinning in place), and the frame transforms.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "foxglove/FrameTransforms.pb.h"
#include "foxglove/SceneUpdate.pb.h"
#include "rovercosim/logger/scene.hpp"

namespace rovercosim::logger {
namespace {

SceneGeometry geometry() {
  SceneGeometry g;
  g.slope_rad = 0.2;
  g.bogie_pivot_m = {{{0.2, -0.4, 0.0}, {0.2, 0.4, 0.0}, {-0.4, 0.0, 0.0}}};
  return g;
}

/// A step with the rover at x = `x`, its wheels 0.1 m apart along x, normal forces 100 * (i + 1) N.
StepRecord stepAt(double x) {
  StepRecord r;
  r.kinematics.time_s = 1.5;
  for (int i = 0; i < kWheelCount; ++i) {
    r.kinematics.position_x_m[i] = x + 0.1 * i;
    r.kinematics.position_y_m[i] = i % 2 ? -0.4 : 0.4;
    r.contacts.force_normal_N[i] = 100.0 * (i + 1);
    r.contacts.sinkage_m[i] = 0.02;
  }
  r.sensors.body_position_m = {x, 0.0, 0.3};
  r.sensors.body_orientation_wxyz = {1.0, 0.0, 0.0, 0.0};
  return r;
}

foxglove::SceneUpdate parse(const std::string& bytes) {
  foxglove::SceneUpdate u;
  EXPECT_TRUE(u.ParseFromString(bytes));
  return u;
}

const foxglove::SceneEntity& entity(const foxglove::SceneUpdate& u, const std::string& id) {
  for (const auto& e : u.entities()) {
    if (e.id() == id) return e;
  }
  ADD_FAILURE() << "no entity " << id;
  return u.entities(0);
}

TEST(Scene, OneWheelAndOneForceArrowPerWheelInTheGroundFrame) {
  const SceneGeometry g = geometry();
  SceneBuilder b(g);
  const foxglove::SceneUpdate u = parse(b.sceneUpdate(stepAt(1.0)));
  ASSERT_EQ(u.entities_size(), 5);
  EXPECT_EQ(entity(u, "body").frame_id(), kSceneBodyFrame);
  const auto& wheels = entity(u, "wheels");
  EXPECT_EQ(wheels.frame_id(), kSceneGroundFrame);
  ASSERT_EQ(wheels.cylinders_size(), kWheelCount);
  EXPECT_DOUBLE_EQ(wheels.cylinders(3).pose().position().x(), 1.3);
  EXPECT_DOUBLE_EQ(wheels.cylinders(3).pose().position().z(), g.wheel_radius_m - 0.02);  // sunk 2 cm
  EXPECT_DOUBLE_EQ(wheels.cylinders(0).size().z(), g.wheel_width_m);
  const auto& forces = entity(u, "normal_forces");
  ASSERT_EQ(forces.arrows_size(), kWheelCount);
  for (int i = 0; i < kWheelCount; ++i) {
    const double length = forces.arrows(i).shaft_length() + forces.arrows(i).head_length();
    EXPECT_NEAR(length, 100.0 * (i + 1) * g.force_scale_m_per_N, 1e-12) << "wheel " << i;
  }
}

TEST(Scene, BogieLinksRunFromEachPivotToItsTwoWheels) {
  SceneBuilder b(geometry());
  const foxglove::SceneUpdate u = parse(b.sceneUpdate(stepAt(0.0)));
  const auto& bogies = entity(u, "bogies");
  ASSERT_EQ(bogies.lines_size(), 1);
  const auto& links = bogies.lines(0);
  ASSERT_EQ(links.points_size(), 2 * 2 * kBogieCount);  // a pair of points per link
  // The rear bogie's pivot (body at x = 0, no rotation: -0.4, 0, 0.3) to wheel RL (index 4).
  EXPECT_DOUBLE_EQ(links.points(8).x(), -0.4);
  EXPECT_DOUBLE_EQ(links.points(8).z(), 0.3);
  EXPECT_DOUBLE_EQ(links.points(9).x(), 0.4);
}

TEST(Scene, RutsGrowWithTravelNotWithTime) {
  SceneBuilder b(geometry());
  for (int k = 0; k < 10; ++k) b.sceneUpdate(stepAt(0.0));  // spinning in place
  foxglove::SceneUpdate u = parse(b.sceneUpdate(stepAt(0.0)));
  ASSERT_EQ(entity(u, "soil").lines_size(), kWheelCount);
  EXPECT_EQ(entity(u, "soil").lines(0).points_size(), 1);
  for (int k = 1; k <= 20; ++k) b.sceneUpdate(stepAt(0.005 * k));  // 10 cm in 5 mm steps
  u = parse(b.sceneUpdate(stepAt(0.105)));
  const auto& rut = entity(u, "soil").lines(0);
  // A point once the wheel is a centimetre past the last: every 1 to 1.5 cm here.
  EXPECT_GE(rut.points_size(), 1 + 6);
  EXPECT_LE(rut.points_size(), 1 + 10);
  for (int k = 1; k < rut.points_size(); ++k) {
    EXPECT_GE(rut.points(k).x() - rut.points(k - 1).x(), 0.01 - 1e-12) << "point " << k;
  }
}

TEST(Scene, FrameTransformsTiltTheGroundAndPlaceTheBody) {
  SceneBuilder b(geometry());
  foxglove::FrameTransforms m;
  ASSERT_TRUE(m.ParseFromString(b.frameTransforms(stepAt(2.0))));
  ASSERT_EQ(m.transforms_size(), 2);
  EXPECT_EQ(m.transforms(0).parent_frame_id(), kSceneWorldFrame);
  EXPECT_EQ(m.transforms(0).child_frame_id(), kSceneGroundFrame);
  // A turn by -slope about y: (w, y) = (cos(-slope/2), sin(-slope/2)).
  EXPECT_NEAR(m.transforms(0).rotation().w(), std::cos(0.1), 1e-12);
  EXPECT_NEAR(m.transforms(0).rotation().y(), -std::sin(0.1), 1e-12);
  EXPECT_EQ(m.transforms(1).child_frame_id(), kSceneBodyFrame);
  EXPECT_DOUBLE_EQ(m.transforms(1).translation().x(), 2.0);
  EXPECT_DOUBLE_EQ(m.transforms(1).timestamp().seconds(), 1.0);
}

}  // namespace
}  // namespace rovercosim::logger
