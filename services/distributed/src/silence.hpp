// Which silent node the coordinator blames (internal to the distributed library). Pure and small so
// that the rule is unit-tested without DDS (services/distributed/tests/fault_params_test.cpp).
//
// The rule blames by evidence, never by "the longest silence" alone:
// - A role silent past the timeout is lost only while the coordinator demonstrably hears
//   others (some role heard within `fresh_s`): then its silence is its own, not the
//   coordinator's deafness.
// - Nobody heard lately (every role silent past `fresh_s`): the coordinator's own reception is
//   what failed, or the machine stalled; nobody is blamed while that lasts. Past `blind_limit_s`
//   the verdict is kBlind (the coordinator is cut off from the run, or every node is gone).
// - Several roles silent past the timeout while others are heard: the one that stopped first
//   is blamed when it stopped more than `shared_window_s` before the next; silences that began
//   together (a shared stall) are waited out for `grace_s`, and only then is the first named.
// Shared stalls came from Fast DDS's shared-memory transport (a stopped or killed peer holding a
// port's interprocess lock stalled every Fast DDS writer on the host, heartbeats included;
// docs/distributed.md, "Shared memory") and from a Cyclone DDS receive path busy with
// security handshakes for 1.6 s. Heartbeats now have a path no data writer can stall, and the
// rule does not depend on it.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

namespace rovercosim::distributed::detail {

struct SilenceVerdict {
  enum class Kind {
    kNone,   ///< nobody to blame now
    kLost,   ///< `node` is lost
    kBlind,  ///< the coordinator has heard nobody for blind_limit_s
  };
  Kind kind = Kind::kNone;
  std::size_t node = 0;  ///< kLost: which
  std::size_t silent = 0;  ///< kLost: how many roles were silent past the timeout (the node included)
};

struct SilenceTimes {
  double timeout_s = 1.0;         ///< silent this long: lost (given the evidence below)
  double fresh_s = 0.3;           ///< heard within this long: the coordinator's reception works
  double shared_window_s = 0.3;   ///< silences that began within this of each other: one stall
  double grace_s = 0.6;           ///< how long a shared stall of several roles is waited out
  double blind_limit_s = 3.0;     ///< nobody heard this long: kBlind
};

class SilenceJudge {
 public:
  explicit SilenceJudge(SilenceTimes t) : t_(t) {}

  /// `silence_s[i]`: seconds since role i's last heartbeat; `now_s`: a monotone clock in seconds.
  SilenceVerdict judge(const std::vector<double>& silence_s, double now_s) {
    std::vector<std::size_t> lost;
    double heard = -1.0;  // the shortest silence: how long since anybody was heard
    for (std::size_t i = 0; i < silence_s.size(); ++i) {
      if (silence_s[i] > t_.timeout_s) lost.push_back(i);
      if (heard < 0.0 || silence_s[i] < heard) heard = silence_s[i];
    }
    if (lost.empty()) {
      in_shared_ = false;
      return {};
    }
    if (heard > t_.fresh_s) {  // nobody heard lately: no evidence against anyone
      in_shared_ = false;
      if (heard >= t_.blind_limit_s) return {SilenceVerdict::Kind::kBlind, 0, lost.size()};
      return {};
    }
    std::sort(lost.begin(), lost.end(), [&](std::size_t a, std::size_t b) { return silence_s[a] > silence_s[b]; });
    const SilenceVerdict first{SilenceVerdict::Kind::kLost, lost.front(), lost.size()};
    if (lost.size() == 1 || silence_s[lost[0]] - silence_s[lost[1]] > t_.shared_window_s) return first;
    if (!in_shared_) {
      in_shared_ = true;
      shared_since_s_ = now_s;
    }
    if (now_s - shared_since_s_ >= t_.grace_s) return first;
    return {};
  }

  const SilenceTimes& times() const { return t_; }

 private:
  SilenceTimes t_;
  bool in_shared_ = false;       ///< a shared silence of several roles is being waited out
  double shared_since_s_ = 0.0;  ///< when it was first seen
};

/// The second longest of `silence_s`: how long two or more roles have been silent at once.
inline double sharedSilence(std::vector<double> silence_s) {
  if (silence_s.size() < 2) return 0.0;
  std::nth_element(silence_s.begin(), silence_s.begin() + 1, silence_s.end(), std::greater<>());
  return silence_s[1];
}

}  // namespace rovercosim::distributed::detail
