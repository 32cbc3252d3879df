#include "rovercosim/terrain/scm_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace rovercosim::terrain {
namespace {

constexpr char kMagic[8] = {'R', 'C', 'S', 'C', 'M', '1', '\n', '\0'};

void outOfRange(const char* field, double value, const char* range) {
  std::ostringstream msg;
  msg << field << " = " << value << " is outside the allowed range " << range;
  throw std::invalid_argument(msg.str());
}

/// Length of [a0, a1] inside [b0, b1].
double overlap(double a0, double a1, double b0, double b1) { return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)); }

template <class T> void put(std::string& out, const T& v) {
  char buf[sizeof(T)];
  std::memcpy(buf, &v, sizeof(T));
  out.append(buf, sizeof(T));
}

template <class T> T get(std::string_view in, std::size_t& pos) {
  if (pos + sizeof(T) > in.size()) throw std::invalid_argument("SCM soil state: cut short");
  T v;
  std::memcpy(&v, in.data() + pos, sizeof(T));
  pos += sizeof(T);
  return v;
}

/// The 4x4 Jacobian contribution of one node, row-major as WheelContact::jacobian.
using Jac = std::array<double, kInterfaceJacobianSize>;

}  // namespace

void ScmParams::validate() const {
  if (!(grid_spacing_m >= 0.001 && grid_spacing_m <= 0.1)) outOfRange("terrain.scm.grid_spacing_m", grid_spacing_m, "[0.001, 0.1] m");
  if (!(elastic_modulus_Pa_m > 0.0 && elastic_modulus_Pa_m <= 1e12)) {
    outOfRange("terrain.scm.elastic_modulus_Pa_m", elastic_modulus_Pa_m, "(0, 1e12] Pa/m");
  }
  if (!(damping_Pa_s_m >= 0.0 && damping_Pa_s_m <= 1e9)) outOfRange("terrain.scm.damping_Pa_s_m", damping_Pa_s_m, "[0, 1e9] Pa s/m");
}

ScmModel::ScmModel(const SoilParams& soil, const WheelParams& wheel, const ScmParams& params,
                   double slip_velocity_floor_m_s, double dt_s)
    : soil_(soil), wheel_(wheel), params_(params), floor_(slip_velocity_floor_m_s), dt_s_(dt_s) {
  soil_.validate();
  wheel_.validate();
  params_.validate();
  if (!(floor_ > 0.0)) outOfRange("contact.slip_velocity_floor_m_s", floor_, "(0, 1] m/s");
  if (!(dt_s_ > 0.0)) outOfRange("dt_s", dt_s_, "(0, 0.01] s");
  bekker_k_ = soil_.k_c / wheel_.width_m + soil_.k_phi;
  elastic_k_ = std::max(params_.elastic_modulus_Pa_m, soil_.k_phi);  // as Chrono: never softer than k_phi
  tan_phi_ = std::tan(soil_.friction_angle_rad);
}

void ScmModel::step(const WheelInputs& in, WheelOutputs& out) {
  for (int i = 0; i < kWheelCount; ++i) out[i] = contact(in[i]);
}

WheelContact ScmModel::contact(const WheelState& w) {
  WheelContact o;
  o.sinkage_m = w.sinkage_m;
  const double r = wheel_.radius_m, b = wheel_.width_m, h = params_.grid_spacing_m;
  o.slip = longitudinalSlip(w.v_lon_m_s, w.omega_rad_s, r, floor_).slip;
  if (!(w.sinkage_m > 0.0)) return o;  // the rim is above the undisturbed surface, and ruts only go down
  const double s = std::min(w.sinkage_m, r);
  const double half_length = std::sqrt(std::max(0.0, r * r - (r - s) * (r - s)));
  const double half_width = 0.5 * (b + h);
  const double c = std::cos(w.heading_rad), sn = std::sin(w.heading_rad);
  const double ex = std::abs(c) * half_length + std::abs(sn) * half_width;
  const double ey = std::abs(sn) * half_length + std::abs(c) * half_width;
  const auto i0 = static_cast<std::int32_t>(std::ceil((w.position_x_m - ex) / h));
  const auto i1 = static_cast<std::int32_t>(std::floor((w.position_x_m + ex) / h));
  const auto j0 = static_cast<std::int32_t>(std::ceil((w.position_y_m - ey) / h));
  const auto j1 = static_cast<std::int32_t>(std::floor((w.position_y_m + ey) / h));
  // The sinkage reported is the wheel's depth below the soil it rolls onto: the rut surface just
  // ahead of the contact (0 on fresh soil). A wheel in a rut sits deeper than the undisturbed
  // surface but sinks less into the soil before it, the study's "sinkage" of a later pass.
  const double ahead = half_length + h;
  o.sinkage_m = std::max(0.0, w.sinkage_m - rutDepth(w.position_x_m + ahead * c, w.position_y_m + ahead * sn));
  for (std::int32_t i = i0; i <= i1; ++i) {
    for (std::int32_t j = j0; j <= j1; ++j) {
      const double px = i * h - w.position_x_m, py = j * h - w.position_y_m;
      const double dl = px * c + py * sn;   // along the wheel, forward
      const double dw = -px * sn + py * c;  // along the axle, left
      if (std::abs(dl) >= r) continue;
      const double lat = overlap(dw - 0.5 * h, dw + 0.5 * h, -0.5 * b, 0.5 * b) / h;
      if (lat <= 0.0) continue;
      const double dh = std::sqrt(r * r - dl * dl);  // wheel centre above the rim point
      const double depth = s + dh - r;              // rim point below the undisturbed surface
      if (depth <= 0.0) continue;
      // One lookup: a fresh node here is always loaded (depth > 0, so trial > 0 below).
      ScmNode& n = nodes_.try_emplace(key(i, j)).first->second;
      const double trial = elastic_k_ * (depth - n.plastic_sinkage_m);
      if (trial <= 0.0) continue;  // the rim is above the rut's elastic surface here
      double sigma = trial;
      if (trial > n.yield_stress_Pa) {  // virgin loading: the soil yields
        sigma = bekker_k_ * std::pow(depth, soil_.n);
        n.yield_stress_Pa = sigma;
        n.plastic_sinkage_m = std::max(0.0, depth - sigma / elastic_k_);
      }
      addNodeWrench(w, dl, dh, h * h * lat, sigma, n, o);
    }
  }
  return o;
}

void ScmModel::addNodeWrench(const WheelState& w, double dl, double dh, double area, double sigma, ScmNode& n,
                             WheelContact& o) const {
  const double r = wheel_.radius_m, g_shear = soil_.shear_modulus_m;
  Jac& J = o.jacobian;
  // The rim's stresses act on it as Wong–Reece's do: the pressure along the rim normal
  // (through the axle), the shear along the rim. Rim angle theta from the vertical, positive
  // ahead; the node's horizontal area A carries the rim area A / cos(theta).
  const double cos_t = std::max(dh / r, 0.1), sin_t = dl / r, tan_t = sin_t / cos_t;
  // Penetration rate of the rim point: the centre sinks at sinkage_rate; the spin moves a
  // point ahead of the bottom (dl > 0) down.
  const double rate = w.sinkage_rate_m_s + w.omega_rad_s * dl;
  const double damp = params_.damping_Pa_s_m;
  bool damped = damp > 0.0;
  sigma += damp * rate;
  if (sigma < 0.0) {
    sigma = 0.0;  // the soil pushes, never pulls
    damped = false;
  }
  // Velocity of the rim point over the soil (at rest): along the rim's tangent (forward and
  // up, (cos theta, sin theta) in (lon, z)) and along the axle.
  const double ut = w.v_lon_m_s * cos_t - w.sinkage_rate_m_s * sin_t - w.omega_rad_s * r, ul = w.v_lat_m_s;
  const double q = std::hypot(ut, ul);
  n.shear_displacement_m += q * dt_s_;
  const double decay = std::exp(-n.shear_displacement_m / g_shear);
  const double tau_max = soil_.cohesion_Pa + sigma * tan_phi_;
  const double tau = tau_max * (1.0 - decay);
  const double m = std::max(q, floor_);
  const double rim_area = area / cos_t;
  const double f_t = -rim_area * tau * ut / m, f_l = -rim_area * tau * ul / m;  // shear on the wheel
  o.force_lon_N += -sigma * area * tan_t + f_t * cos_t;
  o.force_lat_N += f_l;
  o.force_normal_N += sigma * area + f_t * sin_t;
  o.resisting_torque_Nm += f_t * r;
  // ---- Jacobian of this node's wrench w.r.t. [v_lon, v_lat, omega, sinkage_rate].
  const double du_t[4] = {cos_t, 0.0, -r, -sin_t}, du_l[4] = {0.0, 1.0, 0.0, 0.0};
  const double dsig[4] = {0.0, 0.0, damped ? damp * dl : 0.0, damped ? damp : 0.0};
  const double uh0 = q > 0.0 ? ut / q : 0.0, uh1 = q > 0.0 ? ul / q : 0.0;
  const double dtau_dq = tau_max * decay / g_shear * dt_s_;  // through j = j0 + q dt
  const bool saturated = q > floor_;                          // m = q, not the floor
  // d(f_t, f_l)/d(ut, ul) = -A_rim [ (u/m) (dtau/du)^T + tau (I/m - u (dm/du)^T / m^2) ]
  double dF[2][2];
  const double u[2] = {ut, ul}, uh[2] = {uh0, uh1};
  for (int a = 0; a < 2; ++a) {
    for (int e = 0; e < 2; ++e) {
      const double dm = saturated ? uh[e] : 0.0;
      dF[a][e] = -rim_area * ((u[a] / m) * dtau_dq * uh[e] + tau * ((a == e ? 1.0 : 0.0) / m - u[a] * dm / (m * m)));
    }
  }
  const double dft_dsig = -rim_area * tan_phi_ * (1.0 - decay) * ut / m;
  const double dfl_dsig = -rim_area * tan_phi_ * (1.0 - decay) * ul / m;
  for (int col = 0; col < 4; ++col) {
    const double dft = dF[0][0] * du_t[col] + dF[0][1] * du_l[col] + dft_dsig * dsig[col];
    const double dfl = dF[1][0] * du_t[col] + dF[1][1] * du_l[col] + dfl_dsig * dsig[col];
    J[0 * 4 + col] += -area * tan_t * dsig[col] + cos_t * dft;
    J[1 * 4 + col] += dfl;
    J[2 * 4 + col] += area * dsig[col] + sin_t * dft;
    J[3 * 4 + col] += r * dft;
  }
}

const ScmNode* ScmModel::node(std::int32_t i, std::int32_t j) const {
  const auto it = nodes_.find(key(i, j));
  return it == nodes_.end() ? nullptr : &it->second;
}

double ScmModel::rutDepth(double x_m, double y_m) const {
  const double h = params_.grid_spacing_m;
  const ScmNode* n = node(static_cast<std::int32_t>(std::lround(x_m / h)), static_cast<std::int32_t>(std::lround(y_m / h)));
  return n ? n->plastic_sinkage_m : 0.0;
}

std::string ScmModel::saveSoil() const {
  std::vector<std::pair<std::int64_t, ScmNode>> sorted(nodes_.begin(), nodes_.end());
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string out(kMagic, sizeof kMagic);
  put(out, params_.grid_spacing_m);
  put(out, static_cast<std::uint64_t>(sorted.size()));
  for (const auto& [k, n] : sorted) {
    put(out, k);
    put(out, n.plastic_sinkage_m);
    put(out, n.yield_stress_Pa);
    put(out, n.shear_displacement_m);
  }
  return out;
}

void ScmModel::loadSoil(std::string_view bytes) {
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    throw std::invalid_argument("not an SCM soil state (saved by terrain.scm.save_state)");
  }
  std::size_t pos = sizeof kMagic;
  const double spacing = get<double>(bytes, pos);
  if (spacing != params_.grid_spacing_m) {
    std::ostringstream msg;
    msg << "the SCM soil state was saved with terrain.scm.grid_spacing_m = " << spacing << ", this run uses "
        << params_.grid_spacing_m;
    throw std::invalid_argument(msg.str());
  }
  const auto count = get<std::uint64_t>(bytes, pos);
  std::unordered_map<std::int64_t, ScmNode> nodes;
  nodes.reserve(count);
  for (std::uint64_t i = 0; i < count; ++i) {
    const auto k = get<std::int64_t>(bytes, pos);
    ScmNode n;
    n.plastic_sinkage_m = get<double>(bytes, pos);
    n.yield_stress_Pa = get<double>(bytes, pos);
    n.shear_displacement_m = get<double>(bytes, pos);
    if (!std::isfinite(n.plastic_sinkage_m) || !std::isfinite(n.yield_stress_Pa) || !std::isfinite(n.shear_displacement_m)) {
      throw std::invalid_argument("SCM soil state: node " + std::to_string(i) + " is not finite");
    }
    nodes[k] = n;
  }
  if (pos != bytes.size()) throw std::invalid_argument("SCM soil state: trailing bytes");
  nodes_ = std::move(nodes);
}

}  // namespace rovercosim::terrain
