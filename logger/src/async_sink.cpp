#include "rovercosim/logger/async_sink.hpp"

#include <stdexcept>
#include <string>

namespace rovercosim::logger {

AsyncStepSink::AsyncStepSink(std::vector<std::unique_ptr<StepSink>> sinks, std::size_t capacity, std::size_t batch)
    : sinks_(std::move(sinks)), ring_(capacity), batch_(batch) {
  if (capacity == 0 || batch == 0 || batch > capacity) {
    throw std::invalid_argument("AsyncStepSink: batch = " + std::to_string(batch) + " not in [1, capacity = " +
                                std::to_string(capacity) + "]");
  }
  writer_ = std::thread([this] { writerLoop(); });
}

AsyncStepSink::~AsyncStepSink() {
  try {
    close();
  } catch (...) {
    // Reported by close() when called; a destructor must not throw.
  }
}

void AsyncStepSink::onStep(const StepRecord& record) {
  std::unique_lock lock(mutex_);
  if (closing_) throw std::logic_error("AsyncStepSink::onStep after close()");
  room_.wait(lock, [&] { return count_ < ring_.size() || error_; });
  if (error_) std::rethrow_exception(error_);
  // The slot at the tail is not among those the writer reads ([head_, head_ + count_)).
  ring_[(head_ + count_) % ring_.size()] = record;
  ++count_;
  const bool wake = count_ == batch_;
  lock.unlock();
  if (wake) work_.notify_one();
}

void AsyncStepSink::feed(std::size_t first, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const StepRecord& r = ring_[(first + i) % ring_.size()];
    for (auto& sink : sinks_) sink->onStep(r);
  }
}

void AsyncStepSink::writerLoop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    work_.wait(lock, [&] { return count_ >= batch_ || closing_; });
    if (count_ == 0) return;  // closing, nothing left
    // Everything queued now, fed without the lock: onStep keeps filling the free slots meanwhile.
    const std::size_t first = head_, n = count_;
    lock.unlock();
    try {
      feed(first, n);
    } catch (...) {
      lock.lock();
      error_ = std::current_exception();
      room_.notify_all();
      return;
    }
    lock.lock();
    head_ = (first + n) % ring_.size();
    count_ -= n;
    room_.notify_all();
  }
}

void AsyncStepSink::close() {
  {
    std::lock_guard lock(mutex_);
    if (closed_) return;
    closed_ = closing_ = true;
  }
  work_.notify_one();
  writer_.join();
  if (error_) std::rethrow_exception(error_);  // the sinks stay open: a failed recording is not finished
  for (auto& sink : sinks_) sink->close();
}

}  // namespace rovercosim::logger
