// A node that answers each sample of step k of one topic with a sample of step k of another:
// the terrain (kinematics -> contacts) and the controller (sensors -> commands). Private to the
// runtime library.
#pragma once

#include "node_io.hpp"

namespace rovercosim::runtime::detail {

template <class In, class Out, Role kRole>
class Responder : public StepNode {
 public:
  Responder(const RunSetup& setup, transport::Transport& t)
      : setup_(setup), reader_(t.reader<In>()), writer_(t.writer<Out>()) {}

  Role role() const override { return kRole; }
  std::uint64_t step() const override { return k_; }
  bool finished() const override { return k_ >= setup_.total_steps; }
  NodeReport report() const override { return rejectionReport(rejections_); }
  /// Reader sees the plant's writer, writer sees the plant and logger readers.
  std::string unmatched() const override {
    return joinNonEmpty({missingWriters(*reader_, {Role::kPlant}, setup_),
                         missingReaders(*writer_, {Role::kPlant, Role::kLogger}, setup_)});
  }
  std::string waitingFor() const override { return finished() ? "" : waitingText<In>(k_, Role::kPlant); }
  void waitForInput(std::chrono::nanoseconds timeout) override { reader_->waitForData(timeout); }

  bool poll() override {
    return drain(*reader_, setup_.run_id, rejections_, [&](const In& in) -> std::string {
      if (in.step != k_) return staleReason(in.step, k_);
      answer(in, out_);
      writer_->write(out_);
      ++k_;
      return {};
    });
  }

 protected:
  /// Fills `out` (run id, step and payload) as the answer to `in`.
  virtual void answer(const In& in, Out& out) = 0;

  const RunSetup& setup_;

 private:
  std::unique_ptr<transport::Reader<In>> reader_;
  std::unique_ptr<transport::Writer<Out>> writer_;
  std::uint64_t k_ = 0;
  RejectionLog rejections_;
  Out out_;
};

}  // namespace rovercosim::runtime::detail
