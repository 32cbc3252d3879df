// Fuzz target: services::checkSample for each step topic, fields filled from the input bytes.
// Byte 0 picks the topic, bytes 1..8 the sample's run id (or byte 1 says "this run"); then every
// double takes a tag byte: tags 0..15 pick a special value (NaN, inf, -0, DBL_MAX, subnormal...),
// any other tag is followed by 8 raw bytes (every bit pattern, incl. signalling NaNs).
// Oracle: a sample is accepted exactly when its run id is this run's and every double is
// finite (SPEC.md §6: a run never integrates a NaN); a rejection names a reason.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

#include "rovercosim/services/messages.hpp"
#include "rovercosim/services/nodes.hpp"

namespace {

namespace svc = rovercosim::services;

constexpr std::uint64_t kRunId = 0x0123456789abcdefULL;

// Consumes the input front to back; past the end every read gives zeros.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v = (v << 8) | byte();
    return v;
  }

  // A double from a tag byte, see the file comment. Tracks whether any was non-finite.
  double real() {
    const std::uint8_t tag = byte();
    double v = 0.0;
    if (tag < kSpecial.size()) {
      v = kSpecial[tag];
    } else {
      const std::uint64_t bits = u64();
      std::memcpy(&v, &bits, sizeof v);
    }
    if (!std::isfinite(v)) non_finite_ = true;
    return v;
  }
  void fill(double& v) { v = real(); }
  template <std::size_t N>
  void fill(std::array<double, N>& a) {
    for (double& v : a) v = real();
  }
  template <std::size_t N>
  void fill(std::array<std::int32_t, N>& a) {
    for (auto& v : a) v = static_cast<std::int32_t>(static_cast<std::uint32_t>(u64()));
  }
  bool nonFinite() const { return non_finite_; }

 private:
  static constexpr std::array<double, 16> kSpecial = {
      std::numeric_limits<double>::quiet_NaN(),     -std::numeric_limits<double>::quiet_NaN(),
      std::numeric_limits<double>::signaling_NaN(), std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity(),     0.0,
      -0.0,                                         std::numeric_limits<double>::max(),
      -std::numeric_limits<double>::max(),          std::numeric_limits<double>::min(),
      std::numeric_limits<double>::denorm_min(),    -std::numeric_limits<double>::denorm_min(),
      1.0,                                          -1.0,
      1e308,                                        std::numeric_limits<double>::epsilon()};
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool non_finite_ = false;
};

void fillFields(Bytes& b, svc::WheelKinematics& s) {
  b.fill(s.time_s);
  b.fill(s.position_x_m);
  b.fill(s.position_y_m);
  b.fill(s.heading_rad);
  b.fill(s.v_lon_m_s);
  b.fill(s.v_lat_m_s);
  b.fill(s.omega_rad_s);
  b.fill(s.sinkage_m);
  b.fill(s.sinkage_rate_m_s);
}

void fillFields(Bytes& b, svc::WheelContacts& s) {
  b.fill(s.time_s);
  b.fill(s.force_lon_N);
  b.fill(s.force_lat_N);
  b.fill(s.force_normal_N);
  b.fill(s.resisting_torque_Nm);
  b.fill(s.slip);
  b.fill(s.sinkage_m);
  b.fill(s.passes);
  b.fill(s.jacobian);
}

void fillFields(Bytes& b, svc::SensorReadings& s) {
  b.fill(s.time_s);
  b.fill(s.leg_normal_N);
  b.fill(s.leg_tangential_N);
  b.fill(s.leg_lateral_N);
  b.fill(s.wheel_speed_rad_s);
  b.fill(s.bogie_angle_rad);
  b.fill(s.bogie_torque_Nm);
  b.fill(s.body_position_m);
  b.fill(s.body_orientation_wxyz);
  b.fill(s.body_velocity_m_s);
  b.fill(s.body_angular_velocity_rad_s);
  b.fill(s.winch_tension_N);
  b.fill(s.payload_position_m);
}

void fillFields(Bytes& b, svc::ActuatorCommands& s) {
  b.fill(s.wheel_speed_rad_s);
  b.fill(s.bogie_torque_Nm);
  b.fill(s.payload_position_m);
}

template <class Sample>
void check(Bytes& b, const char* topic) {
  Sample s;
  const std::uint8_t own = b.byte();
  s.run_id = (own & 1) ? kRunId : b.u64();
  s.step = b.u64();
  fillFields(b, s);
  const std::string reason = svc::checkSample(s, kRunId);
  const bool should_reject = s.run_id != kRunId || b.nonFinite();
  if (should_reject && reason.empty()) {
    std::fprintf(stderr, "fuzz_samples: %s accepted with %s\n", topic,
                 s.run_id != kRunId ? "a foreign run id" : "a non-finite field");
    std::abort();
  }
  if (!should_reject && !reason.empty()) {
    std::fprintf(stderr, "fuzz_samples: %s with finite fields rejected: %s\n", topic, reason.c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes b(data, size);
  switch (b.byte() % 4) {
    case 0: check<svc::WheelKinematics>(b, "WheelKinematics"); break;
    case 1: check<svc::WheelContacts>(b, "WheelContacts"); break;
    case 2: check<svc::SensorReadings>(b, "SensorReadings"); break;
    default: check<svc::ActuatorCommands>(b, "ActuatorCommands"); break;
  }
  return 0;
}
