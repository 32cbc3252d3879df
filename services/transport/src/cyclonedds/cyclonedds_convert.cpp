// The one place where Cyclone DDS generated C types and domain structs meet.
#include "cyclonedds_convert.hpp"

#include <algorithm>
#include <iterator>

#include "rovercosim/messages/checks.hpp"

namespace rovercosim::transport::cyclonedds {
namespace {

// Copies a fixed C array to a std::array of the same element type and size (checked).
template <class E, std::size_t N, class F, std::size_t M>
void copyArray(const F (&from)[M], std::array<E, N>& to) {
  static_assert(N == M && std::is_same_v<E, F>, "IDL array differs from the domain struct");
  std::copy(std::begin(from), std::end(from), to.begin());
}
template <class E, std::size_t N, class F, std::size_t M>
void copyArray(const std::array<E, N>& from, F (&to)[M]) {
  static_assert(N == M && std::is_same_v<E, F>, "IDL array differs from the domain struct");
  std::copy(from.begin(), from.end(), std::begin(to));
}

}  // namespace

// Strings are not copied on the way out: the C sample only lives for one dds_write call.
#define TO_V(f) out.f = in.f;
#define TO_A(f) copyArray(in.f, out.f);
#define TO_S(f) out.f = const_cast<char*>(in.f.c_str());
#define TO_E(f) out.f = static_cast<std::uint8_t>(in.f);
#define FROM_V(f) out.f = in.f;
#define FROM_A(f) copyArray(in.f, out.f);
#define FROM_S(f) out.f = in.f != nullptr ? in.f : "";
#define FROM_E(f) \
  out.f = messages::decodeEnum<decltype(out.f)>(in.f, std::string(type_name) + "." #f);

#define ROVERCOSIM_CYCLONE_CONVERT(Type)                                        \
  void toIdl(const messages::Type& in, ::rovercosim_idl_##Type& out) {           \
    ROVERCOSIM_FIELDS_##Type(TO_V, TO_A, TO_S, TO_E)                             \
  }                                                                              \
  void fromIdl(const ::rovercosim_idl_##Type& in, messages::Type& out) {         \
    [[maybe_unused]] constexpr std::string_view type_name = #Type;               \
    ROVERCOSIM_FIELDS_##Type(FROM_V, FROM_A, FROM_S, FROM_E)                      \
  }
ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_CYCLONE_CONVERT)

}  // namespace rovercosim::transport::cyclonedds
