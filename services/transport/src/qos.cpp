#include "rovercosim/transport/transport.hpp"

namespace rovercosim::transport {

std::string qosDescription(QosClass qos) {
  switch (qos) {
    case QosClass::kConfiguration: return "reliable, transient-local (durable), keep-last 1";
    case QosClass::kStepData:
      return "reliable, volatile; writers keep-last " + std::to_string(messages::kStepHistoryDepth) + ", readers keep-all";
    case QosClass::kStatus: return "reliable, volatile, keep-last 32";
    case QosClass::kObserver: return "best-effort, volatile, keep-last 1";
  }
  return "unknown";
}

}  // namespace rovercosim::transport
