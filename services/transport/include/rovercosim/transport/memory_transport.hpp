// In-memory transport: many MemoryTransport objects attach to one shared MemoryBus, in one
// process (monolithic runs and tests). Same semantics as the DDS backends for what the nodes
// rely on: FIFO per writer and reader, durable topics replay the last sample of each live writer
// to a late-joining reader, keep-last 32 for status, keep-all for step data. Thread-safe.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "rovercosim/transport/transport.hpp"

namespace rovercosim::transport {

/// The shared medium of MemoryTransports: one channel per topic name, created on first use.
class MemoryBus {
 public:
  MemoryBus() = default;
  MemoryBus(const MemoryBus&) = delete;
  MemoryBus& operator=(const MemoryBus&) = delete;

  /// Channel of a topic (internal): the one stored under `topic`, made by `make` on first use.
  /// The caller knows the channel's type from the topic name (one type per topic).
  std::shared_ptr<void> channel(std::string_view topic, std::shared_ptr<void> (*make)());

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<void>, std::less<>> channels_;
};

/// A participant on a MemoryBus. Writers and readers keep the bus alive.
class MemoryTransport final : public Transport {
 public:
  /// Attaches to `bus` (must not be null); its endpoints carry `endpoint_tag` (transport.hpp).
  explicit MemoryTransport(std::shared_ptr<MemoryBus> bus, std::string endpoint_tag = {});

  std::string vendor() const override { return "memory"; }
  int domainId() const override { return 0; }

#define ROVERCOSIM_MEMORY_FACTORY(Type)                                                      \
  std::unique_ptr<Writer<messages::Type>> createWriter(const messages::Type*) override; \
  std::unique_ptr<Reader<messages::Type>> createReader(const messages::Type*) override;
  ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_MEMORY_FACTORY)
#undef ROVERCOSIM_MEMORY_FACTORY

 private:
  std::shared_ptr<MemoryBus> bus_;
  std::string tag_;
};

}  // namespace rovercosim::transport
