// Which silent node the coordinator blames (internal to the distributed library). Pure and small so
// that the rule is unit-tested without DDS (tests/faults/fault_params_test.cpp).
//
// One dead node can silence others for a while: a Fast DDS process killed inside a
// shared-memory push leaves the receiving port locked until the vendor's health check frees it
// (about 1 s), and then every node looks silent to the coordinator at once; a node blocked in a
// reliable write to a dead reader can also stop beating. A silence several nodes share (they went
// quiet within `shared_window_s` of the longest one) is therefore waited out for `grace_s`: nodes
// that were only stalled speak again, and the node still silent longest is blamed.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace rovercosim::distributed::detail {

class SilenceJudge {
 public:
  SilenceJudge(double timeout_s, double shared_window_s, double grace_s)
      : timeout_s_(timeout_s), shared_window_s_(shared_window_s), grace_s_(grace_s) {}

  /// `silence_s[i]`: seconds since node i's last heartbeat; `now_s`: a monotone clock in seconds.
  /// Returns the node to blame now, or nothing (nobody lost yet, or a shared silence still within
  /// its grace).
  std::optional<std::size_t> judge(const std::vector<double>& silence_s, double now_s) {
    std::optional<std::size_t> longest;
    for (std::size_t i = 0; i < silence_s.size(); ++i) {
      if (!longest || silence_s[i] > silence_s[*longest]) longest = i;
    }
    if (!longest || !(silence_s[*longest] > timeout_s_)) {
      in_shared_ = false;
      return std::nullopt;
    }
    if (sharedBy(silence_s, *longest) == 1) return longest;
    if (!in_shared_) {
      in_shared_ = true;
      shared_since_s_ = now_s;
    }
    if (now_s - shared_since_s_ >= grace_s_) return longest;
    return std::nullopt;
  }

  /// How many nodes went silent within the shared window of node `lost` (itself included).
  std::size_t sharedBy(const std::vector<double>& silence_s, std::size_t lost) const {
    std::size_t n = 0;
    for (const double s : silence_s) n += s > silence_s[lost] - shared_window_s_ ? 1 : 0;
    return n;
  }

 private:
  double timeout_s_, shared_window_s_, grace_s_;
  bool in_shared_ = false;      ///< a shared silence is being waited out
  double shared_since_s_ = 0.0;  ///< when it was first seen
};

}  // namespace rovercosim::distributed::detail
