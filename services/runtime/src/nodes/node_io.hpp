// What every node does with its readers: take the samples that arrived, check them, hand the
// usable ones on, log the rest (private to the nodes).
#pragma once

#include <cstddef>
#include <string>
#include <type_traits>

#include "rovercosim/messages/checks.hpp"
#include "rovercosim/runtime/step_node.hpp"

namespace rovercosim::runtime::detail {

/// Takes every sample waiting in `reader`: a sample of another run or with a non-finite field
/// is logged as rejected (and shown to `unusable` with the reason, if given: a sample of this run
/// the node cannot use); the others go to `accept`, which returns "" to use the sample or the
/// reason it does not. True if any sample arrived.
template <class T, class Accept, class Unusable = std::nullptr_t>
bool drain(transport::Reader<T>& reader, std::uint64_t run_id, RejectionLog& log, Accept&& accept,
           Unusable&& unusable = nullptr) {
  bool any = false;
  T sample;
  while (reader.take(sample)) {
    any = true;
    std::string reason = messages::checkSample(sample, run_id);
    if constexpr (!std::is_same_v<std::decay_t<Unusable>, std::nullptr_t>) {
      if (!reason.empty() && sample.run_id == run_id) unusable(sample, reason);
    }
    if (reason.empty()) reason = accept(sample);
    if (!reason.empty()) log.add(messages::TopicTraits<T>::name, sample.step, std::move(reason));
  }
  return any;
}

/// "step K of TOPIC (ROLE)": what a node waits for (StepNode::waitingFor).
template <class T>
std::string waitingText(std::uint64_t step, Role from) {
  return "step " + std::to_string(step) + " of " + std::string(messages::TopicTraits<T>::name) + " (" +
         std::string(messages::roleName(from)) + ")";
}

/// Why a sample of the wrong step is not used.
inline std::string staleReason(std::uint64_t got, std::uint64_t want) {
  return "step " + std::to_string(got) + " out of order (expected " + std::to_string(want) + ")";
}

/// The report of a node that counts rejections only.
inline NodeReport rejectionReport(const RejectionLog& log) {
  NodeReport r;
  r.rejected = log.count();
  r.first_rejections = log.first();
  return r;
}

}  // namespace rovercosim::runtime::detail
