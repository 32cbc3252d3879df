#include "rovercosim/runtime/soil_loader.hpp"

#include <filesystem>
#include <numbers>

#include "rovercosim/runtime/files.hpp"
#include "rovercosim/runtime/scenario_json.hpp"
#include "scenario.pb.h"

namespace rovercosim::runtime {

terrain::SoilParams soilFromMessage(const scenario::Soil& soil, const std::string& fallback_name) {
  terrain::SoilParams p;
  p.name = soil.name().empty() ? fallback_name : soil.name();
  p.n = soil.n();
  p.cohesion_Pa = soil.c_pa();
  p.friction_angle_rad = soil.phi_deg() * std::numbers::pi / 180.0;
  p.k_c = soil.k_c();
  p.k_phi = soil.k_phi();
  p.shear_modulus_m = soil.k_m();
  p.validate();
  return p;
}

terrain::SoilParams loadSoil(const std::string& name_or_file) {
  for (const auto& name : terrain::builtinSoilNames()) {
    if (name == name_or_file) return terrain::builtinSoil(name);
  }
  if (!std::filesystem::is_regular_file(name_or_file)) {
    return terrain::builtinSoil(name_or_file);  // throws "unknown soil ... (known: ...)"
  }
  scenario::Soil soil;
  messageFromJsonText(readTextFile(name_or_file), soil, "soil");
  return soilFromMessage(soil, std::filesystem::path(name_or_file).stem().string());
}

terrain::SoilParams soilFromChoice(const scenario::SoilChoice& choice, const std::string& path) {
  const int chosen = !choice.builtin().empty() + !choice.file().empty() + choice.has_custom();
  if (chosen != 1) {
    throw SchemaError(path + ": give exactly one of builtin, file, custom");
  }
  if (!choice.builtin().empty()) return terrain::builtinSoil(choice.builtin());
  if (!choice.file().empty()) return loadSoil(choice.file());
  return soilFromMessage(choice.custom(), "custom");
}

}  // namespace rovercosim::runtime
