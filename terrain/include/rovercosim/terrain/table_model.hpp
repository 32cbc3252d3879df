// A soil model driven by measured single-wheel data: a table of steady-state rows (slip, load,
// pass, sinkage, drawbar pull, driving torque) as a test rig produces them (or `rovercosim wheel
// --table-out`). For each pass and slip the rows give load, drawbar pull and driving torque as
// functions of sinkage; the model inverts the measurement to forces from the wheel's sinkage
// and slip and interpolates: linearly in sinkage along each measured slip (from zero at zero
// sinkage below the first row; the last segment continued above the last), then linearly in
// slip (clamped to the measured range), at the pass the wheel is on (clamped to the measured
// passes; passes are counted on cells as in the Wong–Reece model). The table has no lateral
// data: the lateral force is a saturating friction law, F_lat = -mu F_n tanh(beta / 0.1).
// docs/terrain.md gives the file format.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rovercosim/terrain/soil_grid.hpp"
#include "rovercosim/terrain/soil_model.hpp"
#include "rovercosim/terrain/terrain_params.hpp"

namespace rovercosim::terrain {

/// One measured steady state of a wheel.
struct WheelTableRow {
  double slip = 0.0;
  double load_N = 0.0;             ///< vertical load = normal force [N], > 0
  int pass = 1;                    ///< 1: fresh soil, 2: the second wheel over it, ...
  double sinkage_m = 0.0;          ///< > 0
  double drawbar_pull_N = 0.0;
  double driving_torque_Nm = 0.0;  ///< torque the wheel is driven with = resisting torque
};

/// The column names of a table file, in the order `writeWheelTable` writes them.
inline constexpr const char* kWheelTableColumns[] = {"slip",       "load_N",         "pass",
                                                     "sinkage_m",  "drawbar_pull_N", "driving_torque_Nm"};

/// Parses table text (CSV: '#' comment lines, a header naming the six columns in any order, one
/// row per line). Throws std::invalid_argument "SOURCE:LINE:COLUMN: ..." for a missing column, a
/// value that is not a finite number, a load or sinkage <= 0, a pass < 1; and naming the pass
/// and slip for a curve with fewer than 2 rows or a sinkage that does not grow with the load,
/// or a pass with fewer than 2 slips.
std::vector<WheelTableRow> parseWheelTable(std::string_view text, const std::string& source);

/// Table text of `rows` with `comment` lines (each prefixed with "# ") on top.
std::string writeWheelTable(const std::vector<WheelTableRow>& rows, const std::vector<std::string>& comment);

/// Parameters of the table model.
struct TableModelParams {
  std::vector<WheelTableRow> rows;  ///< parsed and checked (parseWheelTable)
  double lateral_friction = 0.5;    ///< mu of the lateral law [-], (0, 2]
  void validate() const;
};

class TableModel final : public SoilModel {
 public:
  /// The wheel, contact damping, slip floor, cell size and multipass switch come from `terrain`.
  TableModel(const TableModelParams& table, const TerrainParams& terrain);
  SoilModelKind kind() const override { return SoilModelKind::kTable; }
  void step(const WheelInputs& in, WheelOutputs& out) override;
  void startRun() override { state_ = TerrainState(terrain_.cell_size_m); }
  std::size_t storedSoilPoints() const override { return state_.grid.touchedCells(); }

  /// Forces of the table at (pass, slip, sinkage), with their slip derivatives.
  struct Point {
    double normal_N = 0.0, drawbar_pull_N = 0.0, torque_Nm = 0.0;
    double d_normal_d_slip = 0.0, d_drawbar_d_slip = 0.0, d_torque_d_slip = 0.0;
  };
  Point evaluate(int pass, double slip, double sinkage_m) const;

 private:
  struct Curve {  // one measured slip of one pass, rows by growing sinkage
    double slip = 0.0;
    std::vector<double> sinkage, normal, drawbar, torque;
  };
  struct PassCurves {
    int pass = 1;
    std::vector<Curve> curves;  // by growing slip
  };
  const PassCurves& passCurves(int pass) const;

  std::vector<PassCurves> passes_;  // by growing pass
  double lateral_friction_;
  TerrainParams terrain_;
  TerrainState state_;
};

}  // namespace rovercosim::terrain
