#include "rovercosim/transport/memory_transport.hpp"

#include "rovercosim/transport/ring_queue.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <stdexcept>
#include <vector>

namespace rovercosim::transport {
namespace {


/// History depth per reader queue for a QoS class (0 = unbounded), as in qosDescription().
template <class T> constexpr std::size_t readerDepth() {
  switch (TopicTraits<T>::qos) {
    case QosClass::kConfiguration: return 1;
    case QosClass::kStepData: return 0;
    case QosClass::kStatus: return 32;
    case QosClass::kObserver: return 1;
  }
  return 0;
}

/// One reader's FIFO. Keep-last queues drop their oldest sample when full.
template <class T> struct ReaderQueue {
  std::mutex mutex;
  std::condition_variable ready;
  RingQueue<T> samples;

  void push(const T& sample) {
    {
      const std::lock_guard lock(mutex);
      constexpr std::size_t depth = readerDepth<T>();
      if (depth != 0 && samples.size() >= depth) samples.pop_front();
      samples.push_back(sample);
    }
    ready.notify_all();
  }
};

/// One reader of a channel: its queue and its transport's tag.
template <class T> struct ReaderEntry {
  std::weak_ptr<ReaderQueue<T>> queue;
  std::string tag;
};

/// All readers and writers of one topic.
template <class T> struct Channel {
  std::mutex mutex;
  std::vector<ReaderEntry<T>> readers;
  /// Durable topics: last sample of each live writer, replayed to late joiners.
  std::map<std::uint64_t, T> durable;
  std::uint64_t next_writer_id = 0;
  std::map<std::uint64_t, std::string> writers;  ///< live writers' tags by id

  static std::shared_ptr<void> make() { return std::make_shared<Channel<T>>(); }

  std::vector<std::string> liveReaderTags() {
    const std::lock_guard lock(mutex);
    std::vector<std::string> tags;
    for (const auto& r : readers) {
      if (!r.queue.expired()) tags.push_back(r.tag);
    }
    return tags;
  }
  std::vector<std::string> writerTags() {
    const std::lock_guard lock(mutex);
    std::vector<std::string> tags;
    for (const auto& [id, tag] : writers) tags.push_back(tag);
    return tags;
  }
};

template <class T> std::shared_ptr<Channel<T>> channelOf(MemoryBus& bus) {
  return std::static_pointer_cast<Channel<T>>(bus.channel(TopicTraits<T>::name, &Channel<T>::make));
}

template <class T> class MemoryWriter final : public Writer<T> {
 public:
  MemoryWriter(std::shared_ptr<Channel<T>> channel, const std::string& tag) : channel_(std::move(channel)) {
    const std::lock_guard lock(channel_->mutex);
    id_ = channel_->next_writer_id++;
    channel_->writers.emplace(id_, tag);
  }
  ~MemoryWriter() override {
    const std::lock_guard lock(channel_->mutex);
    channel_->writers.erase(id_);
    channel_->durable.erase(id_);
  }
  MemoryWriter(const MemoryWriter&) = delete;
  MemoryWriter& operator=(const MemoryWriter&) = delete;

  void write(const T& sample) override {
    // Fan out under the channel lock so every reader sees one global order per writer and a
    // reader joining concurrently gets either the durable replay or the live sample, not both.
    const std::lock_guard lock(channel_->mutex);
    if constexpr (TopicTraits<T>::qos == QosClass::kConfiguration) channel_->durable[id_] = sample;
    auto& readers = channel_->readers;
    readers.erase(std::remove_if(readers.begin(), readers.end(), [](const auto& r) { return r.queue.expired(); }),
                  readers.end());
    for (const auto& r : readers) {
      if (auto queue = r.queue.lock()) queue->push(sample);
    }
  }

  std::size_t matchedReaders() const override { return channel_->liveReaderTags().size(); }
  std::vector<std::string> matchedReaderTags() const override { return channel_->liveReaderTags(); }

 private:
  std::shared_ptr<Channel<T>> channel_;
  std::uint64_t id_ = 0;
};

template <class T> class MemoryReader final : public Reader<T> {
 public:
  MemoryReader(std::shared_ptr<Channel<T>> channel, const std::string& tag)
      : channel_(std::move(channel)), queue_(std::make_shared<ReaderQueue<T>>()) {
    const std::lock_guard lock(channel_->mutex);
    for (const auto& [id, sample] : channel_->durable) queue_->push(sample);
    channel_->readers.push_back({queue_, tag});
  }

  bool take(T& sample) override {
    const std::lock_guard lock(queue_->mutex);
    if (queue_->samples.empty()) return false;
    sample = std::move(queue_->samples.front());
    queue_->samples.pop_front();
    return true;
  }

  bool waitForData(std::chrono::nanoseconds timeout) override {
    std::unique_lock lock(queue_->mutex);
    // wait_until on steady_clock: wait_for with a huge duration could overflow.
    const auto now = std::chrono::steady_clock::now();
    const auto limit = std::chrono::steady_clock::time_point::max() - now;
    if (timeout >= limit) {
      queue_->ready.wait(lock, [&] { return !queue_->samples.empty(); });
      return true;
    }
    return queue_->ready.wait_until(lock, now + timeout, [&] { return !queue_->samples.empty(); });
  }

  std::size_t matchedWriters() const override {
    const std::lock_guard lock(channel_->mutex);
    return channel_->writers.size();
  }
  std::vector<std::string> matchedWriterTags() const override { return channel_->writerTags(); }

 private:
  std::shared_ptr<Channel<T>> channel_;
  std::shared_ptr<ReaderQueue<T>> queue_;
};

}  // namespace

std::shared_ptr<void> MemoryBus::channel(std::string_view topic, std::shared_ptr<void> (*make)()) {
  const std::lock_guard lock(mutex_);
  auto it = channels_.find(topic);
  if (it == channels_.end()) it = channels_.emplace(std::string(topic), make()).first;
  return it->second;
}

MemoryTransport::MemoryTransport(std::shared_ptr<MemoryBus> bus, std::string endpoint_tag)
    : bus_(std::move(bus)), tag_(std::move(endpoint_tag)) {
  if (!bus_) throw std::invalid_argument("MemoryTransport: bus = null, allowed: a MemoryBus");
}

#define ROVERCOSIM_MEMORY_FACTORY(Type)                                                           \
  std::unique_ptr<Writer<messages::Type>> MemoryTransport::createWriter(const messages::Type*) { \
    return std::make_unique<MemoryWriter<messages::Type>>(channelOf<messages::Type>(*bus_), tag_); \
  }                                                                                               \
  std::unique_ptr<Reader<messages::Type>> MemoryTransport::createReader(const messages::Type*) { \
    return std::make_unique<MemoryReader<messages::Type>>(channelOf<messages::Type>(*bus_), tag_); \
  }
ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_MEMORY_FACTORY)
#undef ROVERCOSIM_MEMORY_FACTORY

}  // namespace rovercosim::transport
