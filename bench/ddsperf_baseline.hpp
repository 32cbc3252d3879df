// Cyclone DDS's own round-trip tool as a baseline for bench_dds_roundtrip: `ddsperf pong` in
// one process, `ddsperf ping size S` in another (Debian package cyclonedds-tools), on a domain
// the caller holds. Not used by the co-simulation.
#pragma once

#include <cstddef>
#include <string>

namespace rovercosim::bench {

struct DdsperfResult {
  bool ok = false;
  std::string error;          ///< why not ok (ddsperf missing, no output, ...)
  // Round trips (ddsperf prints half of them):
  double median_us = 0.0;     ///< median of ddsperf's per-second medians ("50%")
  double p99_us = 0.0;        ///< median of its per-second 99th percentiles
  double max_us = 0.0;        ///< largest per-second maximum
  double round_trips_per_s = 0.0;
  int intervals = 0;          ///< per-second reports used (the first one, with discovery, is not)
};

/// Runs ddsperf ping/pong of `size` bytes (KS topic, the payload ddsperf's "size" names) for
/// `seconds` on `domain`; mode "listener" (ddsperf's default) or "waitset".
DdsperfResult runDdsperf(int domain, std::size_t size, int seconds, const std::string& mode);

}  // namespace rovercosim::bench
