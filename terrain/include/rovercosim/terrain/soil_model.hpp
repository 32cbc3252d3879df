// The soil-model interface of the terrain component: per wheel, from the wheel's state, its
// contact: the wrench and its 4x4 interface Jacobian (what the plant's step is linearly implicit
// in; WheelState and WheelContact are messages/wheel.hpp's). A model owns its soil state.
// Implementations: Wong–Reece with the multipass update (wong_reece_model.hpp), a Soil Contact
// Model on a height-field grid (scm_model.hpp), and a model driven by a measured single-wheel
// table (table_model.hpp); makeSoilModel (make_soil_model.hpp) builds the one a scenario names. docs/terrain.md describes
// them and how to write a terrain process of your own.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "rovercosim/messages/rover.hpp"
#include "rovercosim/messages/wheel.hpp"

namespace rovercosim::terrain {

/// The soil models a scenario can name (its key terrain.model).
enum class SoilModelKind { kWongReece, kScm, kTable };

/// Every model with its name in terrain.model: the one table of them (the scenario schema's
/// choices for the key are checked against it, services/runtime/tests).
inline constexpr std::array<std::pair<SoilModelKind, std::string_view>, 3> kSoilModelNames = {{
    {SoilModelKind::kWongReece, "wong-reece"},
    {SoilModelKind::kScm, "scm"},
    {SoilModelKind::kTable, "table"},
}};

/// The model's name as in the scenario key terrain.model.
constexpr std::string_view soilModelName(SoilModelKind kind) {
  for (const auto& [k, name] : kSoilModelNames) {
    if (k == kind) return name;
  }
  return "?";
}

/// Inverse of soilModelName; throws std::invalid_argument naming the allowed names.
SoilModelKind soilModelKind(std::string_view name);

/// The wheels' states a model reads and the contacts it returns (messages/wheel.hpp), in wheel order.
using WheelInputs = PerWheel<WheelState>;
using WheelOutputs = PerWheel<WheelContact>;

/// A soil model: the wheels' contacts at each step, and the soil state they leave behind.
class SoilModel {
 public:
  virtual ~SoilModel() = default;
  /// Which model this is.
  virtual SoilModelKind kind() const = 0;
  /// Its name in terrain.model ("wong-reece", "scm", "table").
  std::string_view name() const { return soilModelName(kind()); }
  /// Contact wrenches for the wheels' kinematics at one step; updates the soil state.
  virtual void step(const WheelInputs& in, WheelOutputs& out) = 0;
  /// The settling is over and the run starts. Models that count passes forget what the
  /// placing wrote (a creep with held wheels is not a pass); a deformed soil keeps its shape.
  virtual void startRun() {}
  /// The soil state as bytes, for another run to start from (empty: the model keeps none).
  virtual std::string saveSoil() const { return {}; }
  /// Starts from a saved soil state; throws std::invalid_argument when the model keeps none or
  /// the bytes are not one of its states.
  virtual void loadSoil(std::string_view bytes);
  /// Soil nodes or cells the model stores (memory grows with the track, not the field).
  virtual std::size_t storedSoilPoints() const { return 0; }
};

}  // namespace rovercosim::terrain
