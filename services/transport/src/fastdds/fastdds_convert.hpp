// Fast DDS generated types <-> domain structs (private to the transport library).
#pragma once

#include <rovercosim/idl/fastdds/rovercosim.h>
#include <rovercosim/idl/fastdds/rovercosimPubSubTypes.h>

#include "rovercosim/transport/transport.hpp"

namespace rovercosim::transport::fastdds {

/// Generated type and its TopicDataType for a domain struct.
template <class T> struct IdlOf;
#define ROVERCOSIM_FASTDDS_IDL_OF(Type)                            \
  template <> struct IdlOf<messages::Type> {                        \
    using Sample = ::rovercosim::idl::Type;                         \
    using PubSubType = ::rovercosim::idl::Type##PubSubType;         \
  };                                                                \
  void toIdl(const messages::Type& in, ::rovercosim::idl::Type& out); \
  void fromIdl(const ::rovercosim::idl::Type& in, messages::Type& out);
ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_FASTDDS_IDL_OF)
#undef ROVERCOSIM_FASTDDS_IDL_OF

}  // namespace rovercosim::transport::fastdds
