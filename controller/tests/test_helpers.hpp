// What the controller tests share: the message of the std::invalid_argument a call throws.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace rovercosim::controller::testing {

/// what() of the std::invalid_argument `f` throws, or a text saying it threw none.
inline std::string invalidMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument thrown)";
}

/// `s` contains `part`.
inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace rovercosim::controller::testing
