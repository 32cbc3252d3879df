// Topic structs <-> the protobuf messages of idl/telemetry.proto, derived from the field lists
// (messages/topics.hpp) through protobuf reflection: the proto message of a topic has the same
// field names in the same order (numbers 1, 2, ...), which messages_tests checks. Private to
// the logger.
#pragma once

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>
#include <google/protobuf/reflection.h>

#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "rovercosim/messages/topics.hpp"

namespace rovercosim::logger::detail {

/// Converts one topic struct to and from its protobuf message. Construction resolves every field
/// of the list in the message's descriptor once (and throws std::logic_error if one is missing:
/// a schema that drifted); conversions then touch no names.
template <class Topic> class ProtoCodec {
 public:
  explicit ProtoCodec(const google::protobuf::Descriptor* descriptor) {
    const Topic probe{};
    messages::forEachField(probe, [&](std::string_view name, const auto&) {
      const auto* f = descriptor->FindFieldByName(std::string(name));
      if (f == nullptr) {
        throw std::logic_error(descriptor->full_name() + " has no field " + std::string(name) +
                               " (idl/telemetry.proto and messages/topics.hpp differ)");
      }
      fields_.push_back(f);
    });
  }

  /// Fills `message` (of this codec's type) from `sample`.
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
  std::vector<const google::protobuf::FieldDescriptor*> fields_;  // in field-list order
};

}  // namespace rovercosim::logger::detail
