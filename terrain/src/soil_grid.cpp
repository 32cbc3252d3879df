#include "rovercosim/terrain/soil_grid.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rovercosim::terrain {

SoilGrid::SoilGrid(double cell_size_m) : cell_size_m_(cell_size_m) {
  if (!(cell_size_m > 0.0 && cell_size_m <= 1.0)) {
    std::ostringstream msg;
    msg << "multipass.cell_size_m = " << cell_size_m << " is outside the allowed range (0, 1]";
    throw std::invalid_argument(msg.str());
  }
}

std::int64_t SoilGrid::keyAt(double x_m, double y_m) const {
  // 32 bits per axis: +/- 2^31 cells, i.e. +/- 1e8 m at 5 cm cells.
  const auto ix = static_cast<std::int64_t>(std::floor(x_m / cell_size_m_));
  const auto iy = static_cast<std::int64_t>(std::floor(y_m / cell_size_m_));
  return (ix << 32) ^ (iy & 0xffffffffLL);
}

const SoilCell* SoilGrid::find(std::int64_t key) const {
  const auto it = cells_.find(key);
  return it == cells_.end() ? nullptr : &it->second;
}

SoilCell SoilGrid::cellAt(double x_m, double y_m) const {
  const SoilCell* c = find(keyAt(x_m, y_m));
  return c ? *c : SoilCell{};
}

namespace {

/// The wheel leaves its cell: one more pass on it, if the wheel touched the soil there.
void leaveCell(TerrainState& state, WheelTrack& track) {
  if (track.in_cell && track.contact_samples > 0) {
    SoilCell& cell = state.grid.at(track.cell_key);
    cell.passes += 1;
    cell.last_slip = track.slip_sum / track.contact_samples;
    cell.max_sinkage_m = std::max(cell.max_sinkage_m, track.max_sinkage_m);
  }
  track.in_cell = false;
}

}  // namespace

bool followWheel(TerrainState& state, WheelTrack& track, double x_m, double y_m, bool count_passes) {
  const std::int64_t key = state.grid.keyAt(x_m, y_m);
  if (track.in_cell && key == track.cell_key) return false;
  leaveCell(state, track);
  const SoilCell* cell = state.grid.find(key);
  track.in_cell = true;
  track.cell_key = key;
  track.passes_seen = count_passes && cell ? cell->passes : 0;
  track.last_slip_seen = track.passes_seen > 0 ? cell->last_slip : 0.0;
  track.slip_sum = 0.0;
  track.contact_samples = 0;
  track.max_sinkage_m = 0.0;
  return true;
}

void recordContact(WheelTrack& track, double slip, double sinkage_m) {
  if (sinkage_m > 0.0) {
    track.slip_sum += slip;
    track.contact_samples += 1;
    track.max_sinkage_m = std::max(track.max_sinkage_m, sinkage_m);
  }
}

void finishPasses(TerrainState& state) {
  for (auto& track : state.tracks) leaveCell(state, track);
}

}  // namespace rovercosim::terrain
