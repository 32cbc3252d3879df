#include "rovercosim/transport/factory.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "rovercosim/transport/cyclonedds_transport.hpp"
#include "rovercosim/transport/fastdds_transport.hpp"

namespace rovercosim::transport {

namespace {

/// Reads a 0/1 environment flag; `fallback` when unset or empty.
bool flagFromEnvironment(const char* name, bool fallback) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return fallback;
  const std::string text(value);
  if (text == "1") return true;
  if (text == "0") return false;
  throw std::invalid_argument(std::string(name) + " = \"" + text + "\", allowed: 0 or 1");
}

}  // namespace

DdsOptions ddsOptionsFromEnvironment() {
  DdsOptions options;
  options.loopback_only = flagFromEnvironment("ROVERCOSIM_DDS_LOOPBACK", options.loopback_only);
  options.fastdds_shared_memory = flagFromEnvironment("ROVERCOSIM_FASTDDS_SHM", options.fastdds_shared_memory);
  return options;
}

void validateDomainId(int domain_id, std::string_view field) {
  if (domain_id < 0 || domain_id > kMaxDomainId) {
    throw std::invalid_argument(std::string(field) + " = " + std::to_string(domain_id) + ", allowed range [0, " +
                                std::to_string(kMaxDomainId) + "]");
  }
}

std::unique_ptr<Transport> makeMemoryTransport(std::shared_ptr<MemoryBus> bus, std::string endpoint_tag) {
  return std::make_unique<MemoryTransport>(std::move(bus), std::move(endpoint_tag));
}

std::unique_ptr<Transport> makeTransport(std::string_view vendor, int domain_id,
                                                   std::shared_ptr<MemoryBus> bus, DdsOptions options) {
  if (vendor == "fastdds") return std::make_unique<FastDdsTransport>(domain_id, options);
  if (vendor == "cyclonedds") return std::make_unique<CycloneDdsTransport>(domain_id, options);
  if (vendor == "memory") {
    if (!bus) throw std::invalid_argument("vendor = \"memory\" needs a MemoryBus (use makeMemoryTransport)");
    return makeMemoryTransport(std::move(bus), options.endpoint_tag);
  }
  throw std::invalid_argument("vendor = \"" + std::string(vendor) +
                              "\", allowed: \"fastdds\", \"cyclonedds\" or \"memory\"");
}

std::unique_ptr<Transport> makeTransport(std::string_view vendor, int domain_id, DdsOptions options) {
  return makeTransport(vendor, domain_id, nullptr, options);
}

}  // namespace rovercosim::transport
