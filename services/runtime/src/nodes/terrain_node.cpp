// The terrain node: answers WheelKinematics(k) with WheelContacts(k) from the run's soil model
// (terrain.model), which owns the soil state; loads and saves that state when asked.
#include "nodes.hpp"
#include "responder.hpp"
#include "rovercosim/runtime/run_report.hpp"
#include "rovercosim/runtime/scenario_json.hpp"
#include "rovercosim/terrain/soil_models.hpp"

namespace rovercosim::runtime::detail {
namespace {

using messages::WheelContacts;
using messages::WheelKinematics;

class TerrainNode final : public Responder<WheelKinematics, WheelContacts, Role::kTerrain> {
 public:
  TerrainNode(const RunSetup& s, transport::Transport& t)
      : Responder(s, t), model_(terrain::makeSoilModel(soilModelConfig(s))) {
    if (!s.scm_load_state.empty()) {
      try {
        model_->loadSoil(readTextFile(s.scm_load_state));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("terrain.scm.load_state " + s.scm_load_state + ": " + e.what());
      }
    }
  }

  /// The run is over: the soil state goes where terrain.scm.save_state says (once).
  void close() override {
    if (closed_ || setup_.scm_save_state.empty()) return;
    closed_ = true;
    writeFileAtomic(setup_.scm_save_state, model_->saveSoil());
  }

 private:
  void answer(const WheelKinematics& m, WheelContacts& msg) override {
    for (int i = 0; i < kWheelCount; ++i) {
      in_[i] = {m.position_x_m[i], m.position_y_m[i], m.v_lon_m_s[i], m.v_lat_m_s[i],
                m.omega_rad_s[i], m.sinkage_m[i], m.sinkage_rate_m_s[i], m.heading_rad[i]};
    }
    // Soil history starts with the run, not with the placing: the settling (wheels held)
    // may let the rover creep across a cell border, and that creep is not a pass. Recorded
    // as one, it made the rear wheels surge when they re-entered those cells seconds later.
    if (!settled_ && m.time_s >= setup_.settle_s) {
      model_->startRun();
      settled_ = true;
    }
    model_->step(in_, out_);
    msg.run_id = setup_.run_id;
    msg.step = m.step;
    msg.time_s = m.time_s;
    for (int i = 0; i < kWheelCount; ++i) {
      msg.force_lon_N[i] = out_[i].force_lon_N;
      msg.force_lat_N[i] = out_[i].force_lat_N;
      msg.force_normal_N[i] = out_[i].force_normal_N;
      msg.resisting_torque_Nm[i] = out_[i].resisting_torque_Nm;
      msg.slip[i] = out_[i].slip;
      msg.sinkage_m[i] = out_[i].sinkage_m;
      msg.passes[i] = out_[i].passes;
      std::copy(out_[i].jacobian.begin(), out_[i].jacobian.end(), msg.jacobian.begin() + i * kInterfaceJacobianSize);
    }
  }

  std::unique_ptr<terrain::SoilModel> model_;
  bool settled_ = false;
  bool closed_ = false;
  std::array<terrain::TerrainWheelInput, kWheelCount> in_{};
  std::array<terrain::TerrainWheelOutput, kWheelCount> out_{};
};

}  // namespace

std::unique_ptr<StepNode> makeTerrainNode(const RunSetup& setup, transport::Transport& t) {
  return std::make_unique<TerrainNode>(setup, t);
}

}  // namespace rovercosim::runtime::detail
