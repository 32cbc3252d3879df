// What every soil model of the terrain reads besides its own parameters: the fresh soil, the
// wheel, the contact model, the multipass update and its grid, the slip floor.
#pragma once

#include "rovercosim/terrain/soil_params.hpp"
#include "rovercosim/terrain/wong_reece_wheel.hpp"

namespace rovercosim::terrain {

/// Constant parameters of the terrain component.
struct TerrainParams {
  SoilParams soil;                 ///< fresh soil
  WheelParams wheel;
  ContactModelParams contact;
  MultipassParams multipass;
  bool multipass_enabled = true;
  double cell_size_m = 0.05;       ///< soil grid resolution [m], (0, 1]
  /// Slip denominator floor near standstill [m/s]: a wheel moving and spinning slower than this
  /// fades to a symmetric contact without shear (a wheel at rest feels no shear or compaction
  /// resistance). Lower floors (1-5 mm/s) made a held rover chatter at the 1 ms step.
  double slip_velocity_floor_m_s = 0.01;
  void validate() const;
};

}  // namespace rovercosim::terrain
