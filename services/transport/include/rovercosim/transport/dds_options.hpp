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
  /// Loopback mode only: Fast DDS<->Fast DDS over its shared-memory transport (true) or UDP on
  /// 127.0.0.1 only (false). bench_dds_roundtrip showed no consistent latency difference for the
  /// step topics on the 2-core machine (both 100-200 µs median); a knob for measuring.
  bool fastdds_shared_memory = true;
  /// Observers (`rovercosim monitor`): readers of kStatus topics (heartbeats) ask for best-effort
  /// delivery, which a reliable writer serves without ever waiting for, or resending to, them:
  /// a stopped observer holds no acknowledgement a node's writer waits on. Readers of the other
  /// classes keep their QoS.
  bool best_effort_status_readers = false;
  /// Readers of kStepData topics keep at most this many samples not yet taken (0: the class's
  /// bound, 100,000). Outside tools that read slowly, and the tests that play one: a full
  /// reader stops acknowledging, which the step writers' keep-last history makes harmless.
  int step_reader_max_samples = 0;
};

/// Options from the environment: ROVERCOSIM_DDS_LOOPBACK=1 (default when unset) or 0, and
/// ROVERCOSIM_FASTDDS_SHM=1 (default when unset) or 0. Throws std::invalid_argument for any
/// other value, naming the variable.
DdsOptions ddsOptionsFromEnvironment();

/// The largest DDS domain id: the RTPS well-known port mapping overflows 16 bits above it.
inline constexpr int kMaxDomainId = 232;

/// Validates a DDS domain id: throws std::invalid_argument naming `field` unless
/// 0 <= domain_id <= kMaxDomainId. The one check of a domain id (command line and transports).
void validateDomainId(int domain_id, std::string_view field = "domain_id");

}  // namespace rovercosim::transport
