// One wheel's state and one wheel's contact: the interface between the plant and the soil
// models, defined once. The plant computes a WheelState per wheel and integrates with a
// WheelContact per wheel; every soil model maps the one to the other. The step topics
// WheelKinematics and WheelContacts (topics.hpp) carry one array per field of these structs,
// declared from the field lists below, and wheelOf / setWheel move one wheel between a topic
// sample and the struct, so nothing copies a wheel field by hand. Ground frame: x forward along
// the slope, y left, z along the ground normal. The numerical cores may include this header
// (and rover.hpp), nothing else of messages/.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "rovercosim/messages/rover.hpp"

namespace rovercosim {

/// Row-major d[F_lon, F_lat, F_n, T_r] / d[v_lon, v_lat, omega, sinkage_rate] (rover.hpp).
using InterfaceJacobian = std::array<double, kInterfaceJacobianSize>;

/// The first member of the per-wheel structs: empty, and nothing converts to it, so a struct is
/// filled by name (`{.sinkage_m = 0.03}`, designated initialisers) and never by position; adding
/// or moving a field cannot shift the values of the others without a compile error.
struct ByNameOnly {
  constexpr ByNameOnly() = default;
};

/// Kinematics of one wheel relative to the ground, for the wheel's state x_k.
struct WheelState {
  [[no_unique_address]] ByNameOnly by_name_only{};
  double position_x_m = 0.0;      ///< wheel centre projected on the ground plane
  double position_y_m = 0.0;
  double heading_rad = 0.0;       ///< direction of the wheel's longitudinal axis about z
  double v_lon_m_s = 0.0;         ///< wheel-centre velocity along the wheel's longitudinal axis
  double v_lat_m_s = 0.0;         ///< contact-patch velocity along the lateral (axle, projected) axis
  double omega_rad_s = 0.0;       ///< absolute spin rate about the axle, positive forward
  double sinkage_m = 0.0;         ///< depth of the lowest rim point below the undisturbed ground plane
  double sinkage_rate_m_s = 0.0;  ///< d(sinkage)/dt
};

/// Contact of one wheel with the soil: the wrench on the wheel and what it depends on.
struct WheelContact {
  [[no_unique_address]] ByNameOnly by_name_only{};
  double force_lon_N = 0.0;          ///< drawbar pull, along the wheel's longitudinal axis (at the centre)
  double force_lat_N = 0.0;          ///< lateral force, along the wheel's lateral axis (at the contact patch)
  double force_normal_N = 0.0;       ///< along the ground normal (at the centre)
  double resisting_torque_Nm = 0.0;  ///< about the axle, opposing forward spin
  double slip = 0.0;                 ///< longitudinal slip used, in [-1, 1]
  /// The wheel's sinkage into the soil it rolls onto [m]: Wong–Reece and the table model return
  /// the state's, SCM the depth below the rut surface just ahead of the contact (less than the
  /// state's in a rut, the study's sinkage of a later pass).
  double sinkage_m = 0.0;
  std::int32_t passes = 0;  ///< previous passes on the soil the wheel reads (models that count them)
  /// The wrench's Jacobian. A model may leave it zero: the coupling is then explicit and stable
  /// only for soft contacts.
  InterfaceJacobian jacobian{};
};

// ---- field lists ------------------------------------------------------------------------------
// Every field of the struct but the guard, in declaration order: F(field). The step topics declare their
// arrays from these lists (so a field added here reaches the wire, the recording and the
// terrain), and the counts are checked against the structs below.
#define ROVERCOSIM_WHEEL_STATE_FIELDS(F) \
  F(position_x_m) F(position_y_m) F(heading_rad) F(v_lon_m_s) F(v_lat_m_s) F(omega_rad_s) F(sinkage_m) F(sinkage_rate_m_s)
#define ROVERCOSIM_WHEEL_CONTACT_FIELDS(F) \
  F(force_lon_N) F(force_lat_N) F(force_normal_N) F(resisting_torque_Nm) F(slip) F(sinkage_m) F(passes) F(jacobian)

namespace detail {

/// Converts to anything: the members of an aggregate are counted by how many of these it can be
/// initialised from (the Boost.PFR technique). Unevaluated only, never defined.
struct AnyField {
  template <class U> constexpr operator U&() const noexcept;
};
template <class T, class... A> constexpr std::size_t memberCount() {
  if constexpr (requires { T{A{}..., AnyField{}}; }) {
    return memberCount<T, A..., AnyField>();
  } else {
    return sizeof...(A);
  }
}
#define ROVERCOSIM_COUNT_FIELD_(f) +1
inline constexpr std::size_t kWheelStateFields = 0 ROVERCOSIM_WHEEL_STATE_FIELDS(ROVERCOSIM_COUNT_FIELD_);
inline constexpr std::size_t kWheelContactFields = 0 ROVERCOSIM_WHEEL_CONTACT_FIELDS(ROVERCOSIM_COUNT_FIELD_);
#undef ROVERCOSIM_COUNT_FIELD_

}  // namespace detail

static_assert(detail::memberCount<WheelState>() == 1 + detail::kWheelStateFields,
              "ROVERCOSIM_WHEEL_STATE_FIELDS must list every field of WheelState (but the guard)");
static_assert(detail::memberCount<WheelContact>() == 1 + detail::kWheelContactFields,
              "ROVERCOSIM_WHEEL_CONTACT_FIELDS must list every field of WheelContact (but the guard)");
static_assert(!std::is_constructible_v<WheelState, double, double>, "a WheelState is filled by name only");

/// The array a step topic carries for a per-wheel field of type T: one value per wheel in wheel
/// order, or for an array field (the Jacobian) its entries wheel after wheel.
template <class T> struct WheelColumnOf {
  using type = PerWheel<T>;
};
template <class T, std::size_t N> struct WheelColumnOf<std::array<T, N>> {
  using type = std::array<T, kWheelCount * N>;
};
template <class T> using WheelColumn = typename WheelColumnOf<T>::type;

/// Wheel `i`'s value of a column.
template <class T> T columnValue(const WheelColumn<T>& column, int i) {
  if constexpr (requires { std::tuple_size<T>::value; }) {
    T v{};
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = column[static_cast<std::size_t>(i) * v.size() + k];
    return v;
  } else {
    return column[static_cast<std::size_t>(i)];
  }
}
/// Sets wheel `i`'s value of a column.
template <class T> void setColumnValue(WheelColumn<T>& column, int i, const T& value) {
  if constexpr (requires { std::tuple_size<T>::value; }) {
    for (std::size_t k = 0; k < value.size(); ++k) column[static_cast<std::size_t>(i) * value.size() + k] = value[k];
  } else {
    column[static_cast<std::size_t>(i)] = value;
  }
}

}  // namespace rovercosim
