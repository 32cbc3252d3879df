// Issue-3 acceptance tests of the rover plant inside the real monolithic co-simulation (plant +
// terrain + controller through runtime::runMonolithic). Every expected value is computed here
// from the run's own parameters (RoverParams, winch, controller), never copied from an output,
// so the tests follow the calibration: statics and bogie torque against a hand moment balance
// written in this file, the drawbar-pull slip from ω and v_t, multipass from the wheel
// positions, the torque-step pattern of the study's section 5.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "rovercosim/plant/plant.hpp"
#include "rovercosim/runtime/runner.hpp"

namespace rovercosim::plant_acceptance {
namespace {

constexpr int kFL = 0, kFR = 1, kML = 2, kMR = 3, kRL = 4, kRR = 5;
constexpr int kStarboard = 0, kPort = 1;
using Wheels = std::array<double, 6>;

/// One step of a run, reduced to what the checks read (ground frame, SI units).
struct Sample {
  double time_s = 0.0;          ///< t_k
  Wheels normal_N{};            ///< terrain normal force (what summary.json averages)
  Wheels lon_N{};               ///< terrain drawbar pull per wheel
  Wheels omega_rad_s{};         ///< absolute wheel spin
  Wheels slip{};                ///< slip the terrain used
  Wheels x_m{}, y_m{};          ///< wheel centre on the ground plane
  std::array<int, 6> passes{};  ///< previous passes on the cell each wheel reads
  std::array<double, 3> body_position_m{}, body_velocity_m_s{};
  std::array<double, 3> bogie_torque_Nm{};  ///< actual (lagged) torques: starboard, port, rear
  double winch_tension_N = 0.0;
};

/// Keeps every step of a run in memory.
class RecordingSink final : public logger::StepSink {
 public:
  explicit RecordingSink(std::vector<Sample>& out) : out_(out) {}
  void onStep(const logger::StepRecord& r) override {
    Sample s;
    s.time_s = r.kinematics.time_s;
    s.normal_N = r.contacts.force_normal_N;
    s.lon_N = r.contacts.force_lon_N;
    s.omega_rad_s = r.kinematics.omega_rad_s;
    s.slip = r.contacts.slip;
    s.x_m = r.kinematics.position_x_m;
    s.y_m = r.kinematics.position_y_m;
    for (int w = 0; w < 6; ++w) s.passes[w] = r.contacts.passes[w];
    s.body_position_m = r.sensors.body_position_m;
    s.body_velocity_m_s = r.sensors.body_velocity_m_s;
    s.bogie_torque_Nm = r.sensors.bogie_torque_Nm;
    s.winch_tension_N = r.sensors.winch_tension_N;
    out_.push_back(s);
  }

 private:
  std::vector<Sample>& out_;
};

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Scenario file → run setup, optionally edited as JSON first (keys of idl/scenario.proto).
runtime::RunSetup loadSetup(const std::string& path, const std::function<void(nlohmann::json&)>& edit = {}) {
  nlohmann::json j = nlohmann::json::parse(readFile(path));
  if (edit) edit(j);
  return runtime::setupFromScenarioJson(j.dump(), path, ".");
}

std::string ownScenario(const char* name) { return std::string(PLANT_ACCEPTANCE_DIR) + "/" + name; }
std::string projectScenario(const char* name) { return std::string(ROVERCOSIM_SCENARIO_DIR) + "/" + name; }

/// Runs the scenario monolithically and returns every step.
std::vector<Sample> runScenario(const runtime::RunSetup& setup) {
  std::vector<Sample> samples;
  samples.reserve(setup.total_steps);
  runtime::RunOptions options;
  options.sinks.push_back(std::make_unique<RecordingSink>(samples));
  const runtime::RunOutcome outcome = runtime::runMonolithic(setup, std::move(options));
  EXPECT_TRUE(outcome.completed) << outcome.failed_node << ": " << outcome.reason;
  EXPECT_EQ(samples.size(), setup.total_steps);
  return samples;
}

/// Samples with t in [t0_s, t1_s] (half a step of margin); fails the test when there are none.
std::vector<const Sample*> window(const std::vector<Sample>& samples, double t0_s, double t1_s, double dt_s) {
  std::vector<const Sample*> out;
  for (const Sample& s : samples) {
    if (s.time_s + 0.5 * dt_s >= t0_s && s.time_s - 0.5 * dt_s <= t1_s) out.push_back(&s);
  }
  EXPECT_FALSE(out.empty()) << "no samples in [" << t0_s << ", " << t1_s << "] s";
  return out;
}

/// Mean of a per-wheel quantity over a window.
Wheels meanWheels(const std::vector<const Sample*>& win, const std::function<const Wheels&(const Sample&)>& get) {
  Wheels m{};
  for (const Sample* s : win) {
    for (int w = 0; w < 6; ++w) m[w] += get(*s)[w];
  }
  for (double& v : m) v /= static_cast<double>(std::max<std::size_t>(win.size(), 1));
  return m;
}

/// Mean of a scalar over a window.
double meanOf(const std::vector<const Sample*>& win, const std::function<double(const Sample&)>& get) {
  double m = 0.0;
  for (const Sample* s : win) m += get(*s);
  return m / static_cast<double>(std::max<std::size_t>(win.size(), 1));
}

double sum(const Wheels& a) {
  double s = 0.0;
  for (double v : a) s += v;
  return s;
}

/// η of six normal forces, population form (divide by p, study eq. 5).
double dispersion(const Wheels& n) {
  const double mean = sum(n) / 6.0;
  double ss = 0.0;
  for (double v : n) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / 6.0);
}

/// Largest body speed over a window (m/s): "at rest" means this is small.
double maxBodySpeed(const std::vector<const Sample*>& win) {
  double v = 0.0;
  for (const Sample* s : win) {
    v = std::max(v, std::hypot(s->body_velocity_m_s[0], s->body_velocity_m_s[1], s->body_velocity_m_s[2]));
  }
  return v;
}

/// Per-wheel normal loads of the symmetric rover at rest (N): one front, middle and rear wheel.
struct AxleLoads {
  double front_N = 0.0;
  double middle_N = 0.0;
  double rear_N = 0.0;
};

/// Layout x of the whole-rover CoM for the configured movable masses (m each). com_x_m is the
/// CoM with the two reference masses in Middle config (one at the front attachment, one at the
/// rear one = rear pivot); the scenario's masses replace those two, wherever they sit.
double comX(const plant::RoverParams& r, double payload_x_m) {
  const double m = r.movable_mass_kg;
  const double m_ref = plant::kReferenceMovableMassKg;
  const double reference_moment = m_ref * (r.front_attachment_x_m + r.rear_wheel_x_m);
  double moment = m * (r.front_attachment_x_m + r.rear_wheel_x_m);
  switch (r.mass_config) {
    case plant::MassConfig::kFront: moment = 2.0 * m * r.front_attachment_x_m; break;
    case plant::MassConfig::kMiddle: break;
    case plant::MassConfig::kRear: moment = 2.0 * m * r.rear_wheel_x_m; break;
    case plant::MassConfig::kSlidingPayload:
      moment = 2.0 * m * std::clamp(payload_x_m, r.payload_min_x_m, r.payload_max_x_m);
      break;
  }
  const double reference_total = r.base_mass_kg + 2.0 * m_ref;
  return (reference_total * r.com_x_m - reference_moment + moment) / r.totalMassKg();
}

/// Front-attachment mass one side bogie carries (kg): half of what sits at the front
/// attachment when the side bogies carry it, none when the body does.
double bogieFrontMass(const plant::RoverParams& r) {
  if (r.front_attachment_mount != plant::FrontMount::kSideBogies) return 0.0;
  switch (r.mass_config) {
    case plant::MassConfig::kFront: return r.movable_mass_kg;
    case plant::MassConfig::kMiddle: return 0.5 * r.movable_mass_kg;
    default: return 0.0;
  }
}

/// Hand statics on flat ground, written independently of plant::staticNormalForces: planar
/// (the rover is symmetric, the rear bogie rolls freely so its wheels share its load), three
/// unknowns per side (N_f, N_m, N_r) from three balances:
///  (1) vertical, whole rover:        2 (N_f + N_m + N_r) = W
///  (2) moments, whole rover, about the rear wheels' line (the bogie torques are internal):
///      2 N_f (x_f − x_r) + 2 N_m (x_m − x_r) = W (x_c − x_r)
///  (3) moments, one side bogie with its two wheels, about its pivot (+T = nose-down presses
///      the front wheel, study notes: ∂N_f/∂T = 1/L_b at constant pivot load):
///      N_f (x_f − x_p) + N_m (x_m − x_p) = T + g [m_w (x_f − x_p) + m_w (x_m − x_p) + m_sb (x_sb − x_p)
///                                               + m_a (x_a − x_p)]
///      with m_a the front-attachment mass the bogie carries (bogieFrontMass) at x_a.
/// Normal forces act at the wheel centres' layout x; the small pitch of body and bogies under
/// sinkage is neglected (it moves the lever arms by < 1 mm).
AxleLoads handStatics(const plant::PlantParams& p, double side_torque_Nm, double payload_x_m) {
  const plant::RoverParams& r = p.rover;
  const double g = p.gravity_m_s2;
  const double W = r.totalMassKg() * g;
  const double xf = r.front_wheel_x_m, xm = r.middle_wheel_x_m, xr = r.rear_wheel_x_m, xp = r.side_pivot_x_m;
  Eigen::Matrix3d A;
  Eigen::Vector3d b;
  A << 2.0, 2.0, 2.0,
       2.0 * (xf - xr), 2.0 * (xm - xr), 0.0,
       xf - xp, xm - xp, 0.0;
  b << W, W * (comX(r, payload_x_m) - xr),
      side_torque_Nm + g * (r.wheel_mass_kg * ((xf - xp) + (xm - xp)) + r.side_bogie_mass_kg * (r.side_bogie_com_x_m - xp) +
                            bogieFrontMass(r) * (r.front_attachment_x_m - xp));
  const Eigen::Vector3d n = A.fullPivLu().solve(b);
  return {n(0), n(1), n(2)};
}

/// Mean of the left/right pair per axle.
AxleLoads axles(const Wheels& n) {
  return {0.5 * (n[kFL] + n[kFR]), 0.5 * (n[kML] + n[kMR]), 0.5 * (n[kRL] + n[kRR])};
}

/// First non-zero torque step of a schedule (time, torque).
controller::TorqueStep firstTorqueStep(const runtime::RunSetup& setup) {
  for (const auto& s : setup.controller.schedule) {
    if (s.torque_Nm != 0.0) return s;
  }
  ADD_FAILURE() << "scenario has no non-zero torque step";
  return {};
}

void expectWithin(double measured, double expected, double rel_tol, const std::string& what) {
  EXPECT_LE(std::abs(measured - expected), rel_tol * std::abs(expected))
      << what << ": measured " << measured << ", expected " << expected << " (±" << rel_tol * 100.0 << " %)";
}

// ---------------------------------------------------------------------------------------------
// 1. Statics: wheels held on flat soil A, after settling.

TEST(PlantAcceptance, StaticsHeldOnFlatSoilMatchesWeightAndHandStatics) {
  const runtime::RunSetup setup = loadSetup(ownScenario("held-flat.json"));
  ASSERT_EQ(setup.plant.slope_rad, 0.0);
  ASSERT_EQ(setup.controller.wheel_speed_rad_s, 0.0) << "wheels must be held";
  const controller::TorqueStep step = firstTorqueStep(setup);
  ASSERT_GT(step.time_s, setup.settle_s + 0.5);
  const std::vector<Sample> samples = runScenario(setup);
  const auto win = window(samples, step.time_s - 0.5, step.time_s - setup.dt_s, setup.dt_s);

  EXPECT_LT(maxBodySpeed(win), 1e-3) << "not at rest in the statics window";
  const Wheels n = meanWheels(win, [](const Sample& s) -> const Wheels& { return s.normal_N; });
  const double W = setup.plant.rover.totalMassKg() * setup.plant.gravity_m_s2;
  std::printf("statics held: N = FL %.2f FR %.2f ML %.2f MR %.2f RL %.2f RR %.2f, sum %.2f, weight %.2f N\n", n[0],
              n[1], n[2], n[3], n[4], n[5], sum(n), W);
  EXPECT_LE(std::abs(sum(n) - W), 0.005 * W) << "sum of normal forces " << sum(n) << " N vs weight " << W << " N";

  const double payload = setup.plant.rover.payload_initial_x_m;
  const AxleLoads hand = handStatics(setup.plant, 0.0, payload);
  std::printf("hand statics: front %.2f middle %.2f rear %.2f N\n", hand.front_N, hand.middle_N, hand.rear_N);
  for (int w : {kFL, kFR}) expectWithin(n[w], hand.front_N, 0.02, "front wheel " + std::to_string(w));
  for (int w : {kML, kMR}) expectWithin(n[w], hand.middle_N, 0.02, "middle wheel " + std::to_string(w));
  for (int w : {kRL, kRR}) expectWithin(n[w], hand.rear_N, 0.02, "rear wheel " + std::to_string(w));

  // The plant's own hand statics solves a different set of balances (rigid rest about the rear
  // wheels, body CoM solved from the parameters); for the same geometry both are exact.
  const plant::PlantModel model(setup.plant);
  const auto lib = plant::staticNormalForces(model, 0.0, payload);
  std::printf("plant::staticNormalForces: front %.2f middle %.2f rear %.2f N\n", lib[kFL], lib[kML], lib[kRL]);
  EXPECT_NEAR(lib[kFL], hand.front_N, 1e-6 * W);
  EXPECT_NEAR(lib[kML], hand.middle_N, 1e-6 * W);
  EXPECT_NEAR(lib[kRL], hand.rear_N, 1e-6 * W);
}

// ---------------------------------------------------------------------------------------------
// 2a. Bogie torque: a nose-down step on both side bogies, wheels held.

TEST(PlantAcceptance, BogieTorqueMovesLoadFromMiddleToFrontAsGeometryPredicts) {
  const runtime::RunSetup setup = loadSetup(ownScenario("held-flat.json"));
  ASSERT_EQ(setup.plant.slope_rad, 0.0);
  const controller::TorqueStep step = firstTorqueStep(setup);
  ASSERT_LT(std::abs(step.torque_Nm), setup.plant.bogie.torque_limit_Nm) << "the step must not saturate";
  ASSERT_GT(setup.duration_s - step.time_s, 1.0);
  const std::vector<Sample> samples = runScenario(setup);
  const auto before = window(samples, step.time_s - 0.5, step.time_s - setup.dt_s, setup.dt_s);
  const auto after = window(samples, setup.duration_s - 0.5, setup.duration_s, setup.dt_s);
  EXPECT_LT(maxBodySpeed(before), 1e-3);
  EXPECT_LT(maxBodySpeed(after), 1e-3);

  // The actuators deliver the command (lag settled) on both side bogies.
  for (int b : {kStarboard, kPort}) {
    const double t = meanOf(after, [b](const Sample& s) { return s.bogie_torque_Nm[b]; });
    EXPECT_NEAR(t, step.torque_Nm, 1e-3 * std::abs(step.torque_Nm)) << "bogie " << b;
  }

  const Wheels n0 = meanWheels(before, [](const Sample& s) -> const Wheels& { return s.normal_N; });
  const Wheels n1 = meanWheels(after, [](const Sample& s) -> const Wheels& { return s.normal_N; });
  const AxleLoads m0 = axles(n0), m1 = axles(n1);
  const double payload = setup.plant.rover.payload_initial_x_m;
  const AxleLoads h0 = handStatics(setup.plant, 0.0, payload), h1 = handStatics(setup.plant, step.torque_Nm, payload);
  const AxleLoads dm{m1.front_N - m0.front_N, m1.middle_N - m0.middle_N, m1.rear_N - m0.rear_N};
  const AxleLoads dh{h1.front_N - h0.front_N, h1.middle_N - h0.middle_N, h1.rear_N - h0.rear_N};
  std::printf("T = %.1f N m: dN measured front %+.2f middle %+.2f rear %+.2f; hand %+.2f %+.2f %+.2f N\n",
              step.torque_Nm, dm.front_N, dm.middle_N, dm.rear_N, dh.front_N, dh.middle_N, dh.rear_N);

  // Physics, independent of the numbers: nose-down torque moves load from the middle to the
  // front wheel, and its reaction on the body moves load onto the rear wheels.
  const double sgn = step.torque_Nm > 0.0 ? 1.0 : -1.0;
  EXPECT_GT(sgn * dm.front_N, 0.0);
  EXPECT_LT(sgn * dm.middle_N, 0.0);
  EXPECT_GT(sgn * dm.rear_N, 0.0);
  expectWithin(dm.front_N, dh.front_N, 0.05, "dN front");
  expectWithin(dm.middle_N, dh.middle_N, 0.05, "dN middle");
  expectWithin(dm.rear_N, dh.rear_N, 0.05, "dN rear");
  // The notes' form of the same balance: at constant pivot load dN_f = T / L_b; the pivot load
  // itself drops by what the rear wheel gains, of which the front wheel carries (x_p - x_m) / L_b.
  const plant::RoverParams& r = setup.plant.rover;
  const double Lb = r.front_wheel_x_m - r.middle_wheel_x_m;
  EXPECT_NEAR(dh.front_N, step.torque_Nm / Lb - dh.rear_N * (r.side_pivot_x_m - r.middle_wheel_x_m) / Lb,
              1e-9 * std::abs(dh.front_N));
  EXPECT_NEAR(dh.front_N + dh.middle_N, -dh.rear_N, 1e-9 * std::abs(dh.rear_N));
  // Left and right respond alike.
  EXPECT_NEAR(n1[kFL] - n0[kFL], n1[kFR] - n0[kFR], 0.01 * std::abs(dh.front_N));

  const plant::PlantModel model(setup.plant);
  const auto lib0 = plant::staticNormalForces(model, 0.0, payload);
  const auto lib1 = plant::staticNormalForces(model, step.torque_Nm, payload);
  EXPECT_NEAR(lib1[kFL] - lib0[kFL], dh.front_N, 1e-6 * std::abs(dh.front_N));
  EXPECT_NEAR(lib1[kML] - lib0[kML], dh.middle_N, 1e-6 * std::abs(dh.middle_N));
  EXPECT_NEAR(lib1[kRL] - lib0[kRL], dh.rear_N, 1e-6 * std::abs(dh.rear_N));
}

// ---------------------------------------------------------------------------------------------
// 2b. Payload position: where the movable masses sit shifts load between side bogies and rear.

/// Held at rest with no actuation: mean axle loads over the last 0.5 s.
AxleLoads settledLoads(const runtime::RunSetup& setup) {
  const std::vector<Sample> samples = runScenario(setup);
  const auto win = window(samples, setup.duration_s - 0.5, setup.duration_s, setup.dt_s);
  EXPECT_LT(maxBodySpeed(win), 1e-3);
  return axles(meanWheels(win, [](const Sample& s) -> const Wheels& { return s.normal_N; }));
}

/// held-flat.json with passive controller, ending after the settling, with rover keys edited.
runtime::RunSetup heldConfig(const std::function<void(nlohmann::json&)>& edit_rover) {
  return loadSetup(ownScenario("held-flat.json"), [&](nlohmann::json& j) {
    j["controller"] = {{"mode", "passive"}};
    j["duration_s"] = j["settle_s"].get<double>() + 1.0;
    edit_rover(j["rover"]);
  });
}

void expectShiftMatchesHand(const char* label, const runtime::RunSetup& a, double payload_a_m,
                            const runtime::RunSetup& b, double payload_b_m, double moved_forward_m) {
  const AxleLoads ma = settledLoads(a), mb = settledLoads(b);
  const AxleLoads ha = handStatics(a.plant, 0.0, payload_a_m), hb = handStatics(b.plant, 0.0, payload_b_m);
  const AxleLoads dm{mb.front_N - ma.front_N, mb.middle_N - ma.middle_N, mb.rear_N - ma.rear_N};
  const AxleLoads dh{hb.front_N - ha.front_N, hb.middle_N - ha.middle_N, hb.rear_N - ha.rear_N};
  std::printf("%s: dN measured front %+.2f middle %+.2f rear %+.2f; hand %+.2f %+.2f %+.2f N\n", label, dm.front_N,
              dm.middle_N, dm.rear_N, dh.front_N, dh.middle_N, dh.rear_N);
  // Moving mass forward loads the side bogies and unloads the rear. Both bogie wheels gain,
  // except for mass set onto the bogies ahead of their front wheel, which lifts the middle one.
  ASSERT_GT(moved_forward_m, 0.0);
  const plant::RoverParams& r = b.plant.rover;
  const bool lifts_middle = bogieFrontMass(r) > 0.0 && r.front_attachment_x_m > r.front_wheel_x_m;
  EXPECT_GT(dm.front_N, 0.0) << label;
  if (lifts_middle) {
    EXPECT_LT(dm.middle_N, 0.0) << label;
  } else {
    EXPECT_GT(dm.middle_N, 0.0) << label;
  }
  EXPECT_LT(dm.rear_N, 0.0) << label;
  // Within 5 % of the largest change: the hand statics' error (lever arms at zero sinkage and
  // pitch) scales with the weight moved, not with the share a wheel gets.
  const double scale = std::max({std::abs(dh.front_N), std::abs(dh.middle_N), std::abs(dh.rear_N)});
  EXPECT_NEAR(dm.front_N, dh.front_N, 0.05 * scale) << label << " dN front";
  EXPECT_NEAR(dm.middle_N, dh.middle_N, 0.05 * scale) << label << " dN middle";
  EXPECT_NEAR(dm.rear_N, dh.rear_N, 0.05 * scale) << label << " dN rear";
  // Side bogies together gain what the rear loses (weight unchanged).
  EXPECT_NEAR(2.0 * (dm.front_N + dm.middle_N), -2.0 * dm.rear_N, 0.01 * std::abs(dh.rear_N)) << label;
}

// Rear -> Middle moves one movable mass from the rear to the front attachment.
// Both mounts of the front attachment: on the body the moved weight reaches the bogies through
// their pivots, on the side bogies it presses them directly at the attachment.
TEST(PlantAcceptance, MassConfigRearToMiddleShiftsLoadFromRearToSideBogies) {
  for (const char* mount : {"body", "side-bogies"}) {
    const auto config = [mount](const char* mass_config) {
      return heldConfig([=](nlohmann::json& r) {
        r["mass_config"] = mass_config;
        r["geometry"]["front_attachment_mount"] = mount;
      });
    };
    const auto rear = config("rear");
    const auto middle = config("middle");
    const double moved = middle.plant.rover.front_attachment_x_m - rear.plant.rover.rear_wheel_x_m;
    const std::string label = std::string("Rear_Config -> Middle_Config, front attachment on ") + mount;
    expectShiftMatchesHand(label.c_str(), rear, 0.0, middle, 0.0, moved);
  }
}

// Rear -> Front moves both (the section 6 pair). With the front attachment on the body, the old
// layout's Front_Config left ~13 N on each rear wheel and the rover tipped forward while it
// dropped into the soil; on the side bogies the rear keeps its share.
TEST(PlantAcceptance, MassConfigRearToFrontShiftsLoadFromRearToSideBogies) {
  const auto rear = heldConfig([](nlohmann::json& r) { r["mass_config"] = "rear"; });
  const auto front = heldConfig([](nlohmann::json& r) { r["mass_config"] = "front"; });
  ASSERT_EQ(front.plant.rover.front_attachment_mount, plant::FrontMount::kSideBogies);
  const double moved = front.plant.rover.front_attachment_x_m - rear.plant.rover.rear_wheel_x_m;
  expectShiftMatchesHand("Rear_Config -> Front_Config, front attachment on side-bogies", rear, 0.0, front, 0.0, moved);
}

TEST(PlantAcceptance, SlidingPayloadForwardShiftsLoadFromRearToSideBogies) {
  const plant::RoverParams defaults = heldConfig([](nlohmann::json&) {}).plant.rover;
  const double span = defaults.payload_max_x_m - defaults.payload_min_x_m;
  // Quarter points of the slide: far enough apart for a large shift, and no wheel unloads.
  const double back = defaults.payload_min_x_m + 0.25 * span, fwd = defaults.payload_min_x_m + 0.75 * span;
  const auto at = [](double x) {
    return heldConfig([x](nlohmann::json& r) {
      r["mass_config"] = "sliding";
      r["payload_position_m"] = x;
    });
  };
  expectShiftMatchesHand("sliding payload back -> forward", at(back), back, at(fwd), fwd, fwd - back);
}

// A payload is weight added to the rover (study section 7: "extra weight added to the rover
// chassis"): held at rest on flat soil, the six normal forces carry the base rover plus the
// payload, for every payload (where it shifts the load: SlidingPayloadForward... below).
TEST(PlantAcceptance, PayloadAddsItsWeightToTheNormalForces) {
  double previous_sum = 0.0, previous_kg = 0.0;
  for (double payload_kg : {0.0, 22.5, 45.0, 90.0}) {
    const auto setup = heldConfig([=](nlohmann::json& r) {
      r["mass_config"] = "sliding";
      r["movable_mass_kg"] = 0.5 * payload_kg;
    });
    const std::vector<Sample> samples = runScenario(setup);
    const auto win = window(samples, setup.duration_s - 0.5, setup.duration_s, setup.dt_s);
    EXPECT_LT(maxBodySpeed(win), 1e-3);
    const Wheels n = meanWheels(win, [](const Sample& s) -> const Wheels& { return s.normal_N; });
    const double g = setup.plant.gravity_m_s2;
    const double W = (setup.plant.rover.base_mass_kg + payload_kg) * g;
    std::printf("payload %.1f kg: sum of normal forces %.2f N, weight %.2f N\n", payload_kg, sum(n), W);
    EXPECT_NEAR(sum(n), W, 0.005 * W) << "payload " << payload_kg << " kg";
    if (payload_kg > 0.0) {
      EXPECT_NEAR(sum(n) - previous_sum, (payload_kg - previous_kg) * g, 0.01 * W) << "payload " << payload_kg << " kg";
    }
    previous_sum = sum(n);
    previous_kg = payload_kg;
  }
}

// ---------------------------------------------------------------------------------------------
// 3. A straight run stays straight.

TEST(PlantAcceptance, StraightRunDriftsLessThanOneCentimetreOverTenSeconds) {
  const runtime::RunSetup setup = loadSetup(ownScenario("straight-run.json"));
  const double travel_s = setup.duration_s - setup.settle_s;
  ASSERT_GE(travel_s, 10.0 - 1e-9);
  const std::vector<Sample> samples = runScenario(setup);
  const auto drive = window(samples, setup.settle_s, setup.duration_s, setup.dt_s);
  ASSERT_FALSE(drive.empty());
  const Sample& first = *drive.front();
  const Sample& last = *drive.back();
  double drift_m = 0.0;
  for (const Sample* s : drive) {
    drift_m = std::max(drift_m, std::abs(s->body_position_m[1] - first.body_position_m[1]));
    for (int w = 0; w < 6; ++w) drift_m = std::max(drift_m, std::abs(s->y_m[w] - first.y_m[w]));
  }
  const double advance_m = last.body_position_m[0] - first.body_position_m[0];
  const double rolling_m = setup.controller.wheel_speed_rad_s * setup.plant.rover.wheel_radius_m * travel_s;
  std::printf("straight run: advance %.4f m (rolling %.4f m), max lateral drift %.3e m\n", advance_m, rolling_m,
              drift_m);
  // The check means something only if the rover travels (slip below the study's 90 % rule).
  EXPECT_GT(advance_m, 0.1 * rolling_m);
  EXPECT_LT(drift_m, 0.01);
}

// ---------------------------------------------------------------------------------------------
// 4. Drawbar-pull test at ≈ 60 % slip.

TEST(PlantAcceptance, DrawbarPullSlipFromOmegaAndWinchSpeedAndTensionEqualsDrawbarPull) {
  const runtime::RunSetup setup = loadSetup(projectScenario("drawbar-pull-60.json"));
  ASSERT_TRUE(setup.plant.winch.enabled);
  const double r = setup.plant.rover.wheel_radius_m;
  const double vt = setup.plant.winch.speed_m_s;
  const double design_slip = 1.0 - vt / (setup.controller.wheel_speed_rad_s * r);
  EXPECT_NEAR(design_slip, 0.61, 0.01) << "the scenario is the study's ≈ 61 % slip test (section 6)";
  const std::vector<Sample> samples = runScenario(setup);
  const auto win = window(samples, setup.summary.steady_start_s, setup.summary.steady_end_s, setup.dt_s);

  const Wheels omega = meanWheels(win, [](const Sample& s) -> const Wheels& { return s.omega_rad_s; });
  const Wheels terrain_slip = meanWheels(win, [](const Sample& s) -> const Wheels& { return s.slip; });
  const double speed = meanOf(win, [](const Sample& s) { return s.body_velocity_m_s[0]; });
  const double tension = meanOf(win, [](const Sample& s) { return s.winch_tension_N; });
  const double pull = meanOf(win, [](const Sample& s) { return sum(s.lon_N); });
  std::printf("drawbar: body speed %.5f m/s (v_t %.5f), tension %.2f N, sum drawbar pull %.2f N\n", speed, vt,
              tension, pull);
  EXPECT_NEAR(speed, vt, 1e-6 * vt + 1e-9) << "winch holds v_t";
  for (int w = 0; w < 6; ++w) {
    const double slip = 1.0 - vt / (omega[w] * r);
    std::printf("  wheel %d: omega %.4f rad/s, slip from omega and v_t %.4f, terrain slip %.4f\n", w, omega[w], slip,
                terrain_slip[w]);
    EXPECT_NEAR(slip, design_slip, 0.01) << "wheel " << w;
    EXPECT_NEAR(terrain_slip[w], slip, 0.01) << "wheel " << w << ": the terrain's slip";
  }
  EXPECT_GT(tension, 0.0) << "the rope must be taut";
  expectWithin(tension, pull, 0.02, "winch tension vs sum of wheel drawbar pulls");
}

// ---------------------------------------------------------------------------------------------
// 5. Multipass emerges from the grid on a straight run.

TEST(PlantAcceptance, MultipassRearWheelsReportTwoPreviousPasses) {
  const runtime::RunSetup setup = loadSetup(ownScenario("multipass-run.json"));
  ASSERT_TRUE(setup.terrain.multipass_enabled);
  const double cell = setup.terrain.cell_size_m;
  const std::vector<Sample> samples = runScenario(setup);
  const auto start = window(samples, 0.0, setup.settle_s, setup.dt_s);
  ASSERT_FALSE(start.empty());
  const Sample& s0 = *start.back();  // where each wheel stood when the rover started to drive

  int rear_two = 0, rear_wrong = 0, middle_one = 0, middle_wrong = 0, front_wrong = 0, rear_one = 0;
  for (const Sample& s : samples) {
    for (int w : {kFL, kFR}) front_wrong += s.passes[w] != 0;  // virgin soil ahead
    for (int w : {kML, kMR}) {
      // Beyond the cell the front wheel started in, the front wheel has rolled over the soil.
      if (s.x_m[w] > s0.x_m[w - 2] + cell) (s.passes[w] == 1 ? middle_one : middle_wrong)++;
    }
    for (int w : {kRL, kRR}) {
      const int side_front = w == kRL ? kFL : kFR, side_middle = w == kRL ? kML : kMR;
      if (s.x_m[w] > s0.x_m[side_front] + cell) {
        (s.passes[w] == 2 ? rear_two : rear_wrong)++;
      } else if (s.x_m[w] > s0.x_m[side_middle] + cell && s.x_m[w] < s0.x_m[side_front] - cell) {
        rear_one += s.passes[w] == 1;  // only the middle wheel passed here
        rear_wrong += s.passes[w] != 1;
      }
    }
  }
  const Sample& end = samples.back();
  std::printf("multipass: rear wheel advanced %.3f m (needs > %.3f m); samples rear 2 passes %d, 1 pass %d, "
              "wrong %d; middle 1 pass %d, wrong %d; front non-zero %d\n",
              end.x_m[kRL] - s0.x_m[kRL], s0.x_m[kFL] - s0.x_m[kRL] + cell, rear_two, rear_one, rear_wrong,
              middle_one, middle_wrong, front_wrong);
  EXPECT_GT(rear_two, static_cast<int>(0.2 / setup.dt_s)) << "rear wheels must spend > 0.2 s on twice-passed soil";
  EXPECT_GT(rear_one, 0);
  EXPECT_GT(middle_one, 0);
  EXPECT_EQ(rear_wrong, 0);
  EXPECT_EQ(middle_wrong, 0);
  EXPECT_EQ(front_wrong, 0);
  EXPECT_EQ(end.passes[kRL], 2);
  EXPECT_EQ(end.passes[kRR], 2);
}

// ---------------------------------------------------------------------------------------------
// 6. Torque-step run (study section 5): each step lowers η and slip.

// As shipped, multipass on: the soil history starts after the settling (TerrainNode), so the
// creep while the wheels are held is not a pass; the step times leave each torque ~3 s to settle.
TEST(PlantAcceptance, TorqueStepLowersEtaAndSlipAfterEachStep) {
  const runtime::RunSetup setup = loadSetup(projectScenario("torque-step.json"));
  const auto& schedule = setup.controller.schedule;
  ASSERT_GE(schedule.size(), 2U);
  const std::vector<Sample> samples = runScenario(setup);
  double prev_eta = 0.0, prev_slip = 0.0, prev_torque = 0.0;
  for (std::size_t k = 0; k < schedule.size(); ++k) {
    // Second half of each constant-torque segment: the lag (0.05 s) and the transient are over.
    const double begin = std::max(schedule[k].time_s, setup.settle_s);
    const double end = k + 1 < schedule.size() ? schedule[k + 1].time_s : setup.duration_s;
    const auto win = window(samples, 0.5 * (begin + end), end - setup.dt_s, setup.dt_s);
    const double eta = dispersion(meanWheels(win, [](const Sample& s) -> const Wheels& { return s.normal_N; }));
    const double slip = sum(meanWheels(win, [](const Sample& s) -> const Wheels& { return s.slip; })) / 6.0;
    const double torque = meanOf(win, [](const Sample& s) { return s.bogie_torque_Nm[kPort]; });
    std::printf("torque step %zu: T = %.1f N m (commanded %.1f), eta %.2f N, mean slip %.4f\n", k, torque,
                schedule[k].torque_Nm, eta, slip);
    EXPECT_NEAR(torque, schedule[k].torque_Nm, 1e-3 * std::abs(schedule[k].torque_Nm) + 1e-9);
    if (k > 0) {
      ASSERT_GT(schedule[k].torque_Nm, prev_torque) << "the schedule steps the torque up";
      EXPECT_LT(eta, prev_eta) << "step " << k << " must lower eta";
      EXPECT_LT(slip, prev_slip) << "step " << k << " must lower the slip";
    }
    prev_eta = eta;
    prev_slip = slip;
    prev_torque = schedule[k].torque_Nm;
  }
}

}  // namespace
}  // namespace rovercosim::plant_acceptance
