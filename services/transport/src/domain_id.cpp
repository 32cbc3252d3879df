#include "rovercosim/transport/domain_id.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>
#include <stdexcept>

#include "rovercosim/transport/dds_options.hpp"

namespace rovercosim::transport {

namespace {

/// RTPS well-known ports (DDSI-RTPS 2.x §9.6.1.1, PB 7400, DG 250, PG 2, d0 0, d1 10, d2 1,
/// d3 11): multicast discovery and user traffic, then unicast for participant index p.
int lowestPort(int domain_id) { return 7400 + 250 * domain_id; }
int highestPort(int domain_id, int participants) { return 7400 + 250 * domain_id + 11 + 2 * (participants - 1); }

}  // namespace

std::string ephemeralPortWarning(int domain_id) {
  int first = 32768;
  int last = 60999;
  std::ifstream range("/proc/sys/net/ipv4/ip_local_port_range");
  int a = 0;
  int b = 0;
  if (range >> a >> b && a > 0 && b >= a) {
    first = a;
    last = b;
  }
  const int lo = lowestPort(domain_id);
  const int hi = highestPort(domain_id, 50);
  if (hi < first || lo > last) return {};
  return "DDS domain " + std::to_string(domain_id) + " uses ports " + std::to_string(lo) + "-" + std::to_string(hi) +
         ", inside the ephemeral port range " + std::to_string(first) + "-" + std::to_string(last) +
         ": a bind may fail with \"address in use\" at random; domain ids 0-" + std::to_string(kMaxPortSafeDomainId) +
         " avoid it";
}

namespace {

std::string lockPath(int id) { return "/tmp/rovercosim-domain-" + std::to_string(id) + ".lock"; }

/// flock on an open file of `path`, and the path still names that file: a lock taken on a file
/// another process unlinked meanwhile is no lock (it removes its file on exit, see below).
bool lockHeld(int fd, const std::string& path) {
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) return false;
  struct stat by_fd {}, by_path {};
  return ::fstat(fd, &by_fd) == 0 && ::stat(path.c_str(), &by_path) == 0 && by_fd.st_ino == by_path.st_ino &&
         by_fd.st_dev == by_path.st_dev;
}

/// Removes the lock files nobody holds (left by a process that was killed).
void removeStaleLocks(int own_id) {
  for (int id = 0; id <= kMaxDomainId; ++id) {
    if (id == own_id) continue;
    const std::string path = lockPath(id);
    const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) continue;
    if (lockHeld(fd, path)) ::unlink(path.c_str());  // unlinked while held: a racing opener re-checks
    ::close(fd);
  }
}

}  // namespace

DomainLock::DomainLock(int requested) {
  if (requested != 0) {
    validateDomainId(requested);
    id_ = requested;
    tryLock(requested);  // best effort: an explicit id is used even if another run holds it
    removeStaleLocks(requested);
    return;
  }
  using Clock = std::chrono::steady_clock;
  std::mt19937 rng(static_cast<unsigned>(::getpid()) ^ static_cast<unsigned>(Clock::now().time_since_epoch().count()));
  std::uniform_int_distribution<int> pick(kAutoDomainFirst, kAutoDomainLast);
  for (int attempt = 0; attempt < 16 * (kAutoDomainLast - kAutoDomainFirst + 1); ++attempt) {
    const int id = pick(rng);
    if (tryLock(id)) {
      id_ = id;
      removeStaleLocks(id);
      return;
    }
  }
  throw std::runtime_error("no free DDS domain id in [" + std::to_string(kAutoDomainFirst) + ", " +
                           std::to_string(kAutoDomainLast) + "] (all locked under /tmp/rovercosim-domain-*.lock)");
}

DomainLock::~DomainLock() {
  if (fd_ < 0) return;
  // Remove the file while still holding it, so no run finds it locked-but-gone (lockHeld).
  ::unlink(lockPath(id_).c_str());
  ::close(fd_);
}

bool DomainLock::tryLock(int id) {
  const std::string path = lockPath(id);
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) return false;
  if (!lockHeld(fd, path)) {
    ::close(fd);
    return false;
  }
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
  return true;
}

}  // namespace rovercosim::transport
