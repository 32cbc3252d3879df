// "The Fast DDS equivalent" of bench_dds_roundtrip: the same topic types and the same round
// trip (WheelKinematics of step k -> WheelContacts of step k) written directly against the
// Fast DDS API the way its own latency examples do it: one participant with the built-in
// transports (shared memory + UDP), a raw DataWriter/DataReader pair per side, and the answer
// written from the reader's on_data_available listener (no hand-off to another thread). It is
// the baseline our transport's round trip is compared with; not used by the co-simulation.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <vector>

namespace rovercosim::bench {

/// Serialised sizes (XCDR1, with the 4-byte encapsulation header) of the round trip's samples.
struct SerializedSizes {
  std::size_t kinematics = 0;  ///< WheelKinematics (ping)
  std::size_t contacts = 0;    ///< WheelContacts (answer)
};
SerializedSizes serializedSizes();

/// Echo side: answers every WheelKinematics from the listener until the stop step; exit code.
int runFastDdsRawEcho(int domain);

/// Ping side against an echo process `child` on `domain`: `warmup` + `count` round trips, each
/// next ping written from the listener that received the previous answer. Returns the measured
/// round trips (µs, unsorted). Throws when the echo side does not match or answer.
std::vector<double> runFastDdsRawPing(pid_t child, int domain, int warmup, int count);

}  // namespace rovercosim::bench
