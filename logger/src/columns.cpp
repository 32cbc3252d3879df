#include "rovercosim/logger/columns.hpp"

#include <charconv>
#include <stdexcept>

namespace rovercosim::logger {
namespace {

using messages::ActuatorCommands;
using messages::SensorReadings;
using messages::WheelContacts;
using messages::WheelKinematics;

/// Adds one column per element of an array field: NAME(element)_SUFFIX for each element name.
template <class Msg, class Array, std::size_t N>
void addPerElement(std::vector<Column>& cols, const std::array<std::string_view, N>& element_names,
                   std::string_view suffix, Msg StepRecord::*msg, Array Msg::*field) {
  static_assert(std::tuple_size_v<Array> == N, "one column per element");
  constexpr bool integer = std::is_integral_v<typename Array::value_type>;
  for (std::size_t i = 0; i < N; ++i) {
    cols.push_back({std::string(element_names[i]) + "_" + std::string(suffix), integer,
                    [msg, field, i](const StepRecord& r) { return static_cast<double>((r.*msg.*field)[i]); }});
  }
}

/// Adds one column per element of an array field, named by `names` in element order.
template <class Msg, class Array>
void addNamed(std::vector<Column>& cols, std::initializer_list<const char*> names, Msg StepRecord::*msg,
              Array Msg::*field) {
  std::size_t i = 0;
  for (const char* name : names) {
    cols.push_back({name, false, [msg, field, i](const StepRecord& r) { return (r.*msg.*field)[i]; }});
    ++i;
  }
}

template <class Msg, class T>
void addScalar(std::vector<Column>& cols, const char* name, Msg StepRecord::*msg, T Msg::*field) {
  cols.push_back({name, std::is_integral_v<T>, [msg, field](const StepRecord& r) { return static_cast<double>(r.*msg.*field); }});
}

double totalDrawbarPull(const StepRecord& r) {
  double total = 0.0;
  for (double v : r.contacts.force_lon_N) total += v;
  return total;
}

// The table. Its order is the CSV's: do not reorder (recordings and scripts read by name, but
// people compare files).
std::vector<Column> makeColumns() {
  std::vector<Column> c;
  addScalar(c, "step", &StepRecord::kinematics, &WheelKinematics::step);
  addScalar(c, "time_s", &StepRecord::kinematics, &WheelKinematics::time_s);
  const auto& W = kWheelNames;
  addPerElement(c, W, "x_m", &StepRecord::kinematics, &WheelKinematics::position_x_m);
  addPerElement(c, W, "y_m", &StepRecord::kinematics, &WheelKinematics::position_y_m);
  addPerElement(c, W, "v_lon_m_s", &StepRecord::kinematics, &WheelKinematics::v_lon_m_s);
  addPerElement(c, W, "v_lat_m_s", &StepRecord::kinematics, &WheelKinematics::v_lat_m_s);
  addPerElement(c, W, "omega_rad_s", &StepRecord::kinematics, &WheelKinematics::omega_rad_s);
  addPerElement(c, W, "sinkage_m", &StepRecord::kinematics, &WheelKinematics::sinkage_m);
  addPerElement(c, W, "normal_N", &StepRecord::contacts, &WheelContacts::force_normal_N);
  addPerElement(c, W, "drawbar_N", &StepRecord::contacts, &WheelContacts::force_lon_N);
  addPerElement(c, W, "lateral_N", &StepRecord::contacts, &WheelContacts::force_lat_N);
  addPerElement(c, W, "torque_Nm", &StepRecord::contacts, &WheelContacts::resisting_torque_Nm);
  addPerElement(c, W, "slip", &StepRecord::contacts, &WheelContacts::slip);
  addPerElement(c, W, "passes", &StepRecord::contacts, &WheelContacts::passes);
  addPerElement(c, W, "sensed_normal_N", &StepRecord::sensors, &SensorReadings::leg_normal_N);
  addPerElement(c, W, "speed_cmd_rad_s", &StepRecord::commands, &ActuatorCommands::wheel_speed_rad_s);
  for (std::size_t b = 0; b < kBogieNames.size(); ++b) {  // bogie after bogie
    const std::string name(kBogieNames[b]);
    c.push_back({name + "_angle_rad", false, [b](const StepRecord& r) { return r.sensors.bogie_angle_rad[b]; }});
    c.push_back({name + "_torque_Nm", false, [b](const StepRecord& r) { return r.sensors.bogie_torque_Nm[b]; }});
    c.push_back({name + "_torque_cmd_Nm", false, [b](const StepRecord& r) { return r.commands.bogie_torque_Nm[b]; }});
  }
  addNamed(c, {"body_x_m", "body_y_m", "body_z_m"}, &StepRecord::sensors, &SensorReadings::body_position_m);
  addNamed(c, {"body_qw", "body_qx", "body_qy", "body_qz"}, &StepRecord::sensors, &SensorReadings::body_orientation_wxyz);
  addNamed(c, {"body_vx_m_s", "body_vy_m_s", "body_vz_m_s"}, &StepRecord::sensors, &SensorReadings::body_velocity_m_s);
  addScalar(c, "winch_tension_N", &StepRecord::sensors, &SensorReadings::winch_tension_N);
  addScalar(c, "payload_position_m", &StepRecord::sensors, &SensorReadings::payload_position_m);
  c.push_back({"nfd_N", false, [](const StepRecord& r) { return normalForceDispersion(r.contacts.force_normal_N, false); }});
  c.push_back({"nfd_sample_N", false,
               [](const StepRecord& r) { return normalForceDispersion(r.contacts.force_normal_N, true); }});
  c.push_back({"total_drawbar_N", false, totalDrawbarPull});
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
  char buf[32];
  bool first = true;
  for (const Column& c : stepColumns()) {
    char* p = buf;
    if (!first) *p++ = ',';
    first = false;
    const double v = c.value(r);
    // Integers as integers; doubles in the shortest form that reads back to the same bits.
    const auto res = c.integer ? std::to_chars(p, buf + sizeof buf, static_cast<long long>(v))
                               : std::to_chars(p, buf + sizeof buf, v);
    out.write(buf, res.ptr - buf);
  }
  out << '\n';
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
