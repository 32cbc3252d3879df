#include "rovercosim/logger/scene.hpp"

#include <algorithm>
#include <cmath>

#include "foxglove/FrameTransforms.pb.h"
#include "foxglove/SceneUpdate.pb.h"
#include "quaternion.hpp"
#include "rovercosim/logger/mcap_protobuf.hpp"

namespace rovercosim::logger {
namespace {

using detail::aboutAxis;
using detail::multiply;
using detail::Quat;
using detail::rotate;
using detail::Vec;

void setTime(google::protobuf::Timestamp* t, double time_s) {
  const double s = std::max(0.0, time_s);
  const auto whole = static_cast<std::int64_t>(std::floor(s));
  t->set_seconds(whole);
  t->set_nanos(static_cast<std::int32_t>(std::min(999999999.0, std::round((s - static_cast<double>(whole)) * 1e9))));
}

template <class Vector3> void setVector(Vector3* v, const Vec& p) {
  v->set_x(p[0]);
  v->set_y(p[1]);
  v->set_z(p[2]);
}

void setQuat(foxglove::Quaternion* m, const Quat& q) {
  m->set_w(q[0]);
  m->set_x(q[1]);
  m->set_y(q[2]);
  m->set_z(q[3]);
}

void setPose(foxglove::Pose* pose, const Vec& p, const Quat& q) {
  setVector(pose->mutable_position(), p);
  setQuat(pose->mutable_orientation(), q);
}

void setColor(foxglove::Color* c, double r, double g, double b, double a = 1.0) {
  c->set_r(r);
  c->set_g(g);
  c->set_b(b);
  c->set_a(a);
}

/// Blue (unloaded) through green (nominal) to red (twice nominal and more).
void forceColor(foxglove::Color* c, double force_N, double nominal_N) {
  const double u = std::clamp(force_N / (2.0 * nominal_N), 0.0, 1.0);
  setColor(c, std::clamp(2.0 * u - 1.0, 0.0, 1.0), 1.0 - std::abs(2.0 * u - 1.0), std::clamp(1.0 - 2.0 * u, 0.0, 1.0));
}


foxglove::SceneEntity* entity(foxglove::SceneUpdate& u, const char* id, const char* frame, double time_s) {
  foxglove::SceneEntity* e = u.add_entities();
  setTime(e->mutable_timestamp(), time_s);
  e->set_frame_id(frame);
  e->set_id(id);
  return e;
}

Quat bodyOrientation(const StepRecord& r) {
  const auto& q = r.sensors.body_orientation_wxyz;
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return n > 0.0 ? Quat{q[0] / n, q[1] / n, q[2] / n, q[3] / n} : Quat{1.0, 0.0, 0.0, 0.0};
}

/// Wheels of each bogie (starboard, port, rear) in wheel order FL FR ML MR RL RR.
constexpr int kBogieWheels[kBogieCount][2] = {{1, 3}, {0, 2}, {4, 5}};

const Quat kIdentity{1.0, 0.0, 0.0, 0.0};

/// A wheel (a cylinder on its axle, coloured by its normal force `fz`) and its normal force (an
/// arrow standing on the wheel's top).
void addWheel(foxglove::SceneEntity& wheels, foxglove::SceneEntity& forces, const SceneGeometry& g, const Vec& centre,
              double heading_rad, double fz) {
  foxglove::CylinderPrimitive* c = wheels.add_cylinders();
  // A cylinder's axis is its z: turn it onto the axle (y), then by the wheel's heading.
  setPose(c->mutable_pose(), centre, multiply(aboutAxis(2, heading_rad), aboutAxis(0, M_PI / 2)));
  c->mutable_size()->set_x(2.0 * g.wheel_radius_m);
  c->mutable_size()->set_y(2.0 * g.wheel_radius_m);
  c->mutable_size()->set_z(g.wheel_width_m);
  c->set_top_scale(1.0);
  c->set_bottom_scale(1.0);
  forceColor(c->mutable_color(), fz, g.nominal_normal_force_N);
  foxglove::ArrowPrimitive* a = forces.add_arrows();
  const double length = std::max(0.0, fz) * g.force_scale_m_per_N;
  // An arrow points along its x: turn x up onto the ground normal. It stands on the wheel's
  // top (the force acts at the contact, under the solid wheel, where a viewer cannot see it).
  setPose(a->mutable_pose(), {centre[0], centre[1], centre[2] + g.wheel_radius_m + 0.02}, aboutAxis(1, -M_PI / 2));
  a->set_shaft_length(0.8 * length);
  a->set_head_length(0.2 * length);
  a->set_shaft_diameter(0.02);
  a->set_head_diameter(0.05);
  forceColor(a->mutable_color(), fz, g.nominal_normal_force_N);
}

/// The bogie links: from each bogie's pivot on the body (at `body_p`, turned by `q`) to its wheels.
void addBogieLinks(foxglove::SceneEntity& bogies, const SceneGeometry& g, const Vec& body_p, const Quat& q,
                   const std::array<Vec, kWheelCount>& centre) {
  foxglove::LinePrimitive* links = bogies.add_lines();
  links->set_type(foxglove::LinePrimitive::LINE_LIST);
  setPose(links->mutable_pose(), {0.0, 0.0, 0.0}, kIdentity);
  links->set_thickness(0.04);
  setColor(links->mutable_color(), 0.35, 0.35, 0.4);
  for (int b = 0; b < kBogieCount; ++b) {
    const Vec rel = rotate(q, g.bogie_pivot_m[static_cast<std::size_t>(b)]);
    const Vec pivot{body_p[0] + rel[0], body_p[1] + rel[1], body_p[2] + rel[2]};
    for (int w : kBogieWheels[b]) {
      setVector(links->add_points(), pivot);
      setVector(links->add_points(), centre[static_cast<std::size_t>(w)]);
    }
  }
}

/// A 4 m x 2.4 m patch of the slope under the rover (at `body_x`), its top at the undisturbed
/// surface, and the wheels' ruts on it.
void addSoil(foxglove::SceneEntity& ground, double body_x,
             const std::array<std::vector<Vec>, kWheelCount>& ruts) {
  foxglove::CubePrimitive* patch = ground.add_cubes();
  setPose(patch->mutable_pose(), {std::round(body_x), 0.0, -0.025}, kIdentity);
  patch->mutable_size()->set_x(4.0);
  patch->mutable_size()->set_y(2.4);
  patch->mutable_size()->set_z(0.05);
  setColor(patch->mutable_color(), 0.76, 0.64, 0.45, 0.85);
  for (const auto& rut : ruts) {
    foxglove::LinePrimitive* line = ground.add_lines();
    line->set_type(foxglove::LinePrimitive::LINE_STRIP);
    setPose(line->mutable_pose(), {0.0, 0.0, 0.0}, kIdentity);
    line->set_thickness(0.12);
    setColor(line->mutable_color(), 0.45, 0.33, 0.2);
    for (const Vec& p : rut) setVector(line->add_points(), p);
  }
}

}  // namespace

std::string SceneBuilder::frameTransforms(const StepRecord& r) const {
  foxglove::FrameTransforms m;
  const auto add = [&](const char* parent, const char* child, const Vec& p, const Quat& q) {
    foxglove::FrameTransform* t = m.add_transforms();
    setTime(t->mutable_timestamp(), r.kinematics.time_s);
    t->set_parent_frame_id(parent);
    t->set_child_frame_id(child);
    setVector(t->mutable_translation(), p);
    setQuat(t->mutable_rotation(), q);
  };
  // x uphill: the ground frame is the world turned by -slope about y (x tilts up towards z).
  add(kSceneWorldFrame, kSceneGroundFrame, {0.0, 0.0, 0.0}, aboutAxis(1, -g_.slope_rad));
  const auto& p = r.sensors.body_position_m;
  add(kSceneGroundFrame, kSceneBodyFrame, {p[0], p[1], p[2]}, bodyOrientation(r));
  return m.SerializeAsString();
}

std::string SceneBuilder::sceneUpdate(const StepRecord& r) {
  foxglove::SceneUpdate u;
  const double t = r.kinematics.time_s;
  foxglove::SceneEntity* body = entity(u, "body", kSceneBodyFrame, t);
  body->set_frame_locked(true);
  foxglove::CubePrimitive* box = body->add_cubes();
  setPose(box->mutable_pose(), {0.0, 0.0, 0.0}, kIdentity);
  box->mutable_size()->set_x(g_.body_size_m[0]);
  box->mutable_size()->set_y(g_.body_size_m[1]);
  box->mutable_size()->set_z(g_.body_size_m[2]);
  setColor(box->mutable_color(), 0.75, 0.75, 0.78, 0.9);

  // Wheels, bogie links and normal forces in the ground frame, where the wheels' state is given.
  foxglove::SceneEntity* wheels = entity(u, "wheels", kSceneGroundFrame, t);
  foxglove::SceneEntity* forces = entity(u, "normal_forces", kSceneGroundFrame, t);
  std::array<Vec, kWheelCount> centre{};
  for (int i = 0; i < kWheelCount; ++i) {
    const double sink = r.contacts.sinkage_m[i];
    centre[i] = {r.kinematics.position_x_m[i], r.kinematics.position_y_m[i], g_.wheel_radius_m - sink};
    addWheel(*wheels, *forces, g_, centre[i], r.kinematics.heading_rad[i], r.contacts.force_normal_N[i]);
    // A rut point every centimetre of travel (a wheel spinning in place adds none).
    auto& rut = ruts_[static_cast<std::size_t>(i)];
    const Vec here{centre[i][0], centre[i][1], -sink + 0.002};
    if (rut.empty() || std::hypot(here[0] - rut.back()[0], here[1] - rut.back()[1]) >= 0.01) {
      if (rut.size() >= kMaxRutPoints) rut.erase(rut.begin());
      rut.push_back(here);
    }
  }
  const Vec body_p{r.sensors.body_position_m[0], r.sensors.body_position_m[1], r.sensors.body_position_m[2]};
  addBogieLinks(*entity(u, "bogies", kSceneGroundFrame, t), g_, body_p, bodyOrientation(r), centre);
  addSoil(*entity(u, "soil", kSceneGroundFrame, t), body_p[0], ruts_);
  return u.SerializeAsString();
}

ProtobufSchema sceneUpdateSchema() {
  return {foxglove::SceneUpdate::descriptor()->full_name(), buildFileDescriptorSet(*foxglove::SceneUpdate::descriptor())};
}

ProtobufSchema frameTransformsSchema() {
  return {foxglove::FrameTransforms::descriptor()->full_name(),
          buildFileDescriptorSet(*foxglove::FrameTransforms::descriptor())};
}

}  // namespace rovercosim::logger
