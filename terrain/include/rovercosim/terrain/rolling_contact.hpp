// How a wheel meets the soil in the contact models that take a slip (Wong–Reece, table): which
// way it rolls, its slip with derivatives, its lateral slip, and the near-standstill fades.
#pragma once

#include "rovercosim/messages/wheel.hpp"
#include "rovercosim/terrain/wong_reece_wheel.hpp"

namespace rovercosim::terrain {

/// How a wheel meets the soil in the contact models that take a slip: which way it rolls, its
/// slip with derivatives, its lateral slip, and the near-standstill fades (wong_reece_wheel.hpp).
struct RollingContact {
  bool backward = false;   ///< solved as the mirror image of forward rolling
  double dir = 1.0;        ///< -1 when backward
  SlipWithDerivatives slip;
  double beta = 0.0;       ///< lateral slip v_lat / v_ref
  double travel_factor = 1.0, shear_factor = 1.0;
};
RollingContact rollingContact(const WheelState& w, double radius_m, double slip_velocity_floor_m_s);

}  // namespace rovercosim::terrain
