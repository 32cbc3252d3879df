#include "heartbeat.hpp"

#include <unistd.h>

#include <cstdlib>
#include <string>

#include "rovercosim/messages/topics.hpp"
#include "rovercosim/transport/factory.hpp"

namespace rovercosim::distributed::detail {

transport::DdsOptions taggedOptions(Role role) {
  transport::DdsOptions o = transport::ddsOptionsFromEnvironment();
  o.endpoint_tag = messages::roleName(role);
  return o;
}

std::unique_ptr<transport::Transport> ownStatusTransport(const transport::Transport& data, const std::string& vendor,
                                                         int domain_id, Role role) {
  transport::DdsOptions o = taggedOptions(role);
  if (vendor != "fastdds" || !o.fastdds_shared_memory || data.secure()) return nullptr;
  // Diagnosis only: heartbeats on the data participant as before issue 28, to reproduce the
  // shared stall of shared memory (docs/NOTES.md).
  const char* shared = std::getenv("ROVERCOSIM_HEARTBEAT_PARTICIPANT");
  if (shared != nullptr && std::string(shared) == "shared") return nullptr;
  o.fastdds_shared_memory = false;
  return transport::makeTransport(vendor, domain_id, o);
}

Heartbeat::Heartbeat(transport::Transport& transport, Role role, std::chrono::milliseconds period)
    : writer_(transport.writer<NodeStatus>()), period_(period) {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  status_.role = role;
  status_.vendor = transport.vendor();
  status_.node_name = messages::roleName(role) + "@" + host + ":" + std::to_string(::getpid());
  status_.state = NodeState::kStarting;
  thread_ = std::thread([this] { loop(); });
}

Heartbeat::~Heartbeat() { stop(); }

void Heartbeat::setRunId(std::uint64_t run_id) {
  std::lock_guard lock(mutex_);
  status_.run_id = run_id;
}

void Heartbeat::setState(NodeState state, std::string report) {
  {
    std::lock_guard lock(mutex_);
    status_.state = state;
    status_.message = std::move(report);
    kicked_ = true;
  }
  cv_.notify_one();
}

void Heartbeat::setReport(std::string report) {
  std::lock_guard lock(mutex_);
  status_.message = std::move(report);
}

void Heartbeat::kick() {
  {
    std::lock_guard lock(mutex_);
    kicked_ = true;
  }
  cv_.notify_one();
}

void Heartbeat::stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
  }
  cv_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void Heartbeat::beat() {
  const std::lock_guard write_lock(write_mutex_);
  publish();
}

void Heartbeat::publish() {
  NodeStatus copy;
  {
    const std::lock_guard lock(mutex_);
    status_.step = step_.load(std::memory_order_relaxed);
    ++status_.sequence;
    copy = status_;
  }
  try {
    writer_->write(copy);
  } catch (const std::exception&) {
    // A blocked status write must not kill the node; the coordinator sees the silence.
  }
}

void Heartbeat::loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    kicked_ = false;
    lock.unlock();
    {
      const std::lock_guard write_lock(write_mutex_);
      publish();
    }
    lock.lock();
    if (stopping_ && !kicked_) return;  // a state set just before stop() still goes out
    if (!kicked_) cv_.wait_for(lock, period_, [this] { return kicked_ || stopping_; });
    if (stopping_ && !kicked_) return;
  }
}

}  // namespace rovercosim::distributed::detail
