// The topic schema as the text the code generators read: the DDS IDL of every topic (for
// fastddsgen and idlc) and the protobuf messages of the four recorded step topics (for protoc).
// Both are printed from the field lists at build time (messages/tools/schema_gen.cpp), so a field
// added to a list reaches the wire and the recordings with no other edit. Mapping:
//   std::uint64_t -> unsigned long long / uint64     double -> double / double
//   std::int32_t  -> long / int32                    std::string -> string (IDL only)
//   enum          -> octet holding its value (IDL only; EnumTraits<>::max is the largest)
//   std::array<T, N> -> T name[N] / repeated T
// Every IDL struct is @final (plain XCDR1, no DHEADER: both vendors interoperate) and keyless.
#pragma once

#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>

#include "rovercosim/messages/topics.hpp"

namespace rovercosim::messages {
namespace detail {

template <class T> inline constexpr bool kIsArray = requires { std::tuple_size<T>::value; };

template <class T> constexpr std::string_view idlType() {
  if constexpr (std::is_enum_v<T>) return "octet";
  else if constexpr (std::is_same_v<T, std::string>) return "string";
  else if constexpr (std::is_same_v<T, double>) return "double";
  else if constexpr (std::is_same_v<T, std::int32_t>) return "long";
  else if constexpr (std::is_same_v<T, std::uint64_t>) return "unsigned long long";
  else static_assert(sizeof(T) == 0, "a field type without an IDL mapping");
}

template <class T> constexpr std::string_view protoType() {
  if constexpr (std::is_same_v<T, double>) return "double";
  else if constexpr (std::is_same_v<T, std::int32_t>) return "int32";
  else if constexpr (std::is_same_v<T, std::uint64_t>) return "uint64";
  else static_assert(sizeof(T) == 0, "a step-topic field type without a protobuf mapping");
}

/// A field's name in IDL: a keyword gets a leading underscore, which the generated code drops.
inline std::string idlName(std::string_view name) {
  static constexpr std::string_view kKeywords[] = {
      "abstract", "any",   "attribute", "boolean", "case",     "char",     "const",   "context", "default",
      "double",   "enum",  "exception", "factory", "false",    "fixed",    "float",   "in",      "inout",
      "interface", "long", "map",       "module",  "native",   "object",   "octet",   "oneway",  "out",
      "raises",   "readonly", "sequence", "short", "string",   "struct",   "switch",  "true",    "typedef",
      "union",    "unsigned", "valuetype", "void", "wchar",    "wstring"};
  std::string out(name);
  for (std::string_view k : kKeywords) {
    if (k == name) out.insert(out.begin(), '_');  // (not "_" + s: GCC 12 warns -Wrestrict on it)
  }
  return out;
}

template <class Topic> void idlStruct(std::ostringstream& out) {
  out << "@final\nstruct " << TopicTraits<Topic>::type_name << " {\n";
  const Topic sample{};
  forEachField(sample, [&](std::string_view name, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (kIsArray<T>) {
      out << "  " << idlType<typename T::value_type>() << ' ' << idlName(name) << '[' << std::tuple_size_v<T>
          << "];\n";
    } else {
      out << "  " << idlType<T>() << ' ' << idlName(name) << ";\n";
    }
  });
  out << "};\n\n";
}

template <class Topic> void protoMessage(std::ostringstream& out) {
  out << "// Topic " << TopicTraits<Topic>::name << ".\nmessage " << TopicTraits<Topic>::type_name << " {\n";
  const Topic sample{};
  int number = 0;
  forEachField(sample, [&](std::string_view name, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (kIsArray<T>) {
      out << "  repeated " << protoType<typename T::value_type>() << ' ' << name << " = " << ++number << ";\n";
    } else {
      out << "  " << protoType<T>() << ' ' << name << " = " << ++number << ";\n";
    }
  });
  out << "}\n\n";
}

}  // namespace detail

/// The DDS IDL of every topic, module rovercosim::idl, one @final struct per topic in list order.
inline std::string idlText() {
  std::ostringstream out;
  out << "// DDS topics of the co-simulation, printed from the field lists of\n"
         "// messages/include/rovercosim/messages/topics.hpp and wheel.hpp (schema_text.hpp): do not edit.\n"
         "// Array sizes are literals (fastddsgen 2.3 emits uncompilable code for IDL constants used as\n"
         "// array bounds inside nested modules).\n\n"
         "module rovercosim {\nmodule idl {\n\n";
#define ROVERCOSIM_IDL_STRUCT_(Type) detail::idlStruct<Type>(out);
  ROVERCOSIM_FOR_EACH_TOPIC(ROVERCOSIM_IDL_STRUCT_)
#undef ROVERCOSIM_IDL_STRUCT_
  out << "};  // module idl\n};  // module rovercosim\n";
  return out.str();
}

/// The protobuf messages of the four step topics, fields numbered 1, 2, ... in list order (a
/// field is only ever added at the end of a list, so a recording stays readable).
inline std::string protoStepTopicsText() {
  std::ostringstream out;
#define ROVERCOSIM_PROTO_MESSAGE_(Type) detail::protoMessage<Type>(out);
  ROVERCOSIM_FOR_EACH_STEP_TOPIC(ROVERCOSIM_PROTO_MESSAGE_)
#undef ROVERCOSIM_PROTO_MESSAGE_
  return out.str();
}

/// The line of idl/telemetry.proto.in that protoStepTopicsText() replaces.
inline constexpr std::string_view kStepTopicsMarker = "// @ROVERCOSIM_STEP_TOPICS@";

}  // namespace rovercosim::messages
