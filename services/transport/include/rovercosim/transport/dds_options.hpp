// Options shared by the DDS backends (Fast DDS, Cyclone DDS).
#pragma once

#include <string>
#include <string_view>

namespace rovercosim::transport {

/// How a DDS participant reaches its peers.
struct DdsOptions {
  /// true: talk over the loopback interface only (127.0.0.1, plus Fast DDS shared memory):
  /// every node on this host, nothing leaks onto the network, and parallel runs on different
  /// domain ids never cross-talk. false: the vendor's defaults (all interfaces, multicast
  /// discovery), for multi-host runs.
  bool loopback_only = true;
  /// Fast DDS's shared-memory transport between processes of one host. Off by default: a
  /// process stopped or killed while it holds a port's interprocess mutex stalls every writer
  /// of every Fast DDS peer on this host for a second or more (docs/distributed.md, "Shared
  /// memory"). Off: UDP only, also in place of the vendor's built-in transports and removed
  /// from an XML profile's. On: loopback mode adds it; profiles keep what they list.
  bool fastdds_shared_memory = false;
  /// Observers (`rovercosim monitor`): readers of kStatus topics (heartbeats) ask for best-effort
  /// delivery, which a reliable writer serves without ever waiting for, or resending to, them:
  /// a stopped observer holds no acknowledgement a node's writer waits on. Readers of the other
  /// classes keep their QoS.
  bool best_effort_status_readers = false;
  /// The tag of every endpoint this participant creates (transport.hpp, kEndpointTagPrefix):
  /// a node's role ("plant", ...), "coordinator", "observer" for tools; "" sets no USER_DATA.
  std::string endpoint_tag{};
  /// Readers of kStepData topics keep at most this many samples not yet taken (0: the class's
  /// bound, 100,000). Outside tools that read slowly, and the tests that play one: a full
  /// reader stops acknowledging, which the step writers' keep-last history makes harmless.
  int step_reader_max_samples = 0;
};

/// Options from the environment: ROVERCOSIM_DDS_LOOPBACK=1 (default when unset) or 0, and
/// ROVERCOSIM_FASTDDS_SHM=0 (default when unset) or 1. Throws std::invalid_argument for any
/// other value, naming the variable.
DdsOptions ddsOptionsFromEnvironment();

/// The largest DDS domain id: the RTPS well-known port mapping overflows 16 bits above it.
inline constexpr int kMaxDomainId = 232;

/// Validates a DDS domain id: throws std::invalid_argument naming `field` unless
/// 0 <= domain_id <= kMaxDomainId. The one check of a domain id (command line and transports).
void validateDomainId(int domain_id, std::string_view field = "domain_id");

}  // namespace rovercosim::transport
