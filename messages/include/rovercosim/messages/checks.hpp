// Checks of a sample before it is used, derived from the field lists of topics.hpp: every node
// runs them on what it takes from a topic, and the transports use decodeEnum on what comes off
// the wire. A run never integrates a NaN, nor a sample of another run.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include "rovercosim/messages/topics.hpp"

namespace rovercosim::messages {

/// Why a sample of another run is not used.
inline std::string foreignRunReason(std::uint64_t got, std::uint64_t want) {
  return "foreign run id " + std::to_string(got) + " (this run is " + std::to_string(want) + ")";
}

/// Checks a step sample: its run id, and every floating-point field finite. Empty string:
/// usable. Otherwise the reason, naming the field (and the element of an array).
template <class Sample>
std::string checkSample(const Sample& sample, std::uint64_t run_id) {
  if (sample.run_id != run_id) return foreignRunReason(sample.run_id, run_id);
  std::string reason;
  forEachField(sample, [&](std::string_view name, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    if (!reason.empty()) return;
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(value)) reason = std::string(name) + " is not finite";
    } else if constexpr (requires { std::tuple_size<T>::value; }) {
      if constexpr (std::is_floating_point_v<typename T::value_type>) {
        for (std::size_t i = 0; i < value.size(); ++i) {
          if (!std::isfinite(value[i])) {
            reason = std::string(name) + "[" + std::to_string(i) + "] is not finite";
            return;
          }
        }
      }
    }
  });
  return reason;
}

/// Decodes an enum sent as an octet; a value above EnumTraits<Enum>::max (a newer or broken
/// peer) throws std::invalid_argument naming the field.
template <class Enum>
Enum decodeEnum(std::uint8_t value, std::string_view field) {
  constexpr std::uint8_t max = EnumTraits<Enum>::max;
  if (value > max) {
    throw std::invalid_argument(std::string(field) + " = " + std::to_string(value) +
                                " received, allowed range [0, " + std::to_string(max) + "]");
  }
  return static_cast<Enum>(value);
}

}  // namespace rovercosim::messages
