// A run's complete, validated configuration: built once from a scenario (JSON against
// idl/scenario.proto) and handed to every component. The same function runs in every process
// of a distributed run, on the canonical scenario JSON the coordinator publishes, so all of
// them derive identical parameters.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "rovercosim/controller/controllers.hpp"
#include "rovercosim/logger/summary.hpp"
#include "rovercosim/plant/plant.hpp"
#include "rovercosim/terrain/make_soil_model.hpp"

namespace rovercosim::runtime {

struct RunSetup {
  std::uint64_t run_id = 0;
  std::string scenario_name;
  std::string scenario_json;   ///< canonical JSON of the validated scenario, defaults filled in
  double dt_s = 0.001;
  double duration_s = 0.0;
  double settle_s = 0.0;       ///< wheels held and actuators off before this time
  std::uint64_t total_steps = 0;
  plant::PlantParams plant;
  terrain::TerrainParams terrain;        ///< soil, wheel, contact, multipass: what every soil model reads
  terrain::SoilModelKind terrain_model = terrain::SoilModelKind::kWongReece;
  terrain::ScmParams scm;                ///< terrain.model "scm"
  std::shared_ptr<const terrain::TableModelParams> table;  ///< terrain.model "table"
  std::string table_file;                ///< where the table came from (absolute), empty: inline text
  bool external_terrain = false;         ///< terrain.mode "external": another process plays the terrain
  std::string scm_load_state, scm_save_state;  ///< soil state files (absolute), empty: none
  controller::ControllerParams controller;
  bool external_controller = false;   ///< commands come from another process
  double command_timeout_s = 0.005;   ///< external controller: wait this long, then hold
  logger::SummaryConfig summary;
};

/// The configuration of the run's soil model (terrain::makeSoilModel).
terrain::SoilModelConfig soilModelConfig(const RunSetup& setup);

/// The terrain model and its parameters, for summary.json ("terrain").
nlohmann::json terrainJson(const RunSetup& setup);

/// Builds the setup from scenario JSON text. `label` names the source in errors; relative
/// file names inside the scenario (a soil file) are resolved against `base_dir`.
/// Throws SchemaError / std::invalid_argument naming the key.
RunSetup setupFromScenarioJson(const std::string& text, const std::string& label,
                               const std::string& base_dir = ".");

/// Reads and builds a scenario file.
RunSetup setupFromScenarioFile(const std::string& path);

/// A run id that is unique enough across hosts and time (time and process id mixed).
std::uint64_t makeRunId();

}  // namespace rovercosim::runtime
