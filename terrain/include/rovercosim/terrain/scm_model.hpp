// Soil Contact Model (SCM) on a height-field grid, in the manner of Krenn & Hirzinger's SCM as
// Chrono implements it: the soil is a square grid of nodes over the ground plane, each with its
// own history, and a wheel presses the nodes under its rim.
//
// Per node under a wheel, with s the depth of the rim below the undisturbed surface there:
//  - pressure: the elastic trial sigma = K_e (s - s_p) (no contact when <= 0); above the node's
//    yield stress the soil yields and follows Bekker, sigma = (k_c/b + k_phi) s^n, with the yield
//    stress raised to sigma and the plastic sinkage s_p = s - sigma/K_e; below it the soil
//    unloads and reloads elastically up to the previous plastic state. Optional damping
//    sigma += R (rate of penetration).
//  - shear: the node's shear displacement j grows by |v_t| dt while the rim slides over it (it
//    is never reset: a rut keeps the shear history of the wheels before), Janosi–Hanamoto
//    tau = (c + sigma tan phi)(1 - exp(-j/K)), opposing the rim's slip velocity v_t (along the
//    rim and along the axle) and faded below the slip velocity floor (tau v_t / max(|v_t|,
//    v_floor)) so a wheel at rest is not shaken by the direction of a vanishing slip.
//  - force: on the rim area above the node (its horizontal area / cos theta, theta the rim angle
//    from the vertical), the pressure along the rim normal and the shear along the rim, as the
//    Wong–Reece stresses act: the pressure's horizontal part is the compaction resistance, the
//    shear's moment about the axle the resisting torque. (Chrono's SCM applies the pressure
//    along the ground normal, which leaves a rigid wheel without compaction resistance.)
// Ruts persist, so the middle and rear wheels run in the front wheels' ruts: the multipass
// effect comes out of the grid. The sinkage a wheel reports is its depth below the soil it rolls
// onto (the rut surface just ahead of its contact), the sinkage of a later pass in the study. Only nodes a wheel touched are stored. No bulldozing (the soil
// a wheel pushes aside is not moved to the rut's rims).
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>

#include "rovercosim/terrain/soil_model.hpp"
#include "rovercosim/terrain/wong_reece_wheel.hpp"

namespace rovercosim::terrain {

/// Parameters of the SCM grid that are not soil properties (the soil is TerrainParams::soil).
struct ScmParams {
  double grid_spacing_m = 0.01;          ///< node spacing [m], [0.001, 0.1]
  double elastic_modulus_Pa_m = 2e8;     ///< K_e, unloading/reloading stiffness [Pa/m], >= k_phi (raised to it)
  double damping_Pa_s_m = 0.0;           ///< R, vertical damping [Pa s/m], >= 0
  void validate() const;
};

/// What one grid node remembers.
struct ScmNode {
  double plastic_sinkage_m = 0.0;  ///< s_p: depth the soil keeps when unloaded
  double yield_stress_Pa = 0.0;    ///< the largest pressure the node has carried
  double shear_displacement_m = 0.0;  ///< j, accumulated slip under the rim
};

class ScmModel final : public SoilModel {
 public:
  /// `soil`, `wheel`: as in the other models; `slip_velocity_floor_m_s`: shear fade below it;
  /// `dt_s`: the step, over which shear displacement accumulates.
  ScmModel(const SoilParams& soil, const WheelParams& wheel, const ScmParams& params, double slip_velocity_floor_m_s,
           double dt_s);

  SoilModelKind kind() const override { return SoilModelKind::kScm; }
  void step(const WheelInputs& in, WheelOutputs& out) override;
  std::string saveSoil() const override;
  void loadSoil(std::string_view bytes) override;
  std::size_t storedSoilPoints() const override { return nodes_.size(); }

  /// The contact of one wheel (updates the nodes under it). Exposed for tests.
  WheelContact contact(const WheelState& w);
  /// The node at grid index (i, j), if the soil there was ever touched.
  const ScmNode* node(std::int32_t i, std::int32_t j) const;
  /// Depth of the undisturbed-surface rut at ground point (x, y): the plastic sinkage of the
  /// nearest node [m] (0 where untouched).
  double rutDepth(double x_m, double y_m) const;

 private:
  /// Adds to `o` the wrench of node `n` under the rim and its Jacobian: the node `dl` ahead of
  /// the contact along the wheel, the wheel centre `dh` above its rim point, `area` of its cell
  /// inside the wheel's width, pressing with `sigma` before damping. Accumulates its shear.
  void addNodeWrench(const WheelState& w, double dl, double dh, double area, double sigma, ScmNode& n,
                     WheelContact& o) const;
  static std::int64_t key(std::int32_t i, std::int32_t j) {
    return (static_cast<std::int64_t>(i) << 32) ^ static_cast<std::uint32_t>(j);
  }

  SoilParams soil_;
  WheelParams wheel_;
  ScmParams params_;
  double floor_;
  double dt_s_;
  double bekker_k_;   ///< k_c/b + k_phi [Pa/m^n]
  double elastic_k_;  ///< K_e used (at least k_phi) [Pa/m]
  double tan_phi_;
  std::unordered_map<std::int64_t, ScmNode> nodes_;
};

}  // namespace rovercosim::terrain
