// The multipass soil state of the models that count passes (Wong–Reece, table): a sparse grid
// of soil cells over the ground plane, each with its history, and each wheel's track of the cell
// it is in.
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
#include <cstddef>
#include <cstdint>
#include <unordered_map>

#include "rovercosim/messages/rover.hpp"
#include "rovercosim/terrain/soil_params.hpp"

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

}  // namespace rovercosim::terrain
