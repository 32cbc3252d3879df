// The recorder's direct protobuf encoding (ProtoCodec::serialize) writes the bytes protobuf's
// own serialiser writes for the same message, on random samples and on the values the wire
// format treats specially: proto3 defaults (0, +0.0 left out; -0.0 kept), varint boundaries,
// negative int32 (10 bytes), NaN and infinities.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "proto_codec.hpp"
#include "telemetry.pb.h"

namespace rovercosim::logger::detail {
namespace {

namespace pb = rovercosim::telemetry;
namespace msg = rovercosim::messages;

/// Draws values: mostly random, often one of the special ones.
class Draw {
 public:
  explicit Draw(unsigned seed) : rng_(seed) {}
  double real() {
    static constexpr double kSpecial[] = {0.0, -0.0, 1.0, -1.0, std::numeric_limits<double>::infinity(),
                                          -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(),
                                          std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max()};
    if (pick(3)) return kSpecial[pick(std::size(kSpecial))];
    return std::bit_cast<double>(bits());  // any bit pattern, NaNs with payloads included
  }
  std::uint64_t u64() {
    static constexpr std::uint64_t kSpecial[] = {0, 1, 127, 128, 16383, 16384, std::numeric_limits<std::uint64_t>::max()};
    return pick(3) ? kSpecial[pick(std::size(kSpecial))] : bits() >> pick(64);
  }
  std::int32_t i32() {
    static constexpr std::int32_t kSpecial[] = {0, 1, -1, 127, 128, std::numeric_limits<std::int32_t>::min(),
                                                std::numeric_limits<std::int32_t>::max()};
    return pick(3) ? kSpecial[pick(std::size(kSpecial))] : static_cast<std::int32_t>(bits() >> pick(64));
  }

 private:
  std::uint64_t bits() { return rng_(); }
  std::size_t pick(std::size_t n) { return static_cast<std::size_t>(rng_() % n); }
  std::mt19937_64 rng_;
};

template <class Topic> Topic randomSample(Draw& d) {
  Topic t{};
  msg::forEachField(t, [&](std::string_view, auto& value) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (requires { std::tuple_size<T>::value; }) {
      for (auto& v : value) {
        if constexpr (std::is_same_v<typename T::value_type, double>) v = d.real();
        else v = d.i32();
      }
    } else if constexpr (std::is_same_v<T, double>) {
      value = d.real();
    } else {
      value = d.u64();
    }
  });
  return t;
}

/// What protobuf writes for `sample`: the message filled by reflection, then serialised.
template <class Topic, class Proto> std::string reference(const ProtoCodec<Topic>& codec, const Topic& sample) {
  Proto m;
  codec.toProto(sample, m);
  return m.SerializeAsString();
}

template <class Topic, class Proto> void expectSameBytes(unsigned seed) {
  const ProtoCodec<Topic> codec(Proto::descriptor());
  Draw d(seed);
  std::string direct;
  for (int n = 0; n < 2000; ++n) {
    const Topic sample = n == 0 ? Topic{} : randomSample<Topic>(d);  // the all-defaults one first
    codec.serialize(sample, direct);
    ASSERT_EQ(direct, (reference<Topic, Proto>(codec, sample))) << Proto::descriptor()->name() << " sample " << n;
    Proto back;
    ASSERT_TRUE(back.ParseFromString(direct));
  }
}

TEST(ProtoWire, WheelKinematicsBytesAreProtobufs) { expectSameBytes<msg::WheelKinematics, pb::WheelKinematics>(1); }
TEST(ProtoWire, WheelContactsBytesAreProtobufs) { expectSameBytes<msg::WheelContacts, pb::WheelContacts>(2); }
TEST(ProtoWire, SensorReadingsBytesAreProtobufs) { expectSameBytes<msg::SensorReadings, pb::SensorReadings>(3); }
TEST(ProtoWire, ActuatorCommandsBytesAreProtobufs) { expectSameBytes<msg::ActuatorCommands, pb::ActuatorCommands>(4); }

TEST(ProtoWire, DefaultsAreLeftOutAndNegativeZeroIsKept) {
  const ProtoCodec<msg::ActuatorCommands> codec(pb::ActuatorCommands::descriptor());
  msg::ActuatorCommands c{};
  std::string bytes;
  codec.serialize(c, bytes);
  // Only the two packed arrays: tag, length, 6 and 3 doubles.
  EXPECT_EQ(bytes.size(), (2 + 6 * 8) + (2 + 3 * 8));
  c.payload_position_m = -0.0;
  codec.serialize(c, bytes);
  EXPECT_EQ(bytes.size(), (2 + 6 * 8) + (2 + 3 * 8) + (1 + 8));
}

}  // namespace
}  // namespace rovercosim::logger::detail
