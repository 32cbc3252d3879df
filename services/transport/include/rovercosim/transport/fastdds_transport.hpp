// Fast DDS 2.9 backend: one DomainParticipant per transport (DDS C++ API). Vendor headers stay
// in the .cpp so node code compiles without them.
#pragma once

#include <memory>

#include "rovercosim/transport/transport.hpp"
#include "rovercosim/transport/dds_options.hpp"

namespace rovercosim::transport {

/// A Fast DDS participant on `domain_id` ([0, 232]).
class FastDdsTransport final : public Transport {
 public:
  explicit FastDdsTransport(int domain_id, DdsOptions options = ddsOptionsFromEnvironment());
  ~FastDdsTransport() override;

  std::string vendor() const override { return "fastdds"; }
  int domainId() const override;
  std::string discoveryReport() const override;
  double unauthenticatedForS() const override;
  bool secure() const override;

#define ROVERCOSIM_FASTDDS_FACTORY(Type)                                                       \
  std::unique_ptr<Writer<messages::Type>> createWriter(const messages::Type*) override; \
  std::unique_ptr<Reader<messages::Type>> createReader(const messages::Type*) override;
  ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_FASTDDS_FACTORY)
#undef ROVERCOSIM_FASTDDS_FACTORY

  struct Impl;  ///< participant, publisher, subscriber, topics (shared with writers/readers)

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace rovercosim::transport
