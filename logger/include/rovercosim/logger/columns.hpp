// The wide per-step table of a run: one column per signal, one row per step. The one list of
// columns serves the CSV header and rows (timeseries.csv, `telemetry export`), the signal lookup
// (`telemetry compare`, replay checks) and the plots, which ask for their columns by name.
// Columns are documented in docs/telemetry.md.
#pragma once

#include <array>
#include <cstddef>
#include <fstream>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "rovercosim/logger/step_record.hpp"

namespace rovercosim::logger {

/// One column of the per-step table.
struct Column {
  /// Reads element `index` of one field of a record. A plain function pointer plus an index
  /// rather than a std::function: the CSV recorder reads ~130 columns every step.
  using Reader = double (*)(const StepRecord&, std::size_t index);
  std::string name;   ///< e.g. "FL_normal_N", "starboard_torque_Nm", "nfd_N"
  bool integer = false;  ///< written as an integer (step index, pass counts)
  Reader read = nullptr;
  std::size_t index = 0;
  /// The column's value in one step.
  double value(const StepRecord& r) const { return read(r, index); }
};

/// Every column, in table order: step, time, per-wheel signals (wheel after wheel for each
/// signal), per-bogie signals (bogie after bogie), body, winch, payload, eta and total pull.
const std::vector<Column>& stepColumns();

/// Names of the columns, in table order.
const std::vector<std::string>& columnNames();

/// Index of a column by name, if there is one.
std::optional<std::size_t> findColumn(std::string_view name);

/// Index of a column by name; throws std::invalid_argument naming the column and where it was
/// asked for (`who`) when there is none.
std::size_t requireColumn(std::string_view name, std::string_view who);

/// CSV header line (names joined by commas, newline).
void writeCsvHeader(std::ostream& out);
/// One CSV line: doubles in their shortest exact form (they read back bit for bit), integer
/// columns as integers.
void writeCsvRow(std::ostream& out, const StepRecord& record);

/// Writes timeseries.csv: the header at construction, one row per step.
class CsvRecorder final : public StepSink {
 public:
  /// Creates `path`; throws std::invalid_argument naming it when it cannot be written.
  explicit CsvRecorder(const std::string& path);
  void onStep(const StepRecord& record) override;
  void close() override;

 private:
  std::array<char, 1 << 16> buffer_{};
  std::ofstream out_;
};

/// Values of one step in column order (resized to fit).
void columnValues(const StepRecord& record, std::vector<double>& values);

}  // namespace rovercosim::logger
