// The soil models side by side, in one run on one machine: full-rover monolithic steps/s on
// slope-climb-case2 with each model (no recorders), and the SCM grid's memory after a 100 m
// straight run of six wheels (kinematics driven directly, no rover).
// Usage: bench_soil_models [SCENARIO.json] [--distance M]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "rovercosim/runtime/run_setup.hpp"
#include "rovercosim/runtime/runner.hpp"
#include "rovercosim/terrain/scm_model.hpp"

namespace {

double stepsPerSecond(const std::string& path, const char* model) {
  rovercosim::runtime::RunSetup setup = rovercosim::runtime::setupFromScenarioFile(path);
  setup.run_id = 1;
  setup.terrain_model = rovercosim::terrain::soilModelKind(model);
  double best = 0.0;
  for (int rep = 0; rep < 2; ++rep) {
    const auto out = rovercosim::runtime::runMonolithic(setup, {});
    if (!out.completed) {
      std::fprintf(stderr, "%s: run aborted: %s\n", model, out.reason.c_str());
      return 0.0;
    }
    best = std::max(best, static_cast<double>(out.steps) / out.wall_time_s);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = ROVERCOSIM_SCENARIO_DIR "/slope-climb-case2.json";
  double distance_m = 100.0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--distance") == 0 && i + 1 < argc) distance_m = std::stod(argv[++i]);
    else path = argv[i];
  }
  std::printf("# soil models, full rover, monolithic, no recorders: %s\n", path.c_str());
  const double wr = stepsPerSecond(path, "wong-reece");
  const double scm = stepsPerSecond(path, "scm");
  std::printf("wong-reece %.0f steps/s\nscm (10 mm grid) %.0f steps/s (aim >= 2000; ratio to wong-reece %.2f)\n", wr, scm,
              wr > 0.0 ? scm / wr : 0.0);

  // The SCM grid after a straight run: six wheels on two tracks, 1 cm sinkage, 60 % slip.
  const auto p = rovercosim::runtime::setupFromScenarioFile(path);
  rovercosim::terrain::ScmModel model(p.terrain.soil, p.terrain.wheel, p.scm, p.terrain.slip_velocity_floor_m_s, p.dt_s);
  rovercosim::terrain::WheelInputs in{};
  rovercosim::terrain::WheelOutputs out{};
  const double v = 0.07 * 0.4, dt = p.dt_s;  // 60 % slip at 0.4 rad/s
  const double x_offset[3] = {0.45, 0.0, -0.45}, y_offset[2] = {0.4, -0.4};
  const auto t0 = std::chrono::steady_clock::now();
  long steps = 0;
  for (double x = 0.0; x <= distance_m; x += v * dt * 50, ++steps) {  // every 50th step: the grid is the same
    for (int i = 0; i < 6; ++i) {
      in[i] = {.position_x_m = x + x_offset[i / 2], .position_y_m = y_offset[i % 2], .v_lon_m_s = v, .omega_rad_s = 0.4,
               .sinkage_m = 0.01};
    }
    model.step(in, out);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::size_t nodes = model.storedSoilPoints();
  // Per node: key and record in the hash map, plus its bucket pointer (libstdc++ node layout).
  const double bytes = static_cast<double>(nodes) * (sizeof(std::int64_t) + sizeof(rovercosim::terrain::ScmNode) + 2 * sizeof(void*));
  std::printf("scm grid after a %.0f m straight run (%ld contact evaluations in %.1f s): %zu nodes stored, about %.1f MB "
              "(%zu B per node); saved state %.1f MB\n",
              distance_m, steps, wall, nodes, bytes / 1e6,
              sizeof(std::int64_t) + sizeof(rovercosim::terrain::ScmNode) + 2 * sizeof(void*),
              static_cast<double>(model.saveSoil().size()) / 1e6);
  return 0;
}
