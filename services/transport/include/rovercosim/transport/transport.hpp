// The one transport interface of the co-simulation. Backends: in-memory (monolithic runs and
// tests), Fast DDS and Cyclone DDS (src/memory, src/fastdds, src/cyclonedds). Node code only
// ever sees this. Topic names and QoS classes come with the topic types (messages/topics.hpp).
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rovercosim/messages/topics.hpp"

namespace rovercosim::transport {

using messages::QosClass;
using messages::TopicTraits;

/// Every endpoint a transport creates carries its tag (DdsOptions::endpoint_tag; on DDS the
/// endpoint's USER_DATA, "rovercosim:role=" + tag), so that a node can tell the run's own peers
/// from anyone else on the domain: a writer counts the roles of its matched readers, not their
/// number (an outside reader must not stand in for the logger). An endpoint of a program that
/// sets no such USER_DATA (an external controller written against the IDL only, ddsperf, a
/// monitoring tool) reports the empty tag.
inline constexpr std::string_view kEndpointTagPrefix = "rovercosim:role=";

/// The USER_DATA bytes of `tag` (empty for the empty tag).
std::vector<unsigned char> userDataOfTag(std::string_view tag);
/// The tag in USER_DATA `bytes`: "" unless they start with kEndpointTagPrefix.
std::string tagOfUserData(const unsigned char* bytes, std::size_t size);

/// Writes samples of one topic.
template <class T> class Writer {
 public:
  virtual ~Writer() = default;
  /// Publishes a sample; blocks only as reliable flow control requires.
  virtual void write(const T& sample) = 0;
  /// Number of matched readers right now.
  virtual std::size_t matchedReaders() const = 0;
  /// The tags of the matched readers right now, one entry per reader ("" for untagged ones).
  virtual std::vector<std::string> matchedReaderTags() const = 0;
};

/// Reads samples of one topic, in the order they were written by each writer.
template <class T> class Reader {
 public:
  virtual ~Reader() = default;
  /// Takes the next sample if there is one (non-blocking).
  virtual bool take(T& sample) = 0;
  /// Blocks until a sample is available or the timeout passes; true if one is available.
  virtual bool waitForData(std::chrono::nanoseconds timeout) = 0;
  /// Number of matched writers right now.
  virtual std::size_t matchedWriters() const = 0;
  /// The tags of the matched writers right now, one entry per writer ("" for untagged ones).
  virtual std::vector<std::string> matchedWriterTags() const = 0;
};

/// A participant on one domain. Creates typed writers and readers.
class Transport {
 public:
  virtual ~Transport() = default;
  /// "memory", "fastdds" or "cyclonedds".
  virtual std::string vendor() const = 0;
  /// Domain id of this participant (0 for memory).
  virtual int domainId() const = 0;
  /// What discovery found so far, for people waiting on peers (Fast DDS: "discovered N
  /// participant(s), authenticated M" under DDS Security); "" where the backend does not say.
  virtual std::string discoveryReport() const { return {}; }
  /// Under DDS Security: the longest a participant this one discovered has been waiting for
  /// authentication, s (0 when none waits, or the backend does not say).
  virtual double unauthenticatedForS() const { return 0.0; }
  /// Its participant runs DDS Security (where the backend says: Fast DDS; false otherwise).
  virtual bool secure() const { return false; }

#define ROVERCOSIM_DECLARE_FACTORY(Type)                                                    \
  virtual std::unique_ptr<Writer<messages::Type>> createWriter(const messages::Type*) = 0;  \
  virtual std::unique_ptr<Reader<messages::Type>> createReader(const messages::Type*) = 0;
  ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_DECLARE_FACTORY)
#undef ROVERCOSIM_DECLARE_FACTORY

  /// Typed convenience: transport.writer<messages::WheelKinematics>().
  template <class T> std::unique_ptr<Writer<T>> writer() { return createWriter(static_cast<const T*>(nullptr)); }
  template <class T> std::unique_ptr<Reader<T>> reader() { return createReader(static_cast<const T*>(nullptr)); }
};

/// Human-readable description of the QoS of a class (for docs and `--help`).
std::string qosDescription(QosClass qos);

}  // namespace rovercosim::transport
