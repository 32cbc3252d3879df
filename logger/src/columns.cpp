#include "rovercosim/logger/columns.hpp"

#include <charconv>
#include <stdexcept>
#include <string>
#include <string_view>

#include "shortest_double.hpp"

namespace rovercosim::logger {
namespace {

using messages::ActuatorCommands;
using messages::SensorReadings;
using messages::WheelContacts;
using messages::WheelKinematics;

/// Element `i` of array field `Field` of message `Msg` of a record; a template on the member
/// pointers, so each column's reader is a plain function.
template <auto Msg, auto Field> double readElement(const StepRecord& r, std::size_t i) {
  return static_cast<double>((r.*Msg.*Field)[i]);
}

template <auto Msg, auto Field> double readScalar(const StepRecord& r, std::size_t) {
  return static_cast<double>(r.*Msg.*Field);
}

/// Type of the array field `Field` points to.
template <auto Field> struct FieldType;
template <class Msg, class T, T Msg::*Field> struct FieldType<Field> { using type = T; };

/// Adds one column per element of an array field: NAME(element)_SUFFIX for each element name.
template <auto Msg, auto Field, std::size_t N>
void addPerElement(std::vector<Column>& cols, const std::array<std::string_view, N>& element_names,
                   std::string_view suffix) {
  using Array = typename FieldType<Field>::type;
  static_assert(std::tuple_size_v<Array> == N, "one column per element");
  constexpr bool integer = std::is_integral_v<typename Array::value_type>;
  for (std::size_t i = 0; i < N; ++i) {
    cols.push_back({std::string(element_names[i]) + "_" + std::string(suffix), integer, readElement<Msg, Field>, i});
  }
}

/// Adds one column per element of an array field, named by `names` in element order.
template <auto Msg, auto Field> void addNamed(std::vector<Column>& cols, std::initializer_list<const char*> names) {
  std::size_t i = 0;
  for (const char* name : names) cols.push_back({name, false, readElement<Msg, Field>, i++});
}

template <auto Msg, auto Field> void addScalar(std::vector<Column>& cols, const char* name) {
  cols.push_back({name, std::is_integral_v<typename FieldType<Field>::type>, readScalar<Msg, Field>, 0});
}

/// The wheel fields (wheel.hpp) the table below shows, or leaves out on purpose: the heading and
/// the sinkage rate (no plot or summary reads them), the contact's sinkage (the kinematics' is
/// shown), the Jacobians (96 numbers a step). Any other field of the wheel lists gets columns of
/// its own at the end of the table, WHEEL_field: a field added to a list reaches the CSV.
constexpr std::string_view kKinematicsInTable[] = {"position_x_m", "position_y_m", "heading_rad", "v_lon_m_s",
                                                   "v_lat_m_s", "omega_rad_s", "sinkage_m", "sinkage_rate_m_s"};
constexpr std::string_view kContactsInTable[] = {"force_lon_N", "force_lat_N", "force_normal_N", "resisting_torque_Nm",
                                                 "slip", "sinkage_m", "passes", "jacobian"};

/// One column per wheel, WHEEL_name, for a wheel field the table does not cover.
template <auto Msg, auto Field, std::size_t N>
void addWheelField(std::vector<Column>& cols, std::string_view name, const std::string_view (&in_table)[N]) {
  for (std::string_view covered : in_table) {
    if (covered == name) return;
  }
  using Array = typename FieldType<Field>::type;
  if constexpr (std::tuple_size_v<Array> == static_cast<std::size_t>(kWheelCount)) {
    addPerElement<Msg, Field>(cols, kWheelNames, name);
  } else {
    throw std::logic_error("columns.cpp: the wheel field " + std::string(name) +
                           " holds more than a value per wheel; list it as left out of the CSV");
  }
}

double totalDrawbarPull(const StepRecord& r, std::size_t) {
  double total = 0.0;
  for (double v : r.contacts.force_lon_N) total += v;
  return total;
}

// The table. Its order is the CSV's: do not reorder (recordings and scripts read by name, but
// people compare files).
std::vector<Column> makeColumns() {
  std::vector<Column> c;
  addScalar<&StepRecord::kinematics, &WheelKinematics::step>(c, "step");
  addScalar<&StepRecord::kinematics, &WheelKinematics::time_s>(c, "time_s");
  const auto& W = kWheelNames;
  addPerElement<&StepRecord::kinematics, &WheelKinematics::position_x_m>(c, W, "x_m");
  addPerElement<&StepRecord::kinematics, &WheelKinematics::position_y_m>(c, W, "y_m");
  addPerElement<&StepRecord::kinematics, &WheelKinematics::v_lon_m_s>(c, W, "v_lon_m_s");
  addPerElement<&StepRecord::kinematics, &WheelKinematics::v_lat_m_s>(c, W, "v_lat_m_s");
  addPerElement<&StepRecord::kinematics, &WheelKinematics::omega_rad_s>(c, W, "omega_rad_s");
  addPerElement<&StepRecord::kinematics, &WheelKinematics::sinkage_m>(c, W, "sinkage_m");
  addPerElement<&StepRecord::contacts, &WheelContacts::force_normal_N>(c, W, "normal_N");
  addPerElement<&StepRecord::contacts, &WheelContacts::force_lon_N>(c, W, "drawbar_N");
  addPerElement<&StepRecord::contacts, &WheelContacts::force_lat_N>(c, W, "lateral_N");
  addPerElement<&StepRecord::contacts, &WheelContacts::resisting_torque_Nm>(c, W, "torque_Nm");
  addPerElement<&StepRecord::contacts, &WheelContacts::slip>(c, W, "slip");
  addPerElement<&StepRecord::contacts, &WheelContacts::passes>(c, W, "passes");
  addPerElement<&StepRecord::sensors, &SensorReadings::leg_normal_N>(c, W, "sensed_normal_N");
  addPerElement<&StepRecord::commands, &ActuatorCommands::wheel_speed_rad_s>(c, W, "speed_cmd_rad_s");
  for (std::size_t b = 0; b < kBogieNames.size(); ++b) {  // bogie after bogie
    const std::string name(kBogieNames[b]);
    c.push_back({name + "_angle_rad", false, readElement<&StepRecord::sensors, &SensorReadings::bogie_angle_rad>, b});
    c.push_back({name + "_torque_Nm", false, readElement<&StepRecord::sensors, &SensorReadings::bogie_torque_Nm>, b});
    c.push_back({name + "_torque_cmd_Nm", false, readElement<&StepRecord::commands, &ActuatorCommands::bogie_torque_Nm>, b});
  }
  addNamed<&StepRecord::sensors, &SensorReadings::body_position_m>(c, {"body_x_m", "body_y_m", "body_z_m"});
  addNamed<&StepRecord::sensors, &SensorReadings::body_orientation_wxyz>(c, {"body_qw", "body_qx", "body_qy", "body_qz"});
  addNamed<&StepRecord::sensors, &SensorReadings::body_velocity_m_s>(c, {"body_vx_m_s", "body_vy_m_s", "body_vz_m_s"});
  addScalar<&StepRecord::sensors, &SensorReadings::winch_tension_N>(c, "winch_tension_N");
  addScalar<&StepRecord::sensors, &SensorReadings::payload_position_m>(c, "payload_position_m");
  c.push_back({"nfd_N", false, [](const StepRecord& r, std::size_t) { return normalForceDispersion(r.contacts.force_normal_N, false); }});
  c.push_back({"nfd_sample_N", false,
               [](const StepRecord& r, std::size_t) { return normalForceDispersion(r.contacts.force_normal_N, true); }});
  c.push_back({"total_drawbar_N", false, totalDrawbarPull});
#define ROVERCOSIM_KINEMATICS_COLUMN_(f) \
  addWheelField<&StepRecord::kinematics, &WheelKinematics::f>(c, #f, kKinematicsInTable);
#define ROVERCOSIM_CONTACTS_COLUMN_(f) addWheelField<&StepRecord::contacts, &WheelContacts::f>(c, #f, kContactsInTable);
  ROVERCOSIM_WHEEL_STATE_FIELDS(ROVERCOSIM_KINEMATICS_COLUMN_)
  ROVERCOSIM_WHEEL_CONTACT_FIELDS(ROVERCOSIM_CONTACTS_COLUMN_)
#undef ROVERCOSIM_KINEMATICS_COLUMN_
#undef ROVERCOSIM_CONTACTS_COLUMN_
  return c;
}

}  // namespace

const std::vector<Column>& stepColumns() {
  static const std::vector<Column> columns = makeColumns();
  return columns;
}

const std::vector<std::string>& columnNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Column& c : stepColumns()) out.push_back(c.name);
    return out;
  }();
  return names;
}

std::optional<std::size_t> findColumn(std::string_view name) {
  const auto& names = columnNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return i;
  }
  return std::nullopt;
}

std::size_t requireColumn(std::string_view name, std::string_view who) {
  if (const auto i = findColumn(name)) return *i;
  throw std::invalid_argument(std::string(who) + ": no column \"" + std::string(name) +
                              "\" in the per-step table (docs/telemetry.md lists them)");
}

void writeCsvHeader(std::ostream& out) {
  bool first = true;
  for (const Column& c : stepColumns()) {
    if (!first) out << ',';
    out << c.name;
    first = false;
  }
  out << '\n';
}

void writeCsvRow(std::ostream& out, const StepRecord& r) {
  // The whole row goes into one buffer and out in one write: an ostream::write per field cost
  // as much as a quarter of the formatting.
  constexpr std::size_t kMaxField = 1 + detail::kMaxShortestChars;  // comma, value (an integer is shorter)
  const auto& cols = stepColumns();
  thread_local std::vector<char> row;
  row.resize(cols.size() * kMaxField + 1);
  char* p = row.data();
  for (const Column& c : cols) {
    if (p != row.data()) *p++ = ',';
    const double v = c.value(r);
    // Integers as integers; doubles in the shortest form that reads back to the same bits.
    p = c.integer ? std::to_chars(p, p + kMaxField, static_cast<long long>(v)).ptr : detail::formatShortest(p, v);
  }
  *p++ = '\n';
  out.write(row.data(), p - row.data());
}

CsvRecorder::CsvRecorder(const std::string& path) : out_(path) {
  if (!out_) throw std::invalid_argument(path + ": cannot write the CSV time series");
  out_.rdbuf()->pubsetbuf(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  writeCsvHeader(out_);
}

void CsvRecorder::onStep(const StepRecord& r) { writeCsvRow(out_, r); }

void CsvRecorder::close() {
  if (out_.is_open()) out_.close();
}

void columnValues(const StepRecord& r, std::vector<double>& values) {
  const auto& cols = stepColumns();
  values.resize(cols.size());
  for (std::size_t i = 0; i < cols.size(); ++i) values[i] = cols[i].value(r);
}

}  // namespace rovercosim::logger
