// Unit tests of the spatial algebra, kinematics, CRBA and RNEA, and of parameter validation.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "rovercosim/plant/plant.hpp"

namespace rovercosim::plant {
namespace {

using spatial::Mat3;
using spatial::Vec3;
using spatial::Vec6;

// A generic, non-trivial state: tilted body, bent bogies, spinning wheels, moving base.
PlantState randomState(const PlantModel& model, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  PlantState s = initialState(model);
  Eigen::Quaterniond q(1.0, 0.3 * U(rng), 0.3 * U(rng), 0.3 * U(rng));
  q.normalize();
  s.q.head<3>() = Vec3(U(rng), U(rng), 0.3 + 0.1 * U(rng));
  s.q(3) = q.w();
  s.q(4) = q.x();
  s.q(5) = q.y();
  s.q(6) = q.z();
  for (int i = kBogieQ; i < kNq; ++i) s.q(i) = 0.4 * U(rng);
  for (int i = 0; i < kNv; ++i) s.u(i) = U(rng);
  return s;
}

TEST(Spatial, AxisRotationIsTheRotationAboutThatAxis) {
  for (int axis = 0; axis < 3; ++axis) {
    for (double angle : {-2.0, -0.3, 0.0, 0.7, 3.0}) {
      const Mat3 expected = Eigen::AngleAxisd(angle, spatial::Vec3::Unit(axis)).toRotationMatrix();
      EXPECT_LT((spatial::axisRotation(axis, angle) - expected).norm(), 1e-15) << "axis " << axis << " angle " << angle;
    }
  }
}

TEST(Spatial, TransformCompositionMatchesMatrixProduct) {
  spatial::Transform a{spatial::axisRotation(1, 0.3).transpose(), Vec3(0.1, -0.2, 0.3)};
  spatial::Transform b{spatial::axisRotation(0, -0.7).transpose(), Vec3(-0.4, 0.5, 0.2)};
  const spatial::Mat6 expected = b.matrix() * a.matrix();
  EXPECT_LT(((b * a).matrix() - expected).norm(), 1e-12);
  Vec6 f;
  f << 1.0, -2.0, 3.0, 0.5, 0.25, -1.5;
  EXPECT_LT((a.applyTransposeForce(f) - a.matrix().transpose() * f).norm(), 1e-12);
}

TEST(Spatial, RigidInertiaTransformMatchesMatrixForm) {
  const Mat3 Ic = spatial::boxInertia(3.0, 0.4, 0.2, 0.1);
  const Vec3 c(0.1, -0.05, 0.2);
  const spatial::RigidInertia I = spatial::RigidInertia::fromCom(3.0, c, Ic);
  EXPECT_LT((I.matrix() - spatial::spatialInertia(3.0, c, Ic)).norm(), 1e-12);
  spatial::Transform X{spatial::axisRotation(0, 0.4).transpose(), Vec3(0.3, 0.2, -0.1)};
  const spatial::Mat6 expected = X.matrix().transpose() * I.matrix() * X.matrix();
  EXPECT_LT((I.toParent(X).matrix() - expected).norm(), 1e-12);
}

TEST(Spatial, CrossProductsAreDual) {
  Vec6 v, m, f;
  v << 0.1, 0.2, -0.3, 1.0, -1.0, 0.5;
  m << -0.4, 0.3, 0.2, 0.1, 0.7, -0.2;
  f << 0.9, -0.1, 0.4, -0.6, 0.2, 0.3;
  // (v x m) . f == -m . (v x* f)
  EXPECT_NEAR(spatial::crossMotion(v, m).dot(f), -m.dot(spatial::crossForce(v, f)), 1e-12);
}

TEST(Dynamics, MassMatrixSymmetricPositiveDefinite) {
  const PlantModel model{PlantParams{}};
  PlantWorkspace ws;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const PlantState s = randomState(model, seed);
    computeMassMatrix(model, ws, s);
    const MatV M = ws.M;
    EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
    Eigen::SelfAdjointEigenSolver<MatV> eig(M);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 1e-4) << "seed " << seed;
    EXPECT_EQ(Eigen::LLT<MatV>(M).info(), Eigen::Success);
  }
}

TEST(Dynamics, CrbaMatchesRneaColumns) {
  const PlantModel model{PlantParams{}};
  PlantWorkspace ws;
  const PlantState s = randomState(model, 7);
  computeMassMatrix(model, ws, s);
  const MatV M = ws.M;
  const VecV bias = inverseDynamics(model, ws, s, VecV::Zero());
  for (int j = 0; j < kNv; ++j) {
    const VecV col = inverseDynamics(model, ws, s, VecV::Unit(j)) - bias;
    EXPECT_LT((col - M.col(j)).norm(), 1e-9 * (1.0 + M.col(j).norm())) << "column " << j;
  }
}

// Independent check: M = sum over bodies of J_com^T m J_com + J_w^T I_G J_w.
TEST(Dynamics, CrbaMatchesBodyJacobianSum) {
  PlantParams params;
  params.rover.mass_config = MassConfig::kSlidingPayload;
  const PlantModel model{params};
  PlantWorkspace ws;
  PlantState s = randomState(model, 11);
  s.payload_position_m = 0.3;
  computeMassMatrix(model, ws, s);
  const MatV M = ws.M;
  MatV expected = MatV::Zero();
  PointJacobian J;
  for (int b = 0; b < kNumBodies; ++b) {
    const Vec3 com_G = ws.p_G_m[b] + ws.R_G[b] * model.inertia[b].com_m;
    pointJacobian(model, ws, b, com_G, J);
    const Mat3 I_G = ws.R_G[b] * model.inertia[b].inertia_com_kg_m2 * ws.R_G[b].transpose();
    expected += model.inertia[b].mass_kg * J.topRows<3>().transpose() * J.topRows<3>() +
                J.bottomRows<3>().transpose() * I_G * J.bottomRows<3>();
  }
  for (const auto& [pos, mass] : movableMasses(model, s.payload_position_m)) {
    pointJacobian(model, ws, 0, ws.p_G_m[0] + ws.R_G[0] * pos, J);
    expected += mass * J.topRows<3>().transpose() * J.topRows<3>();
  }
  EXPECT_LT((M - expected).norm(), 1e-10 * M.norm());
}

TEST(Dynamics, FreeFallNeedsNoGeneralisedForce) {
  const PlantModel model{PlantParams{}};
  PlantWorkspace ws;
  PlantState s = randomState(model, 3);
  s.u.setZero();
  updateKinematics(model, ws, s);
  VecV udot = VecV::Zero();
  // Every body accelerates with g: body-frame spatial acceleration [0; R^T g].
  udot.segment<3>(3) = ws.R_G[0].transpose() * model.gravity_G_m_s2;
  const VecV tau = inverseDynamics(model, ws, s, udot);
  EXPECT_LT(tau.norm(), 1e-9);
  // And at rest without that acceleration, gravity does need forces (the test can fail).
  EXPECT_GT(inverseDynamics(model, ws, s, VecV::Zero()).norm(), 100.0);
}

// The wheel kinematic map G (used by the implicit coupling) equals the time derivative of
// the wheel-centre position under the integrator's own position update.
TEST(Kinematics, WheelVelocitiesMatchFiniteDifferenceOfPositions) {
  const PlantModel model{PlantParams{}};
  PlantWorkspace ws;
  PlantState s = randomState(model, 5);
  PerWheel<WheelState> k0;
  PerWheel<WheelState> k1;
  computeWheelKinematics(model, ws, s, k0);
  const double h = 1e-7;
  PlantState s1 = s;
  const Eigen::Quaterniond q(s.q(3), s.q(4), s.q(5), s.q(6));
  const Mat3 R = q.toRotationMatrix();
  s1.q.head<3>() += h * R * s.u.segment<3>(3);
  const Eigen::Quaterniond dq(Eigen::AngleAxisd(h * s.u.head<3>().norm(), s.u.head<3>().normalized()));
  const Eigen::Quaterniond qn = (q * dq).normalized();
  s1.q(3) = qn.w();
  s1.q(4) = qn.x();
  s1.q(5) = qn.y();
  s1.q(6) = qn.z();
  s1.q.tail<9>() += h * s.u.tail<9>();
  // v_lat is the lateral velocity of the material point at the contact patch (where the
  // lateral force acts): follow that point of the wheel body from s to s1.
  std::array<Vec3, kWheelCount> patch1{};
  std::array<Vec3, kWheelCount> patch0{};
  updateKinematics(model, ws, s);
  std::array<Mat3, kWheelCount> R0{};
  std::array<Vec3, kWheelCount> c0{};
  for (int w = 0; w < kWheelCount; ++w) {
    R0[w] = ws.R_G[4 + w];
    c0[w] = ws.p_G_m[4 + w];
    patch0[w] = Vec3(c0[w].x(), c0[w].y(), 0.0);
  }
  updateKinematics(model, ws, s1);
  for (int w = 0; w < kWheelCount; ++w) {
    patch1[w] = ws.p_G_m[4 + w] + ws.R_G[4 + w] * R0[w].transpose() * (patch0[w] - c0[w]);
  }
  computeWheelKinematics(model, ws, s1, k1);
  for (int w = 0; w < kWheelCount; ++w) {
    const double vx = (k1[w].position_x_m - k0[w].position_x_m) / h;
    const double vy = (k1[w].position_y_m - k0[w].position_y_m) / h;
    const double c = std::cos(k0[w].heading_rad);
    const double sn = std::sin(k0[w].heading_rad);
    EXPECT_NEAR(vx * c + vy * sn, k0[w].v_lon_m_s, 1e-5) << "wheel " << w;
    const Vec3 vp = (patch1[w] - patch0[w]) / h;
    EXPECT_NEAR(-vp.x() * sn + vp.y() * c, k0[w].v_lat_m_s, 1e-5) << "wheel " << w;
    EXPECT_NEAR((k1[w].sinkage_m - k0[w].sinkage_m) / h, k0[w].sinkage_rate_m_s, 1e-5) << "wheel " << w;
  }
}

TEST(Model, WeightAndCentreOfMassAsSpecified) {
  const PlantModel model{PlantParams{}};
  PlantWorkspace ws;
  const PlantState s = initialState(model);
  EXPECT_NEAR(totalMass(model) * 9.81, 1424.7, 1e-9);
  const Vec3 com = centerOfMass(model, ws, s);
  EXPECT_NEAR(com.x(), model.params.rover.com_x_m, 1e-12);
  EXPECT_NEAR(com.y(), 0.0, 1e-12);
  EXPECT_NEAR(com.z(), model.params.rover.com_height_m, 1e-12);
  EXPECT_GT(model.inertia[0].mass_kg, 50.0);
  // Wheel inertia is that of a solid cylinder about its axle.
  EXPECT_NEAR(model.inertia[4].inertia_com_kg_m2(1, 1), 0.5 * 2.55 * 0.175 * 0.175, 1e-12);
}

TEST(Model, FrontMountMovesNoMassAndKeepsTheCentreOfMass) {
  for (MassConfig config : {MassConfig::kFront, MassConfig::kMiddle, MassConfig::kRear}) {
    PlantParams body_params;
    body_params.rover.mass_config = config;
    body_params.rover.front_attachment_mount = FrontMount::kBody;
    PlantParams bogie_params = body_params;
    bogie_params.rover.front_attachment_mount = FrontMount::kSideBogies;
    const PlantModel on_body{body_params};
    const PlantModel on_bogies{bogie_params};
    PlantWorkspace ws;
    EXPECT_NEAR(totalMass(on_bogies), totalMass(on_body), 1e-12);
    // At rest the attachment is the same point whichever part carries it.
    const Vec3 c_body = centerOfMass(on_body, ws, initialState(on_body));
    const Vec3 c_bogies = centerOfMass(on_bogies, ws, initialState(on_bogies));
    EXPECT_LT((c_bogies - c_body).norm(), 1e-12);
    // Each side bogie carries half of the front attachment's masses.
    const double front = config == MassConfig::kFront ? 2.0 : config == MassConfig::kMiddle ? 1.0 : 0.0;
    for (int side : {1, 2}) {
      EXPECT_NEAR(on_bogies.inertia[side].mass_kg - on_body.inertia[side].mass_kg,
                  0.5 * front * body_params.rover.movable_mass_kg, 1e-12);
    }
    EXPECT_NEAR(on_bogies.inertia[0].mass_kg, on_body.inertia[0].mass_kg, 1e-12);
  }
}

TEST(Model, InitialStateHasWheelsAtGivenSinkage) {
  PlantParams params;
  params.initial_sinkage_m = 0.01;
  params.initial_x_m = 2.0;
  const PlantModel model{params};
  PlantWorkspace ws;
  PerWheel<WheelState> k;
  computeWheelKinematics(model, ws, initialState(model), k);
  const RoverParams& r = params.rover;
  const std::array<double, 6> expected_x = {r.front_wheel_x_m,  r.front_wheel_x_m, r.middle_wheel_x_m,
                                            r.middle_wheel_x_m, r.rear_wheel_x_m,  r.rear_wheel_x_m};
  for (int w = 0; w < kWheelCount; ++w) {
    EXPECT_NEAR(k[w].sinkage_m, 0.01, 1e-12);
    EXPECT_NEAR(k[w].position_x_m, 2.0 + expected_x[w], 1e-12);
    EXPECT_NEAR(k[w].position_y_m, (w % 2 == 0 ? 1.0 : -1.0) * 0.425, 1e-12) << "FL ML RL are port (y > 0)";
    EXPECT_NEAR(k[w].heading_rad, 0.0, 1e-12);
  }
}

TEST(Params, InvalidValuesThrowNamingTheField) {
  PlantParams p;
  p.rover.wheel_radius_m = -0.1;
  try {
    p.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rover.wheel_radius_m"), std::string::npos) << e.what();
  }
  PlantParams q;
  q.slope_rad = 2.0;
  EXPECT_THROW(PlantModel{q}, std::invalid_argument);
  PlantParams m;
  m.rover.base_mass_kg = 30.0;  // less than wheels and bogies
  EXPECT_THROW(m.validate(), std::invalid_argument);
  PlantParams o;
  o.rover.side_pivot_x_m = o.rover.front_wheel_x_m + 0.05;  // beyond the front wheel
  EXPECT_THROW(o.validate(), std::invalid_argument);
  EXPECT_NO_THROW(PlantParams{}.validate());
}

}  // namespace
}  // namespace rovercosim::plant
