#include "rovercosim/runtime/run_setup.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <unistd.h>

#include "rovercosim/controller/polynomial.hpp"
#include "rovercosim/runtime/files.hpp"
#include "rovercosim/runtime/scenario_edit.hpp"
#include "rovercosim/runtime/scenario_json.hpp"
#include "rovercosim/runtime/soil_loader.hpp"
#include "scenario.pb.h"

namespace rovercosim::runtime {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

plant::MassConfig massConfig(const std::string& name) {
  if (name == "front") return plant::MassConfig::kFront;
  if (name == "rear") return plant::MassConfig::kRear;
  if (name == "sliding") return plant::MassConfig::kSlidingPayload;
  return plant::MassConfig::kMiddle;
}

// F_D(F_n) quadratics for the front, middle and rear wheel groups (passes 1, 2, 3 on the same
// track when multipass is on), fitted from the run's own terrain model at the design slip.
std::vector<std::vector<double>> fitGroupCurves(const terrain::TerrainParams& t, double slip) {
  std::vector<double> loads;
  for (double w = 100.0; w <= 450.0 + 1e-9; w += 25.0) loads.push_back(w);
  std::vector<std::vector<double>> curves;
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<double> fd;
    for (const auto& q : terrain::quasiStaticCurve(t.soil, t.multipass, t.multipass_enabled ? pass : 0, t.wheel,
                                                   t.contact, slip, loads)) {
      fd.push_back(q.drawbar_pull_N);
    }
    curves.push_back(controller::fitPolynomial(loads, fd, 2));
  }
  return curves;
}

/// Runs `validate` and prefixes what it throws with `where` (the scenario key it concerns).
template <class Validate> void validated(const std::string& where, Validate&& validate) {
  try {
    validate();
  } catch (const SchemaError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw SchemaError(where + e.what());
  }
}

/// The terrain's parameters; a soil file is absolute by now (resolveScenarioFiles).
terrain::TerrainParams terrainParams(const scenario::Scenario& sc, const std::string& label) {
  terrain::TerrainParams t;
  scenario::SoilChoice choice = sc.soil();
  if (choice.builtin().empty() && choice.file().empty() && !choice.has_custom()) choice.set_builtin("A");
  validated(label + ".soil: ", [&] { t.soil = soilFromChoice(choice, label + ".soil"); });
  t.wheel = {0.175, 0.15};
  t.contact.c1 = sc.contact().c1();
  t.contact.c2 = sc.contact().c2();
  t.contact.theta_m_slip_limit = sc.contact().theta_m_slip_limit();
  t.contact.rebound_ratio = sc.contact().rebound_ratio();
  t.contact.sinkage_damping_Ns_m = sc.contact().sinkage_damping_ns_m();
  t.contact.quadrature_points = sc.contact().quadrature_points();
  t.slip_velocity_floor_m_s = sc.contact().slip_velocity_floor_m_s();
  t.multipass_enabled = !sc.multipass().has_enabled() || sc.multipass().enabled();
  t.multipass.k1 = sc.multipass().k1();
  t.multipass.k2 = sc.multipass().k2();
  t.multipass.k3 = sc.multipass().k3();
  t.multipass.update_moduli = !sc.multipass().has_update_moduli() || sc.multipass().update_moduli();
  t.cell_size_m = sc.multipass().cell_size_m();
  validated(label + ".", [&] { t.validate(); });
  return t;
}

void applyGeometry(const scenario::RoverGeometry& g, plant::RoverParams& r) {
  const auto set = [](bool has, double value, double& field) {
    if (has) field = value;
  };
  set(g.has_front_wheel_x_m(), g.front_wheel_x_m(), r.front_wheel_x_m);
  set(g.has_middle_wheel_x_m(), g.middle_wheel_x_m(), r.middle_wheel_x_m);
  set(g.has_rear_wheel_x_m(), g.rear_wheel_x_m(), r.rear_wheel_x_m);
  set(g.has_side_pivot_x_m(), g.side_pivot_x_m(), r.side_pivot_x_m);
  set(g.has_side_pivot_height_m(), g.side_pivot_height_m(), r.side_pivot_height_m);
  set(g.has_rear_pivot_height_m(), g.rear_pivot_height_m(), r.rear_pivot_height_m);
  set(g.has_com_x_m(), g.com_x_m(), r.com_x_m);
  set(g.has_com_height_m(), g.com_height_m(), r.com_height_m);
  set(g.has_front_attachment_x_m(), g.front_attachment_x_m(), r.front_attachment_x_m);
  set(g.has_front_attachment_height_m(), g.front_attachment_height_m(), r.front_attachment_height_m);
  set(g.has_side_bogie_com_x_m(), g.side_bogie_com_x_m(), r.side_bogie_com_x_m);
  if (g.has_front_attachment_mount()) {
    r.front_attachment_mount =
        g.front_attachment_mount() == "side-bogies" ? plant::FrontMount::kSideBogies : plant::FrontMount::kBody;
  }
}

plant::PlantParams plantParams(const scenario::Scenario& sc, const std::string& label) {
  plant::PlantParams p;
  p.slope_rad = sc.slope_deg() * kDeg;
  p.rover.mass_config = massConfig(sc.rover().mass_config());
  p.rover.movable_mass_kg = sc.rover().movable_mass_kg();
  if (sc.rover().has_body_mass_kg()) {
    throw SchemaError(label + ".rover.body_mass_kg: not supported yet (set movable_mass_kg)");
  }
  p.rover.payload_initial_x_m = sc.rover().payload_position_m();
  applyGeometry(sc.rover().geometry(), p.rover);
  p.motor.torque_limit_Nm = sc.rover().wheel_torque_limit_nm();
  p.bogie.torque_limit_Nm = sc.rover().bogie_torque_limit_nm();
  p.bogie.time_constant_s = sc.rover().bogie_actuator_lag_s();
  p.winch.enabled = sc.winch().enabled();
  p.winch.speed_m_s = sc.winch().speed_m_s();
  p.noise.enabled = sc.sensors().force_sigma_n() > 0.0 || sc.sensors().force_bias_n() != 0.0;
  p.noise.seed = sc.sensors().seed();
  p.noise.force_std_N = sc.sensors().force_sigma_n();
  p.noise.force_bias_N = sc.sensors().force_bias_n();
  validated(label + ".rover: ", [&] { p.validate(); });
  return p;
}

/// Controller parameters; the optimal controller's curves come from the run's own terrain.
void controllerParams(const scenario::Scenario& sc, const std::string& label, RunSetup& s) {
  const auto& c = sc.controller();
  s.external_controller = c.mode() == "external";
  s.command_timeout_s = c.command_timeout_s();
  controller::ControllerParams& cp = s.controller;
  cp.mode = s.external_controller ? "passive" : c.mode();
  cp.step_s = s.dt_s;
  cp.wheel_speed_rad_s = sc.rover().wheel_speed_rad_s();
  cp.torque_limit_Nm = c.torque_limit_nm();
  cp.torque_rate_limit_Nm_s = c.rate_limit_nm_s();
  cp.payload_position_m = sc.rover().payload_position_m();
  cp.feedback.kp_Nm_per_N = c.kp_nm_per_n();
  cp.feedback.ki_Nm_per_N_s = c.ki_nm_per_ns();
  for (const auto& step : c.schedule()) cp.schedule.push_back({step.time_s(), step.torque_nm()});
  if (cp.mode == "optimal") {
    const plant::PlantParams& p = s.plant;
    const double rolling = 0.175 * cp.wheel_speed_rad_s;
    const double slip = p.winch.enabled && rolling > 0.0 ? 1.0 - p.winch.speed_m_s / rolling : 0.5;
    cp.optimal.drawbar_pull_curves = fitGroupCurves(s.terrain, slip);
    cp.optimal.total_load_N = p.rover.totalMassKg() * p.gravity_m_s2 * std::cos(p.slope_rad);
  }
  validated(label + ".", [&] { controller::validateControllerParams(cp); });
}

/// File paths of the soil and terrain blocks made absolute (against the scenario's folder) and
/// the table's text read in, before the canonical JSON is taken: every process of a distributed
/// run then reads the same files, the table travels with the scenario, and the scenario a
/// recording carries (`telemetry scenario`) runs again from any folder.
void resolveScenarioFiles(scenario::Scenario& sc, const std::string& label, const std::string& base_dir) {
  resolveFileKeys(sc, base_dir);
  scenario::Terrain& t = *sc.mutable_terrain();
  const bool table = t.model() == terrain::soilModelName(terrain::SoilModelKind::kTable);
  if ((table || !t.table().file().empty()) && t.table().text().empty()) {
    if (t.table().file().empty()) throw SchemaError(label + ".terrain.table.file: required key is missing (the table file)");
    try {
      t.mutable_table()->set_text(readTextFile(t.table().file()));
    } catch (const std::exception& e) {
      throw SchemaError(label + ".terrain.table.file: " + e.what());
    }
  }
}

/// The soil model and its own parameters.
void terrainModelParams(const scenario::Scenario& sc, const std::string& label, RunSetup& s) {
  const scenario::Terrain& t = sc.terrain();
  s.terrain_model = terrain::soilModelKind(t.model());
  s.external_terrain = t.mode() == "external";
  s.scm.grid_spacing_m = t.scm().grid_spacing_m();
  s.scm.elastic_modulus_Pa_m = t.scm().elastic_modulus_pa_m();
  s.scm.damping_Pa_s_m = t.scm().damping_pa_s_m();
  s.scm_load_state = t.scm().load_state();
  s.scm_save_state = t.scm().save_state();
  validated(label + ".", [&] { s.scm.validate(); });
  if (s.terrain_model == terrain::SoilModelKind::kScm && !s.scm_load_state.empty() &&
      !std::filesystem::is_regular_file(s.scm_load_state)) {
    throw SchemaError(label + ".terrain.scm.load_state: no such file: " + s.scm_load_state);
  }
  if (s.terrain_model == terrain::SoilModelKind::kScm && !s.scm_save_state.empty() &&
      !std::filesystem::is_directory(std::filesystem::path(s.scm_save_state).parent_path())) {
    throw SchemaError(label + ".terrain.scm.save_state: no such folder for " + s.scm_save_state);
  }
  if (s.terrain_model != terrain::SoilModelKind::kTable) return;
  auto table = std::make_shared<terrain::TableModelParams>();
  const std::string source = t.table().file().empty() ? label + ".terrain.table.text" : t.table().file();
  validated("", [&] { table->rows = terrain::parseWheelTable(t.table().text(), source); });
  table->lateral_friction = t.table().lateral_friction();
  validated(label + ".", [&] { table->validate(); });
  s.table = table;
  s.table_file = t.table().file();
}

/// The times at which the scenario changes an input the steady state depends on: the steps of a
/// torque schedule after its start (key, time).
std::vector<std::pair<std::string, double>> inputChanges(const scenario::Scenario& sc, double duration_s) {
  std::vector<std::pair<std::string, double>> changes;
  if (sc.controller().mode() != "schedule") return changes;
  for (int i = 0; i < sc.controller().schedule_size(); ++i) {
    const double t = sc.controller().schedule(i).time_s();
    if (t > 0.0 && t < duration_s) changes.emplace_back("controller.schedule." + std::to_string(i), t);
  }
  return changes;  // in time order: the controller's validation requires increasing schedule times
}

std::string seconds(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", v);
  return buf;
}

/// A window measures something: it lies inside the run, holds at least one step and, unless the
/// scenario says inputs may change, spans no input change. `key` names it in errors.
void checkWindow(const std::string& key, double start_s, double end_s, const RunSetup& s,
                 const std::vector<std::pair<std::string, double>>& changes, bool inputs_may_change) {
  if (!(start_s < end_s)) {
    throw SchemaError(key + ": start_s (" + seconds(start_s) + ") must be smaller than end_s (" + seconds(end_s) + ")");
  }
  if (end_s > s.duration_s + 0.5 * s.dt_s) {
    throw SchemaError(key + ".end_s: " + seconds(end_s) + " is past the end of the run (duration_s = " +
                      seconds(s.duration_s) + "): the window would be empty or short");
  }
  if (end_s - start_s < s.dt_s) {
    throw SchemaError(key + ": shorter than one step (dt_s = " + seconds(s.dt_s) + ")");
  }
  if (inputs_may_change) return;
  for (const auto& [what, t] : changes) {
    if (start_s < t && t < end_s) {
      throw SchemaError(key + ": spans an input change (" + what + " at " + seconds(t) +
                        "); split it at the change, or set steady_state.inputs_may_change = true");
    }
  }
}

/// Steady-state windows: the main one (by default the last 40 % of the driving time, not before
/// the last input change) and the further named ones.
logger::SummaryConfig summaryConfig(const scenario::Scenario& sc, const std::string& label, const RunSetup& s) {
  const scenario::SteadyState& ss = sc.steady_state();
  const auto changes = inputChanges(sc, s.duration_s);
  const bool may_change = ss.inputs_may_change();
  const double last_change = changes.empty() ? 0.0 : changes.back().second;
  logger::SummaryConfig c;
  c.dt_s = s.dt_s;
  c.wheel_radius_m = s.terrain.wheel.radius_m;
  c.steady_end_s = ss.has_end_s() ? ss.end_s() : s.duration_s;
  c.steady_start_s = ss.has_start_s() ? ss.start_s()
                                      : std::max(s.duration_s - 0.4 * (s.duration_s - s.settle_s), last_change);
  const std::string key = label + ".steady_state";
  if (!may_change && c.steady_start_s < last_change) {
    throw SchemaError(key + ".start_s: " + seconds(c.steady_start_s) + " is before the last input change (" +
                      changes.back().first + " at " + seconds(last_change) +
                      "): the main window measures the final input; put earlier levels under steady_state.windows, "
                      "or set steady_state.inputs_may_change = true");
  }
  checkWindow(key, c.steady_start_s, c.steady_end_s, s, changes, may_change);
  for (int i = 0; i < ss.windows_size(); ++i) {
    const scenario::SteadyWindow& w = ss.windows(i);
    const std::string wkey = key + ".windows[" + std::to_string(i) + "]";
    if (w.name().empty()) throw SchemaError(wkey + ".name: must not be empty");
    for (const auto& other : c.windows) {
      if (other.name == w.name()) throw SchemaError(wkey + ".name: \"" + w.name() + "\" is used twice");
    }
    checkWindow(wkey, w.start_s(), w.end_s(), s, changes, may_change);
    c.windows.push_back({w.name(), w.start_s(), w.end_s()});
  }
  return c;
}

}  // namespace

RunSetup setupFromScenarioJson(const std::string& text, const std::string& label,
                               const std::string& base_dir) {
  scenario::Scenario sc;
  messageFromJsonText(text, sc, label);
  resolveScenarioFiles(sc, label, base_dir);
  RunSetup s;
  s.scenario_name = sc.name().empty() ? "unnamed" : sc.name();
  s.scenario_json = messageToJson(sc).dump();
  s.dt_s = sc.dt_s();
  s.duration_s = sc.duration_s();
  s.settle_s = sc.settle_s();
  if (s.settle_s >= s.duration_s) {
    throw SchemaError(label + ".settle_s: " + std::to_string(s.settle_s) +
                      " must be smaller than duration_s = " + std::to_string(s.duration_s));
  }
  s.total_steps = static_cast<std::uint64_t>(std::llround(s.duration_s / s.dt_s));
  s.terrain = terrainParams(sc, label);
  terrainModelParams(sc, label, s);
  s.plant = plantParams(sc, label);
  controllerParams(sc, label, s);
  s.summary = summaryConfig(sc, label, s);
  return s;
}

terrain::SoilModelConfig soilModelConfig(const RunSetup& s) {
  terrain::SoilModelConfig c;
  c.kind = s.terrain_model;
  c.terrain = s.terrain;
  c.scm = s.scm;
  if (s.table) c.table = *s.table;
  c.dt_s = s.dt_s;
  return c;
}

nlohmann::json terrainJson(const RunSetup& s) {
  // An external terrain brings its own model: the built-in model's keys did not run.
  if (s.external_terrain) return {{"model", "external"}, {"mode", "external"}};
  nlohmann::json j{{"model", std::string(terrain::soilModelName(s.terrain_model))},
                   {"mode", "builtin"},
                   {"soil", s.terrain.soil.name}};
  switch (s.terrain_model) {
    case terrain::SoilModelKind::kWongReece:
      j["wong_reece"] = {{"c1", s.terrain.contact.c1}, {"c2", s.terrain.contact.c2},
                         {"multipass", s.terrain.multipass_enabled}, {"cell_size_m", s.terrain.cell_size_m}};
      break;
    case terrain::SoilModelKind::kScm:
      j["scm"] = {{"grid_spacing_m", s.scm.grid_spacing_m}, {"elastic_modulus_Pa_m", s.scm.elastic_modulus_Pa_m},
                  {"damping_Pa_s_m", s.scm.damping_Pa_s_m}, {"load_state", s.scm_load_state},
                  {"save_state", s.scm_save_state}};
      break;
    case terrain::SoilModelKind::kTable:
      j["table"] = {{"file", s.table_file},
                    {"rows", s.table ? s.table->rows.size() : 0},
                    {"lateral_friction", s.table ? s.table->lateral_friction : 0.0}};
      break;
  }
  return j;
}

RunSetup setupFromScenarioFile(const std::string& path) {
  const std::string base = std::filesystem::path(path).parent_path().string();
  return setupFromScenarioJson(readTextFile(path), "scenario", base.empty() ? "." : base);
}

std::uint64_t makeRunId() {
  const auto now = static_cast<std::uint64_t>(
      std::chrono::system_clock::now().time_since_epoch().count());
  std::uint64_t x = now ^ (static_cast<std::uint64_t>(::getpid()) << 40);
  x ^= x >> 33;  // splitmix-style mixing
  x *= 0xff51afd7ed558ccdULL;
  x ^= x >> 33;
  return x == 0 ? 1 : x;
}

}  // namespace rovercosim::runtime
