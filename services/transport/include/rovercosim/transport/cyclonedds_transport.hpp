// Cyclone DDS 0.10 backend: one participant per transport (C API wrapped in small RAII handles).
// Vendor headers stay in the .cpp so node code compiles without them.
#pragma once

#include <memory>

#include "rovercosim/services/transport.hpp"
#include "rovercosim/transport/dds_options.hpp"

namespace rovercosim::transport {

/// A Cyclone DDS participant on `domain_id` ([0, 232]).
class CycloneDdsTransport final : public services::Transport {
 public:
  explicit CycloneDdsTransport(int domain_id, DdsOptions options = ddsOptionsFromEnvironment());
  ~CycloneDdsTransport() override;

  std::string vendor() const override { return "cyclonedds"; }
  int domainId() const override;

#define ROVERCOSIM_CYCLONEDDS_FACTORY(Type)                                                       \
  std::unique_ptr<services::Writer<services::Type>> createWriter(const services::Type*) override; \
  std::unique_ptr<services::Reader<services::Type>> createReader(const services::Type*) override;
  ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_CYCLONEDDS_FACTORY)
#undef ROVERCOSIM_CYCLONEDDS_FACTORY

  struct Impl;  ///< participant, topics (shared with writers/readers)

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace rovercosim::transport
