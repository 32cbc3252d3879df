// The one place where Fast DDS generated types and domain structs meet.
#include "fastdds_convert.hpp"

#include "rovercosim/messages/checks.hpp"

namespace rovercosim::transport::fastdds {

// Generated accessors: out.f(value) sets, in.f() gets; arrays are std::array of the same
// element type and size as the domain's, which the assignment checks at compile time.
#define TO_V(f) out.f(in.f);
#define TO_A(f) out.f(in.f);
#define TO_S(f) out.f(in.f);
#define TO_E(f) out.f(static_cast<std::uint8_t>(in.f));
#define FROM_V(f) out.f = in.f();
#define FROM_A(f) out.f = in.f();
#define FROM_S(f) out.f = in.f();
#define FROM_E(f) \
  out.f = messages::decodeEnum<decltype(out.f)>(in.f(), std::string(type_name) + "." #f);

#define ROVERCOSIM_FASTDDS_CONVERT(Type)                                         \
  void toIdl(const messages::Type& in, ::rovercosim::idl::Type& out) {            \
    ROVERCOSIM_FIELDS_##Type(TO_V, TO_A, TO_S, TO_E)                              \
  }                                                                               \
  void fromIdl(const ::rovercosim::idl::Type& in, messages::Type& out) {          \
    [[maybe_unused]] constexpr std::string_view type_name = #Type;                \
    ROVERCOSIM_FIELDS_##Type(FROM_V, FROM_A, FROM_S, FROM_E)                       \
  }
ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_FASTDDS_CONVERT)

}  // namespace rovercosim::transport::fastdds
