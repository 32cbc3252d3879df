// Picks a transport backend by name at run time (`--dds fastdds|cyclonedds`).
#pragma once

#include <memory>
#include <string_view>

#include "rovercosim/transport/transport.hpp"
#include "rovercosim/transport/dds_options.hpp"
#include "rovercosim/transport/memory_transport.hpp"

namespace rovercosim::transport {

/// A DDS transport: vendor "fastdds" or "cyclonedds" on `domain_id` ([0, 232]).
/// "memory" needs a bus: use makeMemoryTransport. Throws std::invalid_argument for an unknown
/// vendor (naming it and the allowed ones) or a bad domain id.
std::unique_ptr<Transport> makeTransport(std::string_view vendor, int domain_id,
                                                   DdsOptions options = ddsOptionsFromEnvironment());

/// A transport attached to `bus` (must not be null), its endpoints tagged `endpoint_tag`.
std::unique_ptr<Transport> makeMemoryTransport(std::shared_ptr<MemoryBus> bus, std::string endpoint_tag = {});

/// Like makeTransport, but "memory" attaches to `bus` (which must then not be null).
std::unique_ptr<Transport> makeTransport(std::string_view vendor, int domain_id,
                                                   std::shared_ptr<MemoryBus> bus,
                                                   DdsOptions options = ddsOptionsFromEnvironment());

}  // namespace rovercosim::transport
