// Cyclone DDS generated C types <-> domain structs (private to the transport library).
#pragma once

#include <rovercosim/idl/cyclonedds/rovercosim.h>

#include "rovercosim/transport/transport.hpp"

namespace rovercosim::transport::cyclonedds {

/// Generated C type and its topic descriptor for a domain struct.
template <class T> struct IdlOf;
#define ROVERCOSIM_CYCLONE_IDL_OF(Type)                                              \
  template <> struct IdlOf<messages::Type> {                                          \
    using Sample = ::rovercosim_idl_##Type;                                           \
    static const dds_topic_descriptor_t* descriptor() { return &::rovercosim_idl_##Type##_desc; } \
  };                                                                                  \
  /** Fills `out`; its strings point into `in`, which must outlive it. */             \
  void toIdl(const messages::Type& in, ::rovercosim_idl_##Type& out);                  \
  void fromIdl(const ::rovercosim_idl_##Type& in, messages::Type& out);
ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_CYCLONE_IDL_OF)
#undef ROVERCOSIM_CYCLONE_IDL_OF

}  // namespace rovercosim::transport::cyclonedds
