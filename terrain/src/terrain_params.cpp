#include "rovercosim/terrain/terrain_params.hpp"

#include <stdexcept>

namespace rovercosim::terrain {

void TerrainParams::validate() const {
  soil.validate();
  wheel.validate();
  contact.validate();
  multipass.validate();
  if (!(cell_size_m > 0.0 && cell_size_m <= 1.0)) {
    throw std::invalid_argument("multipass.cell_size_m is outside the allowed range (0, 1]");
  }
  if (!(slip_velocity_floor_m_s > 0.0 && slip_velocity_floor_m_s <= 1.0)) {
    throw std::invalid_argument("contact.slip_velocity_floor_m_s is outside the allowed range (0, 1]");
  }
}

}  // namespace rovercosim::terrain
