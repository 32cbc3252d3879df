// The terrain component: owns the soil-state grid, turns the six wheels' kinematics into contact
// wrenches (with their interface Jacobian), and records multipass history as wheels roll over
// cells. Pure library; the terrain node in services/ only converts messages.
//
// Which cells a wheel reads and writes (docs/product.md §2.2): the cell containing the ground projection
// of the wheel centre (the bottom of the rim, where the soil under the wheel is sheared). When a
// wheel enters a cell it reads that cell's history (passes so far, slip of the last pass) and
// keeps seeing that soil while it stays in the cell. When it leaves the cell, and only if it
// touched the soil there, the cell records one more pass with the wheel's mean slip and deepest
// sinkage in that cell. A wheel standing still therefore never counts more than one pass, and on
// a straight run the front, middle and rear wheels of one side see 0, 1 and 2 previous passes
// because they roll over the same cells, not because of their index.
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>

#include "rovercosim/messages/rover.hpp"
#include "rovercosim/terrain/wheel_soil.hpp"

namespace rovercosim::terrain {


/// History of one soil cell.
struct SoilCell {
  int passes = 0;              ///< wheel passes recorded so far
  double last_slip = 0.0;      ///< mean slip of the last pass [-]
  double max_sinkage_m = 0.0;  ///< deepest sinkage reached in the cell [m]
};

/// Sparse square grid of soil cells over the ground plane, unbounded.
class SoilGrid {
 public:
  explicit SoilGrid(double cell_size_m);
  /// Key of the cell containing ground point (x, y).
  std::int64_t keyAt(double x_m, double y_m) const;
  /// Cell at key, or nullptr if never passed.
  const SoilCell* find(std::int64_t key) const;
  /// Cell at key, created fresh if needed.
  SoilCell& at(std::int64_t key) { return cells_[key]; }
  /// Cell containing ground point (x, y), or a fresh cell.
  SoilCell cellAt(double x_m, double y_m) const;
  double cellSize() const { return cell_size_m_; }
  std::size_t touchedCells() const { return cells_.size(); }

 private:
  double cell_size_m_;
  std::unordered_map<std::int64_t, SoilCell> cells_;
};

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

/// Kinematics of one wheel relative to the ground (ground frame, see services/messages.hpp).
struct TerrainWheelInput {
  double position_x_m = 0.0, position_y_m = 0.0;
  double v_lon_m_s = 0.0, v_lat_m_s = 0.0, omega_rad_s = 0.0;
  double sinkage_m = 0.0, sinkage_rate_m_s = 0.0;
};

/// Contact result of one wheel.
struct TerrainWheelOutput {
  double force_lon_N = 0.0, force_lat_N = 0.0, force_normal_N = 0.0, resisting_torque_Nm = 0.0;
  double slip = 0.0;
  double sinkage_m = 0.0;
  int passes = 0;  ///< previous passes on the cell the wheel reads
  /// Row-major d[F_lon, F_lat, F_n, T_r] / d[v_lon, v_lat, omega, sinkage_rate].
  std::array<double, kInterfaceJacobianSize> jacobian{};
};

/// Per-wheel tracking of the cell it is in.
struct WheelTrack {
  bool in_cell = false;
  std::int64_t cell_key = 0;
  int passes_seen = 0;
  SoilParams soil_seen;       ///< soil parameters while in this cell
  double slip_sum = 0.0;      ///< over contact samples in this cell
  int contact_samples = 0;
  double max_sinkage_m = 0.0;
};

/// Everything the terrain carries between steps (a checkpoint of it).
struct TerrainState {
  explicit TerrainState(double cell_size_m) : grid(cell_size_m) {}
  SoilGrid grid;
  std::array<WheelTrack, kWheelCount> tracks{};
};

/// The terrain component's model: constant parameters plus the quadrature rule.
class TerrainModel {
 public:
  explicit TerrainModel(const TerrainParams& params);
  const TerrainParams& params() const { return params_; }
  TerrainState initialState() const { return TerrainState(params_.cell_size_m); }

  /// Contact wrenches for the wheels' kinematics at one step; updates the soil history.
  void step(TerrainState& state, const std::array<TerrainWheelInput, kWheelCount>& in,
            std::array<TerrainWheelOutput, kWheelCount>& out) const;

  /// Records the passes of wheels still in a cell (call at the end of a run, optional).
  void finish(TerrainState& state) const;

 private:
  void leaveCell(TerrainState& state, WheelTrack& track) const;
  TerrainParams params_;
  GaussLegendreRule rule_;
};

}  // namespace rovercosim::terrain
