// Choosing a DDS domain id: the ports it maps to, and a lock per id for parallel runs.
#pragma once

#include <string>

namespace rovercosim::transport {

/// The largest domain id whose RTPS well-known ports (7400 + 250 d + 0..11 + 2 p) stay below
/// 32768, where Linux's default ephemeral port range begins. Above it, a port DDS needs can
/// already be held by some process's ephemeral socket (both vendors open some), and the bind
/// fails with "address in use" at random. ROS 2 gives the same bound for its domain ids.
inline constexpr int kMaxPortSafeDomainId = 101;

/// Automatic picks (DomainLock(0)) come from [kAutoDomainFirst, kAutoDomainLast]; the test
/// suite's fixed ids sit above it, in (kAutoDomainLast, kMaxPortSafeDomainId].
inline constexpr int kAutoDomainFirst = 1;
inline constexpr int kAutoDomainLast = 40;

/// Empty when every well-known port of `domain_id` (participant index < 50) lies outside the
/// kernel's ephemeral port range (/proc/sys/net/ipv4/ip_local_port_range, 32768-60999 when
/// unreadable); otherwise a one-line warning naming the ports and the range.
std::string ephemeralPortWarning(int domain_id);

/// A domain id held for as long as this object lives: an flock'ed file per id under /tmp,
/// released when the process ends however it ends, so runs on one host pick different ids.
class DomainLock {
 public:
  /// requested = 0: a random free id in [kAutoDomainFirst, kAutoDomainLast]; throws
  /// std::runtime_error when all are held. Otherwise that id (validated), locked if free and
  /// used even if another run holds it.
  explicit DomainLock(int requested = 0);
  ~DomainLock();
  DomainLock(const DomainLock&) = delete;
  DomainLock& operator=(const DomainLock&) = delete;
  int id() const { return id_; }

 private:
  bool tryLock(int id);
  int id_ = 0;
  int fd_ = -1;
};

}  // namespace rovercosim::transport
