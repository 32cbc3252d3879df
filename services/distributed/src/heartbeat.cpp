#include "heartbeat.hpp"

#include <unistd.h>

#include "rovercosim/messages/topics.hpp"

namespace rovercosim::distributed::detail {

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

void Heartbeat::loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    status_.step = step_.load(std::memory_order_relaxed);
    ++status_.sequence;
    const NodeStatus copy = status_;
    kicked_ = false;
    lock.unlock();
    try {
      writer_->write(copy);
    } catch (const std::exception&) {
      // A blocked status write must not kill the node; the coordinator sees the silence.
    }
    lock.lock();
    if (stopping_ && !kicked_) return;  // a state set just before stop() still goes out
    if (!kicked_) cv_.wait_for(lock, period_, [this] { return kicked_ || stopping_; });
    if (stopping_ && !kicked_) return;
  }
}

}  // namespace rovercosim::distributed::detail
