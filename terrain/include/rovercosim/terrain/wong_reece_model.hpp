// The Wong–Reece soil model with the multipass update: turns the six wheels' states into contact
// wrenches (with their interface Jacobian) from each wheel's soil (wong_reece_wheel.hpp), and
// records the passes as wheels roll over cells (soil_grid.hpp). WongReeceEngine steps a given
// soil state (its tests step it directly); WongReeceModel is it with its state behind
// the SoilModel interface. Pure library; the terrain node in services/ only converts messages.
#pragma once

#include <array>
#include <cstddef>

#include "rovercosim/messages/rover.hpp"
#include "rovercosim/terrain/quadrature.hpp"
#include "rovercosim/terrain/soil_grid.hpp"
#include "rovercosim/terrain/soil_model.hpp"
#include "rovercosim/terrain/terrain_params.hpp"

namespace rovercosim::terrain {

/// The Wong–Reece engine: constant parameters plus the quadrature rule; stateless (the soil state
/// is the caller's).
class WongReeceEngine {
 public:
  explicit WongReeceEngine(const TerrainParams& params);
  const TerrainParams& params() const { return params_; }
  TerrainState initialState() const { return TerrainState(params_.cell_size_m); }

  /// Contact wrenches for the wheels' kinematics at one step; updates the soil history.
  void step(TerrainState& state, const std::array<WheelState, kWheelCount>& in,
            std::array<WheelContact, kWheelCount>& out) const;

  /// Records the passes of wheels still in a cell (call at the end of a run, optional).
  void finish(TerrainState& state) const { finishPasses(state); }

 private:
  TerrainParams params_;
  GaussLegendreRule rule_;
};

/// The Wong–Reece model as a SoilModel: the engine and its soil state.
class WongReeceModel final : public SoilModel {
 public:
  explicit WongReeceModel(const TerrainParams& params) : model_(params), state_(model_.initialState()) {}
  SoilModelKind kind() const override { return SoilModelKind::kWongReece; }
  void step(const WheelInputs& in, WheelOutputs& out) override { model_.step(state_, in, out); }
  void startRun() override { state_ = model_.initialState(); }
  std::size_t storedSoilPoints() const override { return state_.grid.touchedCells(); }

 private:
  WongReeceEngine model_;
  TerrainState state_;
};

}  // namespace rovercosim::terrain
