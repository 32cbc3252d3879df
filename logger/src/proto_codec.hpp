// Topic structs <-> the protobuf messages of telemetry.proto (printed from the field lists), derived from the field lists
// (messages/topics.hpp) through protobuf reflection: the proto message of a topic has the same
// field names in the same order (numbers 1, 2, ...), which messages_tests checks. Private to
// the logger. The recorder's hot path, serialize(), writes the wire format directly from the
// struct (filling a message by reflection and serialising it took ~20k instructions per step,
// half the recorder); the bytes are those protobuf's own serialiser writes for the message
// toProto() fills, which tests check.
#pragma once

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>
#include <google/protobuf/reflection.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "rovercosim/messages/topics.hpp"

namespace rovercosim::logger::detail {

/// Protobuf wire-format primitives (https://protobuf.dev/programming-guides/encoding/).
namespace wire {

static_assert(std::endian::native == std::endian::little, "doubles are copied as little-endian fixed64");

constexpr std::size_t kMaxVarint = 10;

inline char* varint(char* p, std::uint64_t v) {
  while (v >= 0x80) {
    *p++ = static_cast<char>(v | 0x80);
    v >>= 7;
  }
  *p++ = static_cast<char>(v);
  return p;
}

constexpr std::size_t varintSize(std::uint64_t v) {
  std::size_t n = 1;
  for (; v >= 0x80; v >>= 7) ++n;
  return n;
}

/// int32 values are sign-extended to 64 bits on the wire (a negative one takes 10 bytes).
constexpr std::uint64_t int32Bits(std::int32_t v) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(v)); }

enum WireType : std::uint32_t { kVarint = 0, kFixed64 = 1, kLengthDelimited = 2 };

inline char* tag(char* p, std::uint32_t number, WireType type) { return varint(p, (number << 3) | type); }

inline char* doubles(char* p, const double* v, std::size_t n) {
  std::memcpy(p, v, n * sizeof(double));
  return p + n * sizeof(double);
}

}  // namespace wire

/// Converts one topic struct to and from its protobuf message. Construction resolves every field
/// of the list in the message's descriptor once (and throws std::logic_error if one is missing:
/// a schema that drifted); conversions then touch no names.
template <class Topic> class ProtoCodec {
 public:
  explicit ProtoCodec(const google::protobuf::Descriptor* descriptor) {
    const Topic probe{};
    messages::forEachField(probe, [&](std::string_view name, const auto& value) {
      const auto* f = descriptor->FindFieldByName(std::string(name));
      if (f == nullptr) {
        throw std::logic_error(descriptor->full_name() + " has no field " + std::string(name) +
                               " (telemetry.proto and messages/topics.hpp differ: a stale build?)");
      }
      checkWireShape(f, value);
      // Protobuf writes fields in number order, serialize() in list order: they must agree.
      if (!numbers_.empty() && static_cast<std::uint32_t>(f->number()) <= numbers_.back()) {
        throw std::logic_error(f->full_name() + " is numbered out of the field list's order");
      }
      fields_.push_back(f);
      numbers_.push_back(static_cast<std::uint32_t>(f->number()));
      max_size_ += wire::kMaxVarint + wire::kMaxVarint + maxValueBytes(value);
    });
  }

  /// The wire encoding of `sample` into `out` (replacing its contents; its capacity is kept):
  /// fields in number order, proto3 defaults (0, +0.0; not -0.0) left out, arrays packed.
  void serialize(const Topic& sample, std::string& out) const {
    out.resize(max_size_);
    char* p = out.data();
    std::size_t i = 0;
    messages::forEachField(sample, [&](std::string_view, const auto& value) {
      const std::uint32_t number = numbers_[i++];
      using T = std::decay_t<decltype(value)>;
      if constexpr (requires { std::tuple_size<T>::value; }) {
        p = wire::tag(p, number, wire::kLengthDelimited);
        if constexpr (std::is_same_v<typename T::value_type, double>) {
          p = wire::varint(p, value.size() * sizeof(double));
          p = wire::doubles(p, value.data(), value.size());
        } else {
          std::size_t bytes = 0;
          for (std::int32_t v : value) bytes += wire::varintSize(wire::int32Bits(v));
          p = wire::varint(p, bytes);
          for (std::int32_t v : value) p = wire::varint(p, wire::int32Bits(v));
        }
      } else if constexpr (std::is_same_v<T, double>) {
        if (std::bit_cast<std::uint64_t>(value) != 0) p = wire::doubles(wire::tag(p, number, wire::kFixed64), &value, 1);
      } else {
        if (value != 0) p = wire::varint(wire::tag(p, number, wire::kVarint), value);
      }
    });
    out.resize(static_cast<std::size_t>(p - out.data()));
  }

  /// Fills `message` (of this codec's type) from `sample`, by reflection: serialize() writes
  /// what protobuf serialises from this.
  void toProto(const Topic& sample, google::protobuf::Message& message) const {
    const auto* refl = message.GetReflection();
    std::size_t i = 0;
    messages::forEachField(sample, [&](std::string_view, const auto& value) {
      const google::protobuf::FieldDescriptor* f = fields_[i++];
      using T = std::decay_t<decltype(value)>;
      if constexpr (requires { std::tuple_size<T>::value; }) {
        using E = typename T::value_type;
        auto ref = refl->template GetMutableRepeatedFieldRef<E>(&message, f);
        if (static_cast<std::size_t>(ref.size()) == value.size()) {
          for (std::size_t k = 0; k < value.size(); ++k) ref.Set(static_cast<int>(k), value[k]);
        } else {
          ref.Clear();
          for (const E& v : value) ref.Add(v);
        }
      } else if constexpr (std::is_same_v<T, double>) {
        refl->SetDouble(&message, f, value);
      } else if constexpr (std::is_same_v<T, std::uint64_t>) {
        refl->SetUInt64(&message, f, value);
      } else {
        static_assert(std::is_same_v<T, void>, "a recorded topic field of a type the codec does not know");
      }
    });
  }

  /// Fills `sample` from `message`; an array field of the wrong length (a damaged or foreign
  /// message) throws std::invalid_argument naming it.
  void fromProto(const google::protobuf::Message& message, Topic& sample) const {
    const auto* refl = message.GetReflection();
    std::size_t i = 0;
    messages::forEachField(sample, [&](std::string_view name, auto& value) {
      const google::protobuf::FieldDescriptor* f = fields_[i++];
      using T = std::decay_t<decltype(value)>;
      if constexpr (requires { std::tuple_size<T>::value; }) {
        using E = typename T::value_type;
        const auto ref = refl->template GetRepeatedFieldRef<E>(message, f);
        if (static_cast<std::size_t>(ref.size()) != value.size()) {
          throw std::invalid_argument(std::string(name) + " has " + std::to_string(ref.size()) + " values, expected " +
                                      std::to_string(value.size()));
        }
        for (std::size_t k = 0; k < value.size(); ++k) value[k] = ref.Get(static_cast<int>(k));
      } else if constexpr (std::is_same_v<T, double>) {
        value = refl->GetDouble(message, f);
      } else if constexpr (std::is_same_v<T, std::uint64_t>) {
        value = refl->GetUInt64(message, f);
      }
    });
  }

 private:
  using Cpp = google::protobuf::FieldDescriptor::CppType;

  /// Throws std::logic_error unless field `f` has the wire form serialize() writes for `value`:
  /// a packed repeated double or int32 for an array of those, a singular double or uint64.
  template <class T> static void checkWireShape(const google::protobuf::FieldDescriptor* f, const T&) {
    bool ok = false;
    if constexpr (requires { std::tuple_size<T>::value; }) {
      using E = typename T::value_type;
      const Cpp want = std::is_same_v<E, double> ? Cpp::CPPTYPE_DOUBLE : Cpp::CPPTYPE_INT32;
      ok = (std::is_same_v<E, double> || std::is_same_v<E, std::int32_t>) && std::tuple_size_v<T> > 0 &&
           f->is_packed() && f->cpp_type() == want &&
           (std::is_same_v<E, double> || f->type() == google::protobuf::FieldDescriptor::TYPE_INT32);
    } else if constexpr (std::is_same_v<T, double>) {
      ok = !f->is_repeated() && f->type() == google::protobuf::FieldDescriptor::TYPE_DOUBLE;
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      ok = !f->is_repeated() && f->type() == google::protobuf::FieldDescriptor::TYPE_UINT64;
    }
    if (!ok || f->has_presence()) {
      throw std::logic_error(f->full_name() + " does not have the wire form the recorder writes for it");
    }
  }

  template <class T> static constexpr std::size_t maxValueBytes(const T& value) {
    if constexpr (requires { std::tuple_size<T>::value; }) {
      return value.size() * wire::kMaxVarint;  // 8 per double, up to 10 per int32
    } else {
      return wire::kMaxVarint;
    }
  }

  std::vector<const google::protobuf::FieldDescriptor*> fields_;  // in field-list order
  std::vector<std::uint32_t> numbers_;                              // their field numbers
  std::size_t max_size_ = 0;                                        // bound on serialize()'s bytes
};

}  // namespace rovercosim::logger::detail
