// RCP rover plant: model construction, kinematics, CRBA, RNEA, the linearly-implicit step,
// wheel kinematics, sensors and hand statics. See docs/plant.md for the formulation.
#include "rovercosim/plant/plant.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rovercosim::plant {

using spatial::Mat3;
using spatial::Mat6;
using spatial::Vec3;
using spatial::Vec6;

namespace {

constexpr int kBody = 0;
constexpr int kFirstWheelBody = 4;

// Velocity index of the joint of body i >= 1 (bogies 6..8, wheels 9..14).
constexpr int vIndex(int body) { return 5 + body; }
// Position index of the joint of body i >= 1 (bogies 7..9, wheels 10..15).
constexpr int qIndex(int body) { return 6 + body; }

bool finite(double x) { return std::isfinite(x); }

// Layout point (x, y, height above ground at rest) in main-body coordinates.
Vec3 layoutToBody(const RoverParams& r, double x_m, double y_m, double height_m) {
  return Vec3(x_m, y_m, height_m - r.body_origin_height_m);
}

/// `b` with a point mass m at p (same frame) added: combined CoM, parallel-axis inertia.
BodyInertia withPointMass(const BodyInertia& b, double m, const Vec3& p) {
  const double total = b.mass_kg + m;
  const Vec3 com = (b.mass_kg * b.com_m + m * p) / total;
  const auto shift = [](double mass, const Vec3& d) {
    return Mat3(mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  };
  return {total, com, b.inertia_com_kg_m2 + shift(b.mass_kg, b.com_m - com) + shift(m, p - com)};
}

// Inverse dynamics over the kinematics already in ws: returns M udot + C + g.
VecV rnea(const PlantModel& model, PlantWorkspace& ws, const VecV& u, const VecV& udot) {
  ws.v[kBody] = u.head<6>();
  Vec6 a_ground;
  // Gravity enters as a fictitious upward acceleration of the ground (Featherstone).
  a_ground << 0.0, 0.0, 0.0, -model.gravity_G_m_s2;
  ws.a[kBody] = ws.X_up[kBody].applyMotion(a_ground) + udot.head<6>();
  ws.f[kBody] = ws.I[kBody] * ws.a[kBody] + spatial::crossForce(ws.v[kBody], ws.I[kBody] * ws.v[kBody]);
  for (int i = 1; i < kNumBodies; ++i) {
    const int p = model.parent[i];
    const int axis = model.joint_axis[i];
    Vec6 vJ = Vec6::Zero();
    vJ(axis) = u(vIndex(i));
    ws.v[i] = ws.X_up[i].applyMotion(ws.v[p]) + vJ;
    ws.a[i] = ws.X_up[i].applyMotion(ws.a[p]) + spatial::crossMotion(ws.v[i], vJ);
    ws.a[i](axis) += udot(vIndex(i));
    ws.f[i] = ws.I[i] * ws.a[i] + spatial::crossForce(ws.v[i], ws.I[i] * ws.v[i]);
  }
  VecV tau;
  for (int i = kNumBodies - 1; i >= 1; --i) {
    tau(vIndex(i)) = ws.f[i](model.joint_axis[i]);
    ws.f[model.parent[i]] += ws.X_up[i].applyTransposeForce(ws.f[i]);
  }
  tau.head<6>() = ws.f[kBody];
  return tau;
}

// CRBA over the kinematics already in ws, into ws.M.
void crba(const PlantModel& model, PlantWorkspace& ws) {
  for (int i = 0; i < kNumBodies; ++i) ws.Icr[i] = ws.Ir[i];
  for (int i = kNumBodies - 1; i >= 1; --i) ws.Icr[model.parent[i]] += ws.Icr[i].toParent(ws.X_up[i]);
  for (int i = 0; i < kNumBodies; ++i) ws.Ic[i] = ws.Icr[i].matrix();
  ws.M.setZero();
  ws.M.topLeftCorner<6, 6>() = ws.Ic[kBody];
  for (int i = 1; i < kNumBodies; ++i) {
    const int vi = vIndex(i);
    Vec6 F = ws.Ic[i].col(model.joint_axis[i]);
    ws.M(vi, vi) = F(model.joint_axis[i]);
    int j = i;
    while (true) {
      F = ws.X_up[j].applyTransposeForce(F);
      j = model.parent[j];
      if (j == kBody) {
        ws.M.block<6, 1>(0, vi) = F;
        ws.M.block<1, 6>(vi, 0) = F.transpose();
        break;
      }
      ws.M(vIndex(j), vi) = F(model.joint_axis[j]);
      ws.M(vi, vIndex(j)) = F(model.joint_axis[j]);
    }
  }
}

// Contact frame of wheel w from the kinematics in ws.
ContactFrame contactFrame(const PlantWorkspace& ws, int wheel) {
  const int b = kFirstWheelBody + wheel;
  ContactFrame cf;
  cf.centre_m = ws.p_G_m[b];
  cf.axle = ws.R_G[b].col(1);
  cf.n = Vec3::UnitZ();
  Vec3 lon = cf.axle.cross(cf.n);
  const double len = lon.norm();
  // An axle along the normal (wheel lying flat) has no rolling direction: keep body x.
  cf.e_lon = len > 1e-9 ? Vec3(lon / len) : Vec3(ws.R_G[kBody].col(0));
  cf.e_lat = cf.n.cross(cf.e_lon);
  return cf;
}

// Fills ws.contact_frames[w], ws.G[w] (w = G u) and ws.B[w] (tau = B F) for one wheel.
void wheelMap(const PlantModel& model, PlantWorkspace& ws, int wheel) {
  const ContactFrame& cf = ws.contact_frames[wheel] = contactFrame(ws, wheel);
  pointJacobian(model, ws, kFirstWheelBody + wheel, cf.centre_m, ws.J);
  const auto Jc = ws.J.topRows<3>();
  const auto Jw = ws.J.bottomRows<3>();
  auto& G = ws.G[wheel];
  // The lateral force acts at the contact patch, centre - (r - sinkage) n = centre - height n,
  // so the lateral slip velocity is measured there too: then the lateral force's generalised
  // map is the transpose of its velocity map (B = G^T for every row). Measured at the centre
  // but applied at the patch, a lateral force that opposes the centre velocity does positive
  // work on a roll about any axis between the ground and the wheel centres, which destabilised
  // the side-to-side motion on the slopes (symmetric runs broke symmetry).
  const Vec3 d = -cf.centre_m.dot(cf.n) * cf.n;
  G.row(0) = cf.e_lon.transpose() * Jc;
  // e_lat^T (Jc - [d]x Jw), with e^T [d]x = (e x d)^T: two 3x15 row products, no 3x3x15 one
  // (Eigen sends a product that size to its general matrix-matrix kernel).
  G.row(1) = cf.e_lat.transpose() * Jc - cf.e_lat.cross(d).transpose() * Jw;
  G.row(2) = cf.axle.transpose() * Jw;
  G.row(3) = -cf.n.transpose() * Jc;
  auto& B = ws.B[wheel];
  B.col(0) = G.row(0).transpose();
  B.col(1) = G.row(1).transpose();
  B.col(2) = -G.row(3).transpose();
  B.col(3) = -G.row(2).transpose();
}

// Fills the maps of every wheel for the kinematics in ws (once per configuration).
void wheelMaps(const PlantModel& model, PlantWorkspace& ws) {
  if (ws.kinematics_key.wheel_maps) return;
  for (int w = 0; w < kWheelCount; ++w) wheelMap(model, ws, w);
  ws.kinematics_key.wheel_maps = true;
}

bool stateFinite(const PlantState& s) {
  if (!s.q.allFinite() || !s.u.allFinite() || !finite(s.payload_position_m)) return false;
  for (double t : s.bogie_torque_Nm) {
    if (!finite(t)) return false;
  }
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
PlantModel::PlantModel(const PlantParams& p) : params(p) {
  params.validate();
  const RoverParams& r = params.rover;
  parent = {-1, 0, 0, 0, 2, 1, 2, 1, 3, 3};
  // Side bogies pitch about y, the rear bogie rolls about x, wheels spin about y.
  joint_axis = {-1, 1, 1, 0, 1, 1, 1, 1, 1, 1};
  wheel_bogie = {2, 1, 2, 1, 3, 3};
  const double ys = r.side_pivot_y_m;
  const double yt = r.track_half_width_m;
  joint_offset_m[0] = Vec3::Zero();
  joint_offset_m[1] = layoutToBody(r, r.side_pivot_x_m, -ys, r.side_pivot_height_m);
  joint_offset_m[2] = layoutToBody(r, r.side_pivot_x_m, +ys, r.side_pivot_height_m);
  joint_offset_m[3] = layoutToBody(r, r.rear_wheel_x_m, 0.0, r.rear_pivot_height_m);
  const double dz_side = r.wheel_radius_m - r.side_pivot_height_m;
  const double dz_rear = r.wheel_radius_m - r.rear_pivot_height_m;
  joint_offset_m[4] = Vec3(r.front_wheel_x_m - r.side_pivot_x_m, yt - ys, dz_side);    // FL on port
  joint_offset_m[5] = Vec3(r.front_wheel_x_m - r.side_pivot_x_m, -yt + ys, dz_side);   // FR on starboard
  joint_offset_m[6] = Vec3(r.middle_wheel_x_m - r.side_pivot_x_m, yt - ys, dz_side);   // ML on port
  joint_offset_m[7] = Vec3(r.middle_wheel_x_m - r.side_pivot_x_m, -yt + ys, dz_side);  // MR on starboard
  joint_offset_m[8] = Vec3(0.0, yt, dz_rear);                                          // RL on rear
  joint_offset_m[9] = Vec3(0.0, -yt, dz_rear);                                         // RR on rear

  // Bogies and wheels.
  const Vec3 side_com(r.side_bogie_com_x_m - r.side_pivot_x_m, 0.0, r.side_bogie_com_height_m - r.side_pivot_height_m);
  const Mat3 side_I = spatial::boxInertia(r.side_bogie_mass_kg, r.side_bogie_box_length_m, r.side_bogie_box_width_m,
                                          r.side_bogie_box_height_m);
  inertia[1] = {r.side_bogie_mass_kg, side_com, side_I};
  inertia[2] = {r.side_bogie_mass_kg, side_com, side_I};
  inertia[3] = {r.rear_bogie_mass_kg, Vec3(0.0, 0.0, r.rear_bogie_com_height_m - r.rear_pivot_height_m),
                spatial::boxInertia(r.rear_bogie_mass_kg, r.rear_bogie_box_length_m, r.rear_bogie_box_width_m,
                                    r.rear_bogie_box_height_m)};
  for (int w = 0; w < kWheelCount; ++w) {
    inertia[kFirstWheelBody + w] = {r.wheel_mass_kg, Vec3::Zero(),
                                    spatial::cylinderInertiaY(r.wheel_mass_kg, r.wheel_radius_m, r.wheel_width_m)};
  }

  // Main body: gets the remaining mass, CoM placed so the whole rover (Middle config, at rest)
  // has its CoM at (com_x_m, 0, com_height_m).
  front_attachment_B_m = layoutToBody(r, r.front_attachment_x_m, 0.0, r.front_attachment_height_m);
  rear_attachment_B_m = layoutToBody(r, r.rear_wheel_x_m, 0.0, r.rear_pivot_height_m);
  winch_attachment_B_m =
      layoutToBody(r, params.winch.attachment_x_m, 0.0, params.winch.attachment_height_m);
  double others_mass = 0.0;
  Vec3 others_moment = Vec3::Zero();  // sum m * position, body frame at rest
  for (int i = 1; i < kNumBodies; ++i) {
    // At rest all joint angles are zero: body-frame position = offsets along the chain.
    Vec3 origin = joint_offset_m[i];
    if (parent[i] != kBody) origin += joint_offset_m[parent[i]];
    others_mass += inertia[i].mass_kg;
    others_moment += inertia[i].mass_kg * (origin + inertia[i].com_m);
  }
  // The target CoM is the whole rover's with the reference movable masses in Middle config;
  // the body is the same whatever masses the scenario carries (they add weight).
  const double body_mass = r.base_mass_kg - others_mass;
  const double reference_total = r.base_mass_kg + 2.0 * kReferenceMovableMassKg;
  others_moment += kReferenceMovableMassKg * (front_attachment_B_m + rear_attachment_B_m);
  const Vec3 target = layoutToBody(r, r.com_x_m, 0.0, r.com_height_m);
  const Vec3 body_com = (reference_total * target - others_moment) / body_mass;
  inertia[kBody] = {body_mass, body_com,
                    spatial::boxInertia(body_mass, r.body_box_length_m, r.body_box_width_m, r.body_box_height_m)};
  // A front attachment on the side bogies: its masses of this configuration (the body CoM above
  // was solved with the Middle configuration's, at the same rest positions) become part of the
  // two bogies, half each, at the attachment's x and height in the bogie's own plane.
  const double front_mass = r.mass_config == MassConfig::kFront    ? 2.0 * r.movable_mass_kg
                            : r.mass_config == MassConfig::kMiddle ? r.movable_mass_kg
                                                                   : 0.0;
  if (r.front_attachment_mount == FrontMount::kSideBogies && front_mass > 0.0) {
    const Vec3 at(r.front_attachment_x_m - r.side_pivot_x_m, 0.0, r.front_attachment_height_m - r.side_pivot_height_m);
    for (int side : {1, 2}) inertia[side] = withPointMass(inertia[side], 0.5 * front_mass, at);
  }
  for (int i = 0; i < kNumBodies; ++i) {
    spatial_inertia[i] = spatial::spatialInertia(inertia[i].mass_kg, inertia[i].com_m, inertia[i].inertia_com_kg_m2);
    rigid_inertia[i] =
        spatial::RigidInertia::fromCom(inertia[i].mass_kg, inertia[i].com_m, inertia[i].inertia_com_kg_m2);
  }
  const double g = params.gravity_m_s2;
  gravity_G_m_s2 = Vec3(-g * std::sin(params.slope_rad), 0.0, -g * std::cos(params.slope_rad));
}

// ---------------------------------------------------------------------------------------------
std::string StepStatus::describe() const {
  std::ostringstream msg;
  switch (error) {
    case StepError::kNone: return "ok";
    case StepError::kNonFiniteContact: msg << "non-finite contact input for wheel " << index << ": " << field; break;
    case StepError::kNonFiniteCommand: msg << "non-finite command " << field << "[" << index << "]"; break;
    case StepError::kBadTimeStep: msg << "time step " << field << " not finite or outside (0, 0.1] s"; break;
    case StepError::kSingularSystem: msg << "step matrix singular or solution non-finite"; break;
    case StepError::kNonFiniteState: msg << "non-finite state: " << field; break;
  }
  return msg.str();
}

std::array<std::pair<Vec3, double>, 2> movableMasses(const PlantModel& model, double payload_position_m) {
  const RoverParams& r = model.params.rover;
  const double m = r.movable_mass_kg;
  // On the side bogies a front mass is part of their inertia (PlantModel); listed here with no
  // mass so that the positions (payload_position_m) stay those of the attachments.
  const double mf = r.front_attachment_mount == FrontMount::kSideBogies ? 0.0 : m;
  switch (r.mass_config) {
    case MassConfig::kFront: return {{{model.front_attachment_B_m, mf}, {model.front_attachment_B_m, mf}}};
    case MassConfig::kMiddle: return {{{model.front_attachment_B_m, mf}, {model.rear_attachment_B_m, m}}};
    case MassConfig::kRear: return {{{model.rear_attachment_B_m, m}, {model.rear_attachment_B_m, m}}};
    case MassConfig::kSlidingPayload: break;
  }
  return {{{layoutToBody(r, payload_position_m, 0.0, r.payload_height_m), 2.0 * m}, {Vec3::Zero(), 0.0}}};
}

void updateKinematics(const PlantModel& model, PlantWorkspace& ws, const PlantState& state) {
  auto& key = ws.kinematics_key;
  // Bitwise the same configuration (a NaN never equals itself: no false hit on a bad state).
  if (key.model == &model && key.payload_position_m == state.payload_position_m && key.q == state.q) return;
  key.model = &model;
  key.q = state.q;
  key.payload_position_m = state.payload_position_m;
  key.wheel_maps = false;
  const Eigen::Quaterniond quat(state.q(3), state.q(4), state.q(5), state.q(6));
  const Mat3 R0 = quat.normalized().toRotationMatrix();
  ws.R_G[kBody] = R0;
  ws.p_G_m[kBody] = state.q.head<3>();
  ws.X_up[kBody] = spatial::Transform{R0.transpose(), state.q.head<3>()};
  ws.Ir[kBody] = model.rigid_inertia[kBody];
  for (const auto& [pos, mass] : movableMasses(model, state.payload_position_m)) {
    // Point masses: rigidly part of the body's composite inertia (their sliding motion's own
    // inertial effect is neglected, see docs/plant.md).
    if (mass > 0.0) ws.Ir[kBody] += spatial::RigidInertia::fromCom(mass, pos, Mat3::Zero());
  }
  ws.I[kBody] = ws.Ir[kBody].matrix();
  for (int i = 1; i < kNumBodies; ++i) {
    const int p = model.parent[i];
    const Mat3 Rj = spatial::axisRotation(model.joint_axis[i], state.q(qIndex(i)));
    ws.X_up[i] = spatial::Transform{Rj.transpose(), model.joint_offset_m[i]};
    ws.R_G[i] = ws.R_G[p] * Rj;
    ws.p_G_m[i] = ws.p_G_m[p] + ws.R_G[p] * model.joint_offset_m[i];
    ws.I[i] = model.spatial_inertia[i];
    ws.Ir[i] = model.rigid_inertia[i];
  }
}

void computeMassMatrix(const PlantModel& model, PlantWorkspace& ws, const PlantState& state) {
  updateKinematics(model, ws, state);
  crba(model, ws);
}

VecV inverseDynamics(const PlantModel& model, PlantWorkspace& ws, const PlantState& state, const VecV& udot) {
  updateKinematics(model, ws, state);
  return rnea(model, ws, state.u, udot);
}

void pointJacobian(const PlantModel& model, const PlantWorkspace& ws, int body, const Vec3& point_G_m,
                   PointJacobian& J) {
  J.setZero();
  for (int j = body; j != kBody; j = model.parent[j]) {
    // The joint axis is invariant under its own rotation: same in parent and child frames.
    const Vec3 axis = ws.R_G[j].col(model.joint_axis[j]);
    J.block<3, 1>(0, vIndex(j)) = axis.cross(point_G_m - ws.p_G_m[j]);
    J.block<3, 1>(3, vIndex(j)) = axis;
  }
  const Mat3& R0 = ws.R_G[kBody];
  J.block<3, 3>(0, 0) = -spatial::skew(point_G_m - ws.p_G_m[kBody]) * R0;
  J.block<3, 3>(3, 0) = R0;
  J.block<3, 3>(0, 3) = R0;
}

double totalMass(const PlantModel& model) {
  double m = 0.0;
  for (const auto& b : model.inertia) m += b.mass_kg;
  for (const auto& [pos, mass] : movableMasses(model, model.params.rover.payload_initial_x_m)) m += mass;
  return m;
}

Vec3 centerOfMass(const PlantModel& model, PlantWorkspace& ws, const PlantState& state) {
  updateKinematics(model, ws, state);
  Vec3 moment = Vec3::Zero();
  double mass = 0.0;
  for (int i = 0; i < kNumBodies; ++i) {
    moment += model.inertia[i].mass_kg * (ws.p_G_m[i] + ws.R_G[i] * model.inertia[i].com_m);
    mass += model.inertia[i].mass_kg;
  }
  for (const auto& [pos, m] : movableMasses(model, state.payload_position_m)) {
    moment += m * (ws.p_G_m[kBody] + ws.R_G[kBody] * pos);
    mass += m;
  }
  return moment / mass;
}

double kineticEnergy(const PlantModel& model, PlantWorkspace& ws, const PlantState& state) {
  computeMassMatrix(model, ws, state);
  return 0.5 * state.u.dot(ws.M * state.u);
}

double potentialEnergy(const PlantModel& model, PlantWorkspace& ws, const PlantState& state) {
  return -totalMass(model) * model.gravity_G_m_s2.dot(centerOfMass(model, ws, state));
}

std::array<double, kWheelCount> staticNormalForces(const PlantModel& model, double bogie_torque_Nm,
                                                  std::optional<double> payload_position_m) {
  const RoverParams& r = model.params.rover;
  const double g = model.params.gravity_m_s2;
  const double xf = r.front_wheel_x_m, xm = r.middle_wheel_x_m, xp = r.side_pivot_x_m, xr = r.rear_wheel_x_m;
  const double mw = r.wheel_mass_kg;
  // A side bogie as modelled (its own mass plus any front-attachment mass it carries), with its
  // CoM's x ahead of its pivot.
  const double msb = model.inertia[1].mass_kg;
  const double dx_sb = model.inertia[1].com_m.x();
  // Rigid-in-pitch remainder: body + movable masses + rear bogie + rear wheels.
  const double mb = model.inertia[kBody].mass_kg;
  double rest_mass = mb + r.rear_bogie_mass_kg + 2.0 * mw;
  double rest_moment = mb * (model.inertia[kBody].com_m.x() - xr);  // about the rear wheels, per g
  for (const auto& [pos, m] : movableMasses(model, payload_position_m.value_or(r.payload_initial_x_m))) {
    rest_mass += m;
    rest_moment += m * (pos.x() - xr);
  }
  const double T = bogie_torque_Nm;
  // Rest: 2 P (xp - xr) = W_rest (x_rest - xr) - 2 T (the reaction of the nose-down torque).
  const double P = (g * rest_moment - 2.0 * T) / (2.0 * (xp - xr));
  const double rear_each = 0.5 * (g * rest_mass - 2.0 * P);
  // Side bogie about its pivot: N_f (xf - xp) + N_m (xm - xp) = T + weights' moments.
  const double S = P + g * (msb + 2.0 * mw);
  const double A = T + g * (mw * ((xf - xp) + (xm - xp)) + msb * dx_sb);
  const double Nf = (A + S * (xp - xm)) / (xf - xm);
  const double Nm = S - Nf;
  return {Nf, Nf, Nm, Nm, rear_each, rear_each};
}

// ---------------------------------------------------------------------------------------------
PlantState initialState(const PlantModel& model) {
  const PlantParams& p = model.params;
  PlantState s;
  s.q.setZero();
  s.q(0) = p.initial_x_m;
  s.q(1) = p.initial_y_m;
  // Wheels sit at layout height r with zero angles: lower by the sinkage.
  s.q(2) = p.rover.body_origin_height_m - p.initial_sinkage_m;
  s.q(3) = std::cos(0.5 * p.initial_yaw_rad);
  s.q(6) = std::sin(0.5 * p.initial_yaw_rad);
  s.u.setZero();
  s.payload_position_m = p.rover.payload_initial_x_m;
  s.rng.seed(p.noise.seed);
  s.time_s = 0.0;
  return s;
}

void computeWheelKinematics(const PlantModel& model, PlantWorkspace& ws, const PlantState& state,
                            PerWheel<WheelState>& out) {
  updateKinematics(model, ws, state);
  wheelMaps(model, ws);
  const double r = model.params.rover.wheel_radius_m;
  for (int w = 0; w < kWheelCount; ++w) {
    const ContactFrame& cf = ws.contact_frames[w];
    const Eigen::Vector4d kin = ws.G[w] * state.u;
    out[w].position_x_m = cf.centre_m.x();
    out[w].position_y_m = cf.centre_m.y();
    out[w].heading_rad = std::atan2(cf.e_lon.y(), cf.e_lon.x());
    out[w].v_lon_m_s = kin(0);
    out[w].v_lat_m_s = kin(1);
    out[w].omega_rad_s = kin(2);
    out[w].sinkage_m = r - cf.centre_m.dot(cf.n);
    out[w].sinkage_rate_m_s = kin(3);
  }
}

void computeSensors(const PlantModel& model, PlantWorkspace& ws, PlantState& state, SensorOutput& out) {
  updateKinematics(model, ws, state);
  const Mat3& R0 = ws.R_G[kBody];
  for (int w = 0; w < kWheelCount; ++w) {
    out.leg_normal_N[w] = state.last_contact[w].force_normal_N;
    out.leg_tangential_N[w] = state.last_contact[w].force_lon_N;
    out.leg_lateral_N[w] = state.last_contact[w].force_lat_N;
    out.wheel_speed_rad_s[w] = state.u(kWheelV + w);
  }
  for (int b = 0; b < kBogieCount; ++b) {
    out.bogie_angle_rad[b] = state.q(kBogieQ + b);
    out.bogie_torque_Nm[b] = state.bogie_torque_Nm[b];
  }
  const Vec3 v_G = R0 * state.u.segment<3>(3);
  const Vec3 w_G = R0 * state.u.head<3>();
  for (int k = 0; k < 3; ++k) {
    out.body_position_m[k] = state.q(k);
    out.body_velocity_m_s[k] = v_G(k);
    out.body_angular_velocity_rad_s[k] = w_G(k);
  }
  for (int k = 0; k < 4; ++k) out.body_orientation_wxyz[k] = state.q(3 + k);
  out.winch_tension_N = state.winch_tension_N;
  if (model.params.rover.mass_config == MassConfig::kSlidingPayload) {
    out.payload_position_m = state.payload_position_m;
  } else {
    const auto masses = movableMasses(model, state.payload_position_m);
    out.payload_position_m = 0.5 * (masses[0].first.x() + masses[1].first.x());
  }
  const SensorNoiseParams& n = model.params.noise;
  if (n.enabled) {
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int w = 0; w < kWheelCount; ++w) {
      out.leg_normal_N[w] += n.force_bias_N + n.force_std_N * normal(state.rng);
      out.leg_tangential_N[w] += n.force_bias_N + n.force_std_N * normal(state.rng);
      out.leg_lateral_N[w] += n.force_bias_N + n.force_std_N * normal(state.rng);
      out.wheel_speed_rad_s[w] += n.wheel_speed_std_rad_s * normal(state.rng);
    }
    for (int b = 0; b < kBogieCount; ++b) {
      out.bogie_angle_rad[b] += n.angle_bias_rad + n.angle_std_rad * normal(state.rng);
    }
    out.winch_tension_N += n.tension_std_N * normal(state.rng);
  }
}

// ---- step(), in stages (as MuJoCo splits mj_step into mj_fwdPosition/Velocity/Actuation/...):
// validate, assemble, contact Jacobian, solve (servo active set and winch), integrate,
// actuators, commit. Each stage reads the state and writes the workspace or its outputs; only
// commitStep writes the state.
namespace {

/// Every input checked before anything is touched: a rejected step leaves the state unchanged.
StepStatus validateStepInputs(const PlantState& state, const std::array<WheelContact, kWheelCount>& contact,
                              const PlantCommands& commands, double dt_s) {
  if (!finite(dt_s) || dt_s <= 0.0 || dt_s > 0.1) return {StepError::kBadTimeStep, -1, "dt_s"};
  for (int w = 0; w < kWheelCount; ++w) {
    const WheelContact& c = contact[w];
    if (!finite(c.force_lon_N)) return {StepError::kNonFiniteContact, w, "force_lon_N"};
    if (!finite(c.force_lat_N)) return {StepError::kNonFiniteContact, w, "force_lat_N"};
    if (!finite(c.force_normal_N)) return {StepError::kNonFiniteContact, w, "force_normal_N"};
    if (!finite(c.resisting_torque_Nm)) return {StepError::kNonFiniteContact, w, "resisting_torque_Nm"};
    for (double j : c.jacobian) {
      if (!finite(j)) return {StepError::kNonFiniteContact, w, "jacobian"};
    }
    if (!finite(commands.wheel_speed_rad_s[w])) return {StepError::kNonFiniteCommand, w, "wheel_speed_rad_s"};
  }
  for (int b = 0; b < kBogieCount; ++b) {
    if (!finite(commands.bogie_torque_Nm[b])) return {StepError::kNonFiniteCommand, b, "bogie_torque_Nm"};
  }
  if (!finite(commands.payload_position_m)) return {StepError::kNonFiniteCommand, 0, "payload_position_m"};
  if (!stateFinite(state)) return {StepError::kNonFiniteState, -1, "state before step"};
  return {};
}

/// Mass matrix, ws.A = M, and ws.tau: every generalised force but the wheel servos (bias,
/// bogie actuators, contact wrenches at u_k).
void assembleDynamics(const PlantModel& model, PlantWorkspace& ws, const PlantState& state,
                      const std::array<WheelContact, kWheelCount>& contact) {
  computeMassMatrix(model, ws, state);
  const VecV zero = VecV::Zero();
  ws.tau = -rnea(model, ws, state.u, zero);
  ws.A = ws.M;
  for (int b = 0; b < kBogieCount; ++b) ws.tau(kBogieV + b) += state.bogie_torque_Nm[b];
  wheelMaps(model, ws);
  for (int w = 0; w < kWheelCount; ++w) {
    const WheelContact& c = contact[w];
    const Eigen::Vector4d F(c.force_lon_N, c.force_lat_N, c.force_normal_N, c.resisting_torque_Nm);
    ws.tau += ws.B[w] * F;
  }
}

/// Contact linearly implicit: F(u_{k+1}) ~ F_k + J G du  =>  A -= dt B J G.
void addContactJacobian(const PlantModel& model, PlantWorkspace& ws,
                        const std::array<WheelContact, kWheelCount>& contact, double dt_s) {
  for (int w = 0; w < kWheelCount; ++w) {
    const Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> Jm(contact[w].jacobian.data());
    if (Jm.isZero(0.0)) continue;
    // G and B are non-zero only on the base, bogie and wheel columns: work on those 8.
    const std::array<int, 8> idx = {0, 1, 2, 3, 4, 5, vIndex(model.wheel_bogie[w]), kWheelV + w};
    Eigen::Matrix<double, 4, 8> G8;
    Eigen::Matrix<double, 8, 4> B8;
    for (int k = 0; k < 8; ++k) {
      G8.col(k) = ws.G[w].col(idx[k]);
      B8.row(k) = ws.B[w].row(idx[k]);
    }
    // Coefficient-wise products: at these sizes Eigen's general matrix-matrix kernel costs more.
    const Eigen::Matrix<double, 8, 4> BJ = B8.lazyProduct(Jm);
    const Eigen::Matrix<double, 8, 8> K = dt_s * BJ.lazyProduct(G8);
    for (int j = 0; j < 8; ++j) {
      for (int i = 0; i < 8; ++i) ws.A(idx[i], idx[j]) -= K(i, j);
    }
  }
}

/// What the solve stage found: the velocity change and the forces it implies.
struct StepSolution {
  VecV du = VecV::Zero();
  double tension_N = 0.0;                  ///< winch rope tension over the step
  std::array<int, kWheelCount> sat{};      ///< servo saturation: -1, 0, +1
  bool implicit_contact = true;            ///< the contact Jacobian was used
};

/// Winch: unilateral velocity constraint c^T u_{k+1} = v_t with impulse -c Lambda, Lambda >= 0,
/// applied to `sol` (inside the active-set loop: the rope changes the wheel speeds the servos
/// see). False when the constrained system is singular.
bool applyWinch(const PlantModel& model, PlantWorkspace& ws, const PlantState& state, double dt_s, StepSolution& sol) {
  sol.tension_N = 0.0;
  if (!model.params.winch.enabled) return true;
  const Vec3 attach = ws.p_G_m[kBody] + ws.R_G[kBody] * model.winch_attachment_B_m;
  pointJacobian(model, ws, kBody, attach, ws.J);
  const VecV crow = ws.J.row(0).transpose();
  const VecV y = ws.lu.solve(crow);
  const double schur = crow.dot(y);
  if (!(schur > 0.0) || !y.allFinite()) return false;
  const double impulse = (crow.dot(state.u + sol.du) - model.params.winch.speed_m_s) / schur;
  if (impulse > 0.0) {  // otherwise the rope is slack
    sol.du -= y * impulse;
    sol.tension_N = impulse / dt_s;
  }
  return true;
}

/// Wheel servos, solved with the step as an active set over the six wheels:
/// tau_w = clamp(K_v (w_cmd - w_{k+1}) + I_w, +/- tau_max). A servo inside its limit is a stiff
/// implicit damper (A += dt K_v, as MuJoCo does for joint damping); a saturated one is the
/// constant limit. Deciding the saturation on w_k instead (explicitly) lets the implicit torque
/// overshoot the limit and the set toggle every few steps: on the Table 2 slopes, where the
/// loaded middle wheels need close to the limit, the wheel speeds chattered by +/- 4 rad/s.
/// The active set starts from the previous step's saturation (usually right) and fixes any wheel
/// whose servo torque violates the limit or whose limit is no longer needed; six wheels, each
/// switch monotone: a handful of passes at most.
///
/// The contact Jacobian is taken implicitly unless that makes the step matrix singular: on the
/// falling branch of F_D(s) near standstill (|v| below the slip floor) dF/du is a large negative
/// damping, and with a winch the constrained system can lose definiteness. The step is then
/// retried with the contact explicit (its forces at u_k), which is what the physics does there
/// anyway (an unstable branch), rather than aborting the run.
StepStatus solveStep(const PlantModel& model, PlantWorkspace& ws, const PlantState& state,
                     const PlantCommands& commands, double dt_s, StepSolution& sol) {
  const double kv = model.params.motor.velocity_gain_Nm_s_per_rad;
  const double tmax = model.params.motor.torque_limit_Nm;
  const auto servoTorque = [&](int w, double u_w) {
    return kv * (commands.wheel_speed_rad_s[w] - u_w) + state.wheel_servo_integral_Nm[w];
  };
  sol.sat = state.wheel_servo_saturation;
  bool settled = false;
  for (int pass = 0; pass < 2 * kWheelCount + 2 && !settled; ++pass) {
    MatV& A = ws.S;
    A = ws.A;
    ws.rhs = ws.tau;  // everything but the servos
    for (int w = 0; w < kWheelCount; ++w) {
      const int vi = kWheelV + w;
      if (sol.sat[w] == 0) {
        A(vi, vi) += dt_s * kv;
        ws.rhs(vi) += servoTorque(w, state.u(vi));
      } else {
        ws.rhs(vi) += sol.sat[w] * tmax;
      }
    }
    ws.rhs *= dt_s;
    ws.lu.compute(A);
    sol.du = ws.lu.solve(ws.rhs);
    const bool solved = sol.du.allFinite();
    if (!solved || !applyWinch(model, ws, state, dt_s, sol)) {
      if (!sol.implicit_contact) return {StepError::kSingularSystem, -1, solved ? "winch" : "A"};
      // Drop the contact Jacobian and restart the active set on the explicit-contact matrix.
      sol.implicit_contact = false;
      ws.A = ws.M;
      sol.sat = state.wheel_servo_saturation;
      pass = -1;
      continue;
    }
    settled = true;
    for (int w = 0; w < kWheelCount; ++w) {
      const double t = servoTorque(w, state.u(kWheelV + w) + sol.du(kWheelV + w));
      if (sol.sat[w] == 0 && std::abs(t) > tmax) {
        sol.sat[w] = t > 0.0 ? 1 : -1;
        settled = false;
      } else if (sol.sat[w] != 0 && t * sol.sat[w] < tmax) {
        sol.sat[w] = 0;  // the servo can hold the speed within its limit
        settled = false;
      }
    }
  }
  return {};
}

/// Positions at t_{k+1} from u_{k+1}: semi-implicit Euler, the body's rotation on the quaternion.
VecQ integratePositions(const PlantWorkspace& ws, const PlantState& state, const VecV& u_next, double dt_s) {
  VecQ q_next;
  const Eigen::Quaterniond quat(state.q(3), state.q(4), state.q(5), state.q(6));
  q_next.head<3>() = state.q.head<3>() + dt_s * (ws.R_G[kBody] * u_next.segment<3>(3));
  const Vec3 dtheta = dt_s * u_next.head<3>();
  const double angle = dtheta.norm();
  Eigen::Quaterniond dq = Eigen::Quaterniond::Identity();
  if (angle > 0.0) dq = Eigen::Quaterniond(Eigen::AngleAxisd(angle, dtheta / angle));
  const Eigen::Quaterniond qn = (quat * dq).normalized();  // body-frame twist: right multiply
  q_next(3) = qn.w();
  q_next(4) = qn.x();
  q_next(5) = qn.y();
  q_next(6) = qn.z();
  q_next.tail<9>() = state.q.tail<9>() + dt_s * u_next.tail<9>();
  return q_next;
}

/// Actuator states at t_{k+1}: bogie torques (exact first-order lag towards the clamped
/// command) and the sliding payload (rate-limited towards its clamped target).
struct ActuatorsNext {
  std::array<double, kBogieCount> bogie_torque_Nm{};
  double payload_position_m = 0.0;
};
ActuatorsNext advanceActuators(const PlantParams& p, const PlantState& state, const PlantCommands& commands,
                               double dt_s) {
  ActuatorsNext next;
  const double tlim = p.bogie.torque_limit_Nm;
  const double decay = p.bogie.time_constant_s > 0.0 ? std::exp(-dt_s / p.bogie.time_constant_s) : 0.0;
  for (int b = 0; b < kBogieCount; ++b) {
    const double cmd = std::clamp(commands.bogie_torque_Nm[b], -tlim, tlim);
    next.bogie_torque_Nm[b] = cmd + (state.bogie_torque_Nm[b] - cmd) * decay;
  }
  next.payload_position_m = state.payload_position_m;
  if (p.rover.mass_config == MassConfig::kSlidingPayload) {
    const RoverParams& r = p.rover;
    const double target = std::clamp(commands.payload_position_m, r.payload_min_x_m, r.payload_max_x_m);
    const double max_move = r.payload_rate_limit_m_s * dt_s;
    next.payload_position_m += std::clamp(target - state.payload_position_m, -max_move, max_move);
  }
  return next;
}

/// Writes the new state: positions, velocities, actuators, the contact forces applied over the
/// step (sensors read them), the servo torques and integrals, the winch tension, the time.
void commitStep(const PlantModel& model, const PlantWorkspace& ws, PlantState& state,
                const std::array<WheelContact, kWheelCount>& contact, const PlantCommands& commands,
                double dt_s, const StepSolution& sol, const VecQ& q_next, const VecV& u_next,
                const ActuatorsNext& act) {
  const PlantParams& p = model.params;
  const double kv = p.motor.velocity_gain_Nm_s_per_rad;
  const double tmax = p.motor.torque_limit_Nm;
  state.q = q_next;
  state.u = u_next;
  state.bogie_torque_Nm = act.bogie_torque_Nm;
  state.payload_position_m = act.payload_position_m;
  for (int w = 0; w < kWheelCount; ++w) {
    const WheelContact& c = contact[w];
    const Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> Jm(c.jacobian.data());
    const Eigen::Vector4d Fa =
        Eigen::Vector4d(c.force_lon_N, c.force_lat_N, c.force_normal_N, c.resisting_torque_Nm) +
        (sol.implicit_contact ? Eigen::Vector4d(Jm * (ws.G[w] * sol.du)) : Eigen::Vector4d::Zero());
    state.last_contact[w] = WheelContact{.force_lon_N = Fa(0), .force_lat_N = Fa(1), .force_normal_N = Fa(2),
                                          .resisting_torque_Nm = Fa(3)};
    const double error = commands.wheel_speed_rad_s[w] - u_next(kWheelV + w);
    // The torque applied over the step (implicit servo: evaluated at u_{k+1}).
    state.wheel_torque_Nm[w] = std::clamp(kv * error + state.wheel_servo_integral_Nm[w], -tmax, tmax);
    state.wheel_servo_saturation[w] = sol.sat[w];
    // Integral with anti-windup: it never exceeds what the motor can deliver.
    state.wheel_servo_integral_Nm[w] = std::clamp(
        state.wheel_servo_integral_Nm[w] + p.motor.integral_gain_Nm_per_rad * dt_s * error, -tmax, tmax);
  }
  state.winch_tension_N = sol.tension_N;
  state.time_s += dt_s;
}

}  // namespace

StepStatus step(const PlantModel& model, PlantWorkspace& ws, PlantState& state,
                const std::array<WheelContact, kWheelCount>& contact, const PlantCommands& commands,
                double dt_s) {
  if (const StepStatus bad = validateStepInputs(state, contact, commands, dt_s); !bad.ok()) return bad;
  assembleDynamics(model, ws, state, contact);
  addContactJacobian(model, ws, contact, dt_s);
  StepSolution sol;
  if (const StepStatus bad = solveStep(model, ws, state, commands, dt_s, sol); !bad.ok()) return bad;
  // New state, built aside and committed only if finite (the rng is not copied: hot path).
  const VecV u_next = state.u + sol.du;
  const VecQ q_next = integratePositions(ws, state, u_next, dt_s);
  const ActuatorsNext act = advanceActuators(model.params, state, commands, dt_s);
  if (!q_next.allFinite() || !u_next.allFinite()) return {StepError::kNonFiniteState, -1, "state after step"};
  commitStep(model, ws, state, contact, commands, dt_s, sol, q_next, u_next, act);
  return {};
}

}  // namespace rovercosim::plant
