// Fuzz target: messages::checkSample for each step topic, fields filled from the input bytes.
// Byte 0 picks the topic, bytes 1..8 the sample's run id (or byte 1 says "this run"); then every
// double takes a tag byte: tags 0..15 pick a special value (NaN, inf, -0, DBL_MAX, subnormal...),
// any other tag is followed by 8 raw bytes (every bit pattern, incl. signalling NaNs).
// Oracle: a sample is accepted exactly when its run id is this run's and every double is
// finite (a run never integrates a NaN); a rejection names a reason.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

#include "rovercosim/messages/checks.hpp"

namespace {

namespace svc = rovercosim::messages;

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
  void fill(std::uint64_t& v) { v = u64(); }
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

// Every field after run_id and step, in the order of the field lists (messages/topics.hpp):
// the corpus was written against that order.
template <class Sample> void fillFields(Bytes& b, Sample& s) {
  rovercosim::messages::forEachField(s, [&](std::string_view name, auto& field) {
    if (name == "run_id" || name == "step") return;
    b.fill(field);
  });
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
