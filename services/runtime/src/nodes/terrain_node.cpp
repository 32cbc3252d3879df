// The terrain node: answers WheelKinematics(k) with WheelContacts(k) from the run's soil model
// (terrain.model), which owns the soil state; loads and saves that state when asked.
#include "nodes.hpp"
#include "responder.hpp"
#include "rovercosim/runtime/files.hpp"
#include "rovercosim/terrain/make_soil_model.hpp"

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
    for (int i = 0; i < kWheelCount; ++i) in_[i] = messages::wheelOf(m, i);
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
    for (int i = 0; i < kWheelCount; ++i) messages::setWheel(msg, i, out_[i]);
  }

  std::unique_ptr<terrain::SoilModel> model_;
  bool settled_ = false;
  bool closed_ = false;
  terrain::WheelInputs in_{};
  terrain::WheelOutputs out_{};
};

}  // namespace

std::unique_ptr<StepNode> makeTerrainNode(const RunSetup& setup, transport::Transport& t) {
  return std::make_unique<TerrainNode>(setup, t);
}

}  // namespace rovercosim::runtime::detail
