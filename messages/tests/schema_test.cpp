// The schema cannot drift: the field lists of topics.hpp cover every member of their struct,
// the IDL printed from them (schema_text.hpp, what the build compiles) declares exactly those
// fields with the matching IDL types, read back by a parser of its own, and the compiled
// telemetry.proto's messages carry exactly the step topics' fields, numbered in list order.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "rovercosim/messages/checks.hpp"
#include "rovercosim/messages/schema_text.hpp"
#include "rovercosim/messages/topics.hpp"
#include "telemetry.pb.h"

namespace rovercosim::messages {
namespace {

// ---- what the field list says ----------------------------------------------------------------

struct Field {
  std::string name;
  std::string idl_type;    ///< as declared in rovercosim.idl (element type for arrays)
  std::size_t count = 0;   ///< array length, 0 for scalars
  bool is_double = false, is_int32 = false, is_uint64 = false;
};

template <class T> std::string idlType() {
  if constexpr (std::is_enum_v<T>) return "octet";
  else if constexpr (std::is_same_v<T, std::string>) return "string";
  else if constexpr (std::is_same_v<T, double>) return "double";
  else if constexpr (std::is_same_v<T, std::int32_t>) return "long";
  else if constexpr (std::is_same_v<T, std::uint64_t>) return "unsigned long long";
  else return "?";
}

template <class Topic> std::vector<Field> listFields() {
  std::vector<Field> out;
  const Topic sample{};
  forEachField(sample, [&](std::string_view name, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    Field f;
    f.name = std::string(name);
    const auto typed = [&]<class E>() {
      f.idl_type = idlType<E>();
      f.is_double = std::is_same_v<E, double>;
      f.is_int32 = std::is_same_v<E, std::int32_t>;
      f.is_uint64 = std::is_same_v<E, std::uint64_t>;
    };
    if constexpr (requires { std::tuple_size<T>::value; }) {
      f.count = std::tuple_size<T>::value;
      typed.template operator()<typename T::value_type>();
    } else {
      typed.template operator()<T>();
    }
    out.push_back(f);
  });
  return out;
}

// Number of members of an aggregate, counted by how many initialisers it takes (the
// Boost.PFR technique, wheel.hpp): a struct member the field list forgets makes the counts differ.
using ::rovercosim::detail::memberCount;

// ---- what the printed IDL says ---------------------------------------------------------------

std::map<std::string, std::vector<Field>> parseIdl(const std::string& text) {
  std::string src = std::regex_replace(text, std::regex("//[^\n]*"), "");
  std::map<std::string, std::vector<Field>> structs;
  const std::regex struct_re(R"(struct\s+(\w+)\s*\{([^}]*)\})");
  const std::regex field_re(R"(^\s*([A-Za-z][A-Za-z ]*?)\s+(\w+)\s*(?:\[(\d+)\])?\s*;)");
  for (auto it = std::sregex_iterator(src.begin(), src.end(), struct_re); it != std::sregex_iterator(); ++it) {
    std::vector<Field>& fields = structs[(*it)[1]];
    std::stringstream body((*it)[2].str());
    for (std::string line; std::getline(body, line);) {
      std::smatch m;
      if (!std::regex_search(line, m, field_re)) continue;
      Field f;
      f.idl_type = m[1];
      f.name = m[2];
      if (f.name.front() == '_') f.name.erase(0, 1);  // IDL keyword escape: _sequence
      f.count = m[3].matched ? std::stoul(m[3]) : 0;
      fields.push_back(f);
    }
  }
  return structs;
}

template <class Topic> void expectIdlMatches(const std::map<std::string, std::vector<Field>>& idl) {
  const std::string type(TopicTraits<Topic>::type_name);
  SCOPED_TRACE(type);
  const auto list = listFields<Topic>();
  EXPECT_EQ(memberCount<Topic>(), list.size()) << "the field list misses a member of the struct";
  ASSERT_TRUE(idl.count(type)) << "the IDL has no struct " << type;
  const auto& decl = idl.at(type);
  ASSERT_EQ(decl.size(), list.size()) << "field count";
  for (std::size_t i = 0; i < list.size(); ++i) {
    EXPECT_EQ(decl[i].name, list[i].name) << "field " << i;
    EXPECT_EQ(decl[i].idl_type, list[i].idl_type) << list[i].name;
    EXPECT_EQ(decl[i].count, list[i].count) << list[i].name;
  }
}

TEST(Schema, IdlDeclaresExactlyTheFieldLists) {
  const std::string text = idlText();
  // The mapping of the wire contract, written out here by hand: what an external component
  // built against an earlier IDL relies on.
  for (const char* decl : {"module rovercosim {\nmodule idl {", "@final\nstruct WheelContacts {\n  unsigned long long run_id;",
                           "  unsigned long long _sequence;\n", "  octet role;\n", "  string node_name;\n",
                           "  double jacobian[96];\n", "  long passes[6];\n", "  double heading_rad[6];\n",
                           "  double body_orientation_wxyz[4];\n", "  double bogie_torque_Nm[3];\n"}) {
    EXPECT_NE(text.find(decl), std::string::npos) << "the printed IDL lacks: " << decl;
  }
  const auto idl = parseIdl(text);
  EXPECT_EQ(idl.size(), 9u);
#define CHECK_IDL(Type) expectIdlMatches<Type>(idl);
  ROVERCOSIM_FOR_EACH_TOPIC(CHECK_IDL)
#undef CHECK_IDL
}

// ---- what the compiled telemetry.proto says --------------------------------------------------

template <class Topic, class Proto> void expectProtoMatches() {
  namespace pb = google::protobuf;
  const pb::Descriptor* d = Proto::descriptor();
  SCOPED_TRACE(d->full_name());
  const auto list = listFields<Topic>();
  ASSERT_EQ(static_cast<std::size_t>(d->field_count()), list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    const pb::FieldDescriptor* f = d->field(static_cast<int>(i));
    EXPECT_EQ(f->name(), list[i].name);
    EXPECT_EQ(f->number(), static_cast<int>(i) + 1) << list[i].name;
    EXPECT_EQ(f->is_repeated(), list[i].count > 0) << list[i].name;
    const auto want = list[i].is_double ? pb::FieldDescriptor::TYPE_DOUBLE
                    : list[i].is_int32  ? pb::FieldDescriptor::TYPE_INT32
                                        : pb::FieldDescriptor::TYPE_UINT64;
    EXPECT_EQ(f->type(), want) << list[i].name;
  }
}

TEST(Schema, TelemetryProtoCarriesExactlyTheStepTopics) {
  expectProtoMatches<WheelKinematics, telemetry::WheelKinematics>();
  expectProtoMatches<WheelContacts, telemetry::WheelContacts>();
  expectProtoMatches<SensorReadings, telemetry::SensorReadings>();
  expectProtoMatches<ActuatorCommands, telemetry::ActuatorCommands>();
}

// ---- the per-wheel interface -----------------------------------------------------------------

TEST(Wheels, EveryFieldOfAWheelGoesIntoTheSampleAndBack) {
  WheelState s;
  WheelContact c;
  double v = 1.0;
  const auto fill = [&](auto& field) {
    if constexpr (requires { field.size(); }) {
      for (auto& e : field) e = v++;
    } else {
      field = static_cast<std::decay_t<decltype(field)>>(v++);
    }
  };
#define FILL_STATE(f) fill(s.f);
#define FILL_CONTACT(f) fill(c.f);
  ROVERCOSIM_WHEEL_STATE_FIELDS(FILL_STATE)
  ROVERCOSIM_WHEEL_CONTACT_FIELDS(FILL_CONTACT)
#undef FILL_STATE
#undef FILL_CONTACT
  WheelKinematics k;
  WheelContacts w;
  setWheel(k, 4, s);
  setWheel(w, 4, c);
  const WheelState s2 = wheelOf(k, 4);
  const WheelContact c2 = wheelOf(w, 4);
#define SAME(f) EXPECT_EQ(s2.f, s.f) << #f;
  ROVERCOSIM_WHEEL_STATE_FIELDS(SAME)
#undef SAME
#define SAME(f) EXPECT_EQ(c2.f, c.f) << #f;
  ROVERCOSIM_WHEEL_CONTACT_FIELDS(SAME)
#undef SAME
  EXPECT_EQ(k.heading_rad[4], s.heading_rad);
  EXPECT_EQ(k.heading_rad[3], 0.0) << "another wheel's slot was written";
  EXPECT_EQ(w.jacobian[4 * kInterfaceJacobianSize + 5], c.jacobian[5]) << "Jacobians go wheel after wheel";
  EXPECT_EQ(wheelOf(k, 0).heading_rad, 0.0);
}

TEST(Wheels, TheWheelTopicsAreTheirHeaderAndAnArrayPerWheelField) {
  std::vector<std::string> names;
  forEachField(WheelKinematics{}, [&](std::string_view name, const auto&) { names.emplace_back(name); });
  std::vector<std::string> expected = {"run_id", "step", "time_s"};
#define NAME(f) expected.emplace_back(#f);
  ROVERCOSIM_WHEEL_STATE_FIELDS(NAME)
#undef NAME
  EXPECT_EQ(names, expected);
}

// ---- the checks derived from the lists -------------------------------------------------------

TEST(Checks, NameTheFirstNonFiniteField) {
  WheelContacts c;
  c.run_id = 7;
  EXPECT_EQ(checkSample(c, 7), "");
  EXPECT_EQ(checkSample(c, 8), "foreign run id 7 (this run is 8)");
  c.jacobian[17] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(checkSample(c, 7), "jacobian[17] is not finite");
  c.force_normal_N[2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(checkSample(c, 7), "force_normal_N[2] is not finite");
  SensorReadings s;
  s.winch_tension_N = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(checkSample(s, 0), "winch_tension_N is not finite");
}

TEST(Checks, DecodeEnumRejectsValuesAboveTheLargest) {
  EXPECT_EQ(decodeEnum<RunStatus>(1, "RunResult.status"), RunStatus::kAborted);
  EXPECT_THROW(decodeEnum<RunStatus>(2, "RunResult.status"), std::invalid_argument);
  EXPECT_EQ(decodeEnum<Role>(4, "NodeStatus.role"), Role::kLogger);
  EXPECT_THROW(decodeEnum<Role>(5, "NodeStatus.role"), std::invalid_argument);
}

TEST(Roles, NamesRoundTrip) {
  for (Role r : {Role::kCoordinator, Role::kPlant, Role::kTerrain, Role::kController, Role::kLogger}) {
    EXPECT_EQ(roleFromName(roleName(r)), r);
  }
  EXPECT_THROW(roleFromName("planter", "--role"), std::invalid_argument);
}

}  // namespace
}  // namespace rovercosim::messages
