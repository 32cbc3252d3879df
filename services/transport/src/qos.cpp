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

std::vector<unsigned char> userDataOfTag(std::string_view tag) {
  if (tag.empty()) return {};
  std::vector<unsigned char> bytes(kEndpointTagPrefix.begin(), kEndpointTagPrefix.end());
  bytes.insert(bytes.end(), tag.begin(), tag.end());
  return bytes;
}

std::string tagOfUserData(const unsigned char* bytes, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(bytes), bytes == nullptr ? 0 : size);
  if (text.size() <= kEndpointTagPrefix.size() || text.substr(0, kEndpointTagPrefix.size()) != kEndpointTagPrefix) return {};
  return std::string(text.substr(kEndpointTagPrefix.size()));
}

}  // namespace rovercosim::transport
