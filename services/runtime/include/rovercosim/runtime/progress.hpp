// Progress for people at a terminal: one status line on stderr, redrawn in place, for `run`
// (the steps, simulated time, real-time factor, ETA and what the latest steps show) and for the
// worker pools of `sweep` and `reproduce`. Nothing of it is printed when stderr is not a
// terminal (CI, pipes, log files): those get the permanent lines only.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstddef>
#include <string>

#include "rovercosim/logger/step_record.hpp"
#include "rovercosim/logger/summary.hpp"

namespace rovercosim::runtime {

/// Whether stderr is a terminal that can redraw a line (isatty and TERM is not "dumb").
bool stderrIsTerminal();

/// One line redrawn in place on stderr ("\r" + text + clear to end of line). Disabled: every
/// call is a no-op except print(), which writes its line as a plain line.
class StatusLine {
 public:
  explicit StatusLine(bool enabled = stderrIsTerminal()) : enabled_(enabled) {}
  StatusLine(const StatusLine&) = delete;
  StatusLine& operator=(const StatusLine&) = delete;
  ~StatusLine() { finish(); }
  bool enabled() const { return enabled_; }
  /// Replaces the status line by `text`.
  void show(const std::string& text);
  /// Writes `line` as a permanent line (above the status line, which is drawn again).
  void print(const std::string& line);
  /// Ends the status line: it stays on screen, the cursor moves to the next line.
  void finish();

 private:
  bool enabled_;
  std::string text_;  ///< what is on screen now ("" when nothing)
};

/// What a run's status line says.
struct RunProgressValues {
  std::string label;            ///< e.g. "run slope-climb-case2"
  std::uint64_t steps_done = 0, total_steps = 0;
  double dt_s = 0.001;
  double wall_s = 0.0;          ///< wall time since the first step [s]
  logger::StepGlance glance;    ///< the latest steps (samples = 0: none yet)
};

/// The status line of a run, rounded for people: "run NAME: 4.0 / 8.0 s (50 %), step
/// 4000 / 8000, 2.3x real time, ETA 3 s, eta 160.7 N, mean slip 74.6 %".
std::string formatRunProgress(const RunProgressValues& v);

/// The status line of a worker pool: "reproduce: 12 / 43 done, 1 min 05 s, ETA 3 min 10 s".
std::string formatPoolProgress(const std::string& label, std::size_t done, std::size_t all, double elapsed_s);

/// A number for people: fixed point with `digits` decimals ("160.7").
std::string formatFixed(double value, int digits);

/// Seconds for people: "42 s", "3 min 05 s", "1 h 02 min".
std::string formatDuration(double seconds);

/// A run's status line as a sink of its step records (the monolithic runner and the logger
/// node of a distributed run feed it). Redraws at most every 0.2 s of wall time; costs a
/// clock read every 64 steps otherwise.
class ProgressSink final : public logger::StepSink {
 public:
  ProgressSink(std::string label, std::uint64_t total_steps, double dt_s, double wheel_radius_m,
               bool enabled = stderrIsTerminal());
  void onStep(const logger::StepRecord& record) override;
  /// Draws the last state and ends the line. Idempotent.
  void close() override;

 private:
  void draw();

  RunProgressValues values_;
  logger::RecentSteps recent_;
  StatusLine line_;
  std::chrono::steady_clock::time_point first_{}, next_draw_{};
  std::uint64_t drawn_steps_ = 0;  ///< steps_done of the line on screen
  bool started_ = false, closed_ = false;
};

}  // namespace rovercosim::runtime
