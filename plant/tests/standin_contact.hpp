// A simple stand-in for the terrain, for the plant tests only: a vertical spring-damper on
// sinkage, a smooth slip-speed traction (tanh, Coulomb-like) or a linear viscous one, and the
// exact Jacobian of both w.r.t. [v_lon, v_lat, omega, sinkage_rate].
#pragma once

#include <array>
#include <cmath>

#include "rovercosim/plant/plant.hpp"

namespace rovercosim::plant::testing {

/// Stand-in per-wheel contact model (N, m, s).
struct StandInContact {
  enum class Traction { kSmooth, kLinear };
  double stiffness_N_m = 3.0e4;        ///< normal spring on sinkage
  double damping_N_s_m = 1.5e3;        ///< normal damper on sinkage rate
  double friction_coefficient = 0.5;   ///< smooth traction: mu
  double slip_speed_ref_m_s = 0.005;   ///< smooth traction: tanh scale
  double viscous_N_s_m = 5.0e4;        ///< linear traction: F = c (r omega - v_lon)
  double radius_m = 0.175;             ///< wheel radius (for slip speed and T_r = r F_lon)
  Traction traction = Traction::kSmooth;
  bool provide_jacobian = true;        ///< false: explicit coupling (J = 0)

  /// Contact inputs for all six wheels from the wheel kinematics.
  void evaluate(const PerWheel<WheelState>& k, std::array<WheelContact, kWheelCount>& out) const {
    for (int w = 0; w < kWheelCount; ++w) {
      WheelContact c{};
      const double z = k[w].sinkage_m;
      const double zd = k[w].sinkage_rate_m_s;
      double fn = 0.0;
      double dfn_dzd = 0.0;
      if (z > 0.0) {
        fn = stiffness_N_m * z + damping_N_s_m * zd;
        dfn_dzd = damping_N_s_m;
        if (fn < 0.0) {
          fn = 0.0;
          dfn_dzd = 0.0;
        }
      }
      const double slip_speed = radius_m * k[w].omega_rad_s - k[w].v_lon_m_s;
      std::array<double, 16> J{};
      double flon = 0.0;
      double flat = 0.0;
      if (traction == Traction::kSmooth) {
        const double mu = friction_coefficient;
        const double t_lon = std::tanh(slip_speed / slip_speed_ref_m_s);
        const double t_lat = std::tanh(k[w].v_lat_m_s / slip_speed_ref_m_s);
        flon = mu * fn * t_lon;
        flat = -mu * fn * t_lat;
        const double g_lon = mu * fn * (1.0 - t_lon * t_lon) / slip_speed_ref_m_s;
        const double g_lat = mu * fn * (1.0 - t_lat * t_lat) / slip_speed_ref_m_s;
        J[0 * 4 + 0] = -g_lon;
        J[0 * 4 + 2] = g_lon * radius_m;
        J[0 * 4 + 3] = mu * t_lon * dfn_dzd;
        J[1 * 4 + 1] = -g_lat;
        J[1 * 4 + 3] = -mu * t_lat * dfn_dzd;
      } else {
        flon = fn > 0.0 ? viscous_N_s_m * slip_speed : 0.0;
        flat = fn > 0.0 ? -viscous_N_s_m * k[w].v_lat_m_s : 0.0;
        if (fn > 0.0) {
          J[0 * 4 + 0] = -viscous_N_s_m;
          J[0 * 4 + 2] = viscous_N_s_m * radius_m;
          J[1 * 4 + 1] = -viscous_N_s_m;
        }
      }
      J[2 * 4 + 3] = dfn_dzd;
      for (int col = 0; col < 4; ++col) J[3 * 4 + col] = radius_m * J[0 * 4 + col];
      c.force_lon_N = flon;
      c.force_lat_N = flat;
      c.force_normal_N = fn;
      c.resisting_torque_Nm = radius_m * flon;
      if (provide_jacobian) c.jacobian = J;
      out[w] = c;
    }
  }
};

/// A plant plus the stand-in terrain, stepped in the co-simulation order.
struct StandInSim {
  explicit StandInSim(const PlantParams& params) : model(params), state(initialState(model)) {}

  /// Runs n steps of dt_s; stops at the first failed step and returns its status.
  StepStatus run(int n, double dt_s) {
    for (int i = 0; i < n; ++i) {
      computeWheelKinematics(model, ws, state, kin);
      contact.evaluate(kin, inputs);
      const StepStatus st = step(model, ws, state, inputs, commands, dt_s);
      if (!st.ok()) return st;
    }
    return {};
  }
  /// Sensor readings at the current state.
  SensorOutput sensors() {
    SensorOutput out;
    computeSensors(model, ws, state, out);
    return out;
  }

  PlantModel model;
  PlantWorkspace ws;
  PlantState state;
  StandInContact contact;
  PlantCommands commands;
  PerWheel<WheelState> kin;
  std::array<WheelContact, kWheelCount> inputs{};
};

}  // namespace rovercosim::plant::testing
