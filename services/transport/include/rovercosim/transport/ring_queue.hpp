// A FIFO on a ring that keeps its storage, for queues of step samples. A std::deque of them
// (about 1 kB each, one per deque block) allocates and frees a block per sample, several per step.
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace rovercosim::transport {

template <class T> class RingQueue {
 public:
  bool empty() const { return count_ == 0; }
  std::size_t size() const { return count_; }
  /// The oldest sample; the queue must not be empty.
  T& front() { return slots_[head_]; }
  const T& front() const { return slots_[head_]; }
  void pop_front() {
    head_ = (head_ + 1) % slots_.size();
    --count_;
  }
  void push_back(const T& sample) {
    if (count_ == slots_.size()) grow();
    slots_[(head_ + count_) % slots_.size()] = sample;
    ++count_;
  }

 private:
  void grow() {
    std::vector<T> bigger(std::max<std::size_t>(8, 2 * slots_.size()));
    for (std::size_t i = 0; i < count_; ++i) bigger[i] = std::move(slots_[(head_ + i) % slots_.size()]);
    slots_ = std::move(bigger);
    head_ = 0;
  }

  std::vector<T> slots_;
  std::size_t head_ = 0, count_ = 0;
};

}  // namespace rovercosim::transport
