// Cyclone DDS 0.10 backend: one participant per transport (C API wrapped in small RAII handles).
// Vendor headers stay in the .cpp so node code compiles without them.
#pragma once

#include <memory>

#include "rovercosim/transport/transport.hpp"
#include "rovercosim/transport/dds_options.hpp"

namespace rovercosim::transport {

/// A Cyclone DDS participant on `domain_id` ([0, 232]).
class CycloneDdsTransport final : public Transport {
 public:
  explicit CycloneDdsTransport(int domain_id, DdsOptions options = ddsOptionsFromEnvironment());
  ~CycloneDdsTransport() override;

  std::string vendor() const override { return "cyclonedds"; }
  int domainId() const override;

#define ROVERCOSIM_CYCLONEDDS_FACTORY(Type)                                                       \
  std::unique_ptr<Writer<messages::Type>> createWriter(const messages::Type*) override; \
  std::unique_ptr<Reader<messages::Type>> createReader(const messages::Type*) override;
  ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_CYCLONEDDS_FACTORY)
#undef ROVERCOSIM_CYCLONEDDS_FACTORY

  struct Impl;  ///< participant, topics (shared with writers/readers)

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace rovercosim::transport
