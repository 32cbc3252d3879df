#include "rovercosim/transport/factory.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "rovercosim/transport/cyclonedds_transport.hpp"
#include "rovercosim/transport/fastdds_transport.hpp"

namespace rovercosim::transport {

DdsOptions ddsOptionsFromEnvironment() {
  DdsOptions options;
  const char* value = std::getenv("ROVERCOSIM_DDS_LOOPBACK");
  if (value == nullptr || *value == '\0') return options;
  const std::string text(value);
  if (text == "1") {
    options.loopback_only = true;
  } else if (text == "0") {
    options.loopback_only = false;
  } else {
    throw std::invalid_argument("ROVERCOSIM_DDS_LOOPBACK = \"" + text + "\", allowed: 0 or 1");
  }
  return options;
}

void validateDomainId(int domain_id) {
  if (domain_id < 0 || domain_id > 232) {
    throw std::invalid_argument("domain_id = " + std::to_string(domain_id) + ", allowed range [0, 232]");
  }
}

std::unique_ptr<services::Transport> makeMemoryTransport(std::shared_ptr<MemoryBus> bus) {
  return std::make_unique<MemoryTransport>(std::move(bus));
}

std::unique_ptr<services::Transport> makeTransport(std::string_view vendor, int domain_id,
                                                   std::shared_ptr<MemoryBus> bus, DdsOptions options) {
  if (vendor == "fastdds") return std::make_unique<FastDdsTransport>(domain_id, options);
  if (vendor == "cyclonedds") return std::make_unique<CycloneDdsTransport>(domain_id, options);
  if (vendor == "memory") {
    if (!bus) throw std::invalid_argument("vendor = \"memory\" needs a MemoryBus (use makeMemoryTransport)");
    return makeMemoryTransport(std::move(bus));
  }
  throw std::invalid_argument("vendor = \"" + std::string(vendor) +
                              "\", allowed: \"fastdds\", \"cyclonedds\" or \"memory\"");
}

std::unique_ptr<services::Transport> makeTransport(std::string_view vendor, int domain_id, DdsOptions options) {
  return makeTransport(vendor, domain_id, nullptr, options);
}

}  // namespace rovercosim::transport
