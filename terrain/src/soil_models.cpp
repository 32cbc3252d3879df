#include "rovercosim/terrain/soil_models.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace rovercosim::terrain {

void SoilModel::loadSoil(std::string_view) {
  throw std::invalid_argument("terrain.model = \"" + std::string(name()) + "\" keeps no soil state to load");
}

namespace {
constexpr std::pair<SoilModelKind, std::string_view> kModelNames[] = {
    {SoilModelKind::kWongReece, "wong-reece"}, {SoilModelKind::kScm, "scm"}, {SoilModelKind::kTable, "table"}};
}  // namespace

std::string_view soilModelName(SoilModelKind kind) {
  for (const auto& [k, name] : kModelNames) {
    if (k == kind) return name;
  }
  return "?";
}

SoilModelKind soilModelKind(std::string_view name) {
  for (const auto& [k, n] : kModelNames) {
    if (n == name) return k;
  }
  throw std::invalid_argument("terrain.model = \"" + std::string(name) + "\", allowed: wong-reece, scm, table");
}

std::unique_ptr<SoilModel> makeSoilModel(const SoilModelConfig& c) {
  switch (c.kind) {
    case SoilModelKind::kWongReece: return std::make_unique<WongReeceModel>(c.terrain);
    case SoilModelKind::kScm:
      return std::make_unique<ScmModel>(c.terrain.soil, c.terrain.wheel, c.scm, c.terrain.slip_velocity_floor_m_s, c.dt_s);
    case SoilModelKind::kTable: return std::make_unique<TableModel>(c.table, c.terrain);
  }
  throw std::invalid_argument("makeSoilModel: unknown model");
}

}  // namespace rovercosim::terrain
