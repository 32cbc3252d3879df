// Soil parameter sets from a built-in name or a JSON file (validated against idl/scenario.proto).
#pragma once

#include <string>

#include "rovercosim/terrain/soil_params.hpp"

namespace rovercosim::scenario { class Soil; class SoilChoice; }

namespace rovercosim::runtime {

/// Converts a validated scenario::Soil message to model parameters (degrees -> radians).
terrain::SoilParams soilFromMessage(const scenario::Soil& soil, const std::string& fallback_name);

/// A built-in soil ("A", "B", "table2-case1".., "table8") or, if `name_or_file` is not one, a
/// JSON file holding a Soil object. Throws SchemaError / std::invalid_argument naming the key
/// or listing the known soils.
terrain::SoilParams loadSoil(const std::string& name_or_file);

/// The soil a scenario's "soil" block selects (exactly one of builtin, file, custom).
terrain::SoilParams soilFromChoice(const scenario::SoilChoice& choice, const std::string& path);

}  // namespace rovercosim::runtime
