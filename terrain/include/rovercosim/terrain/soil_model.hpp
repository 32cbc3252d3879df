// The soil-model interface of the terrain component: per wheel, from the wheel's kinematics,
// the contact wrench and its 4x4 interface Jacobian (what the plant's step is linearly implicit
// in). A model owns its soil state. Implementations: Wong–Reece with the multipass update
// (wong_reece_model.hpp), a Soil Contact Model on a height-field grid (scm_model.hpp), and a
// model driven by a measured single-wheel table (table_model.hpp). docs/terrain.md describes
// them and how to write a terrain process of your own.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "rovercosim/messages/rover.hpp"

namespace rovercosim::terrain {

/// Kinematics of one wheel relative to the ground (ground frame: x forward along the slope,
/// y left, z along the ground normal), as the plant publishes them.
struct TerrainWheelInput {
  double position_x_m = 0.0, position_y_m = 0.0;  ///< wheel centre projected on the ground plane
  double v_lon_m_s = 0.0, v_lat_m_s = 0.0, omega_rad_s = 0.0;
  double sinkage_m = 0.0, sinkage_rate_m_s = 0.0;  ///< lowest rim point below the undisturbed ground plane
  double heading_rad = 0.0;  ///< direction of the wheel's longitudinal axis about z
};

/// Contact result of one wheel.
struct TerrainWheelOutput {
  double force_lon_N = 0.0, force_lat_N = 0.0, force_normal_N = 0.0, resisting_torque_Nm = 0.0;
  double slip = 0.0;
  double sinkage_m = 0.0;  ///< the sinkage the forces belong to (echo of the input)
  int passes = 0;          ///< previous passes on the soil the wheel reads (models that count them)
  /// Row-major d[F_lon, F_lat, F_n, T_r] / d[v_lon, v_lat, omega, sinkage_rate]. A model may
  /// leave it zero: the coupling is then explicit and stable only for soft contacts.
  std::array<double, kInterfaceJacobianSize> jacobian{};
};

using WheelInputs = std::array<TerrainWheelInput, kWheelCount>;
using WheelOutputs = std::array<TerrainWheelOutput, kWheelCount>;

/// A soil model: the wheels' contacts at each step, and the soil state they leave behind.
class SoilModel {
 public:
  virtual ~SoilModel() = default;
  /// "wong-reece", "scm" or "table".
  virtual std::string_view name() const = 0;
  /// Contact wrenches for the wheels' kinematics at one step; updates the soil state.
  virtual void step(const WheelInputs& in, WheelOutputs& out) = 0;
  /// The settling is over and the run starts. Models that count passes forget what the
  /// placing wrote (a creep with held wheels is not a pass); a deformed soil keeps its shape.
  virtual void startRun() {}
  /// The soil state as bytes, for another run to start from (empty: the model keeps none).
  virtual std::string saveSoil() const { return {}; }
  /// Starts from a saved soil state; throws std::invalid_argument when the model keeps none or
  /// the bytes are not one of its states.
  virtual void loadSoil(std::string_view bytes);
  /// Soil nodes or cells the model stores (memory grows with the track, not the field).
  virtual std::size_t storedSoilPoints() const { return 0; }
};

}  // namespace rovercosim::terrain
