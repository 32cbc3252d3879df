// The Wong–Reece soil model with the multipass update: owns the soil-state grid, turns the six
// wheels' kinematics into contact wrenches (with their interface Jacobian), and records
// multipass history as wheels roll over cells. Pure library; the terrain node in services/ only
// converts messages.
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
#include "rovercosim/terrain/soil_model.hpp"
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

/// Per-wheel tracking of the cell it is in.
struct WheelTrack {
  bool in_cell = false;
  std::int64_t cell_key = 0;
  int passes_seen = 0;
  double last_slip_seen = 0.0;  ///< slip of the last pass over this cell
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

/// The pass bookkeeping of one wheel at one step (docs/product.md §2.2, the rule at the top of
/// this file): follows the wheel into the cell under its centre, recording the pass over the
/// cell it left. Returns true when the wheel entered a cell (track.passes_seen and
/// track.last_slip_seen then hold that cell's history, 0 passes if `count_passes` is false).
bool followWheel(TerrainState& state, WheelTrack& track, double x_m, double y_m, bool count_passes);
/// Records one contact sample of the wheel in its cell (only samples with sinkage > 0 count).
void recordContact(WheelTrack& track, double slip, double sinkage_m);
/// Records the passes of wheels still in a cell.
void finishPasses(TerrainState& state);

/// How a wheel meets the soil in the contact models that take a slip: which way it rolls, its
/// slip with derivatives, its lateral slip, and the near-standstill fades (wheel_soil.hpp).
struct RollingContact {
  bool backward = false;   ///< solved as the mirror image of forward rolling
  double dir = 1.0;        ///< -1 when backward
  SlipWithDerivatives slip;
  double beta = 0.0;       ///< lateral slip v_lat / v_ref
  double travel_factor = 1.0, shear_factor = 1.0;
};
RollingContact rollingContact(const TerrainWheelInput& w, double radius_m, double slip_velocity_floor_m_s);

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
  void finish(TerrainState& state) const { finishPasses(state); }

 private:
  TerrainParams params_;
  GaussLegendreRule rule_;
};

/// The Wong–Reece model as a SoilModel: a TerrainModel and its state.
class WongReeceModel final : public SoilModel {
 public:
  explicit WongReeceModel(const TerrainParams& params) : model_(params), state_(model_.initialState()) {}
  std::string_view name() const override { return "wong-reece"; }
  void step(const WheelInputs& in, WheelOutputs& out) override { model_.step(state_, in, out); }
  void startRun() override { state_ = model_.initialState(); }
  std::size_t storedSoilPoints() const override { return state_.grid.touchedCells(); }

 private:
  TerrainModel model_;
  TerrainState state_;
};

}  // namespace rovercosim::terrain
