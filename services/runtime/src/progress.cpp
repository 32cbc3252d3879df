#include "rovercosim/runtime/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace rovercosim::runtime {
std::string formatFixed(double value, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, value);
  return buf;
}

bool stderrIsTerminal() {
  if (!::isatty(STDERR_FILENO)) return false;
  const char* term = std::getenv("TERM");
  return term == nullptr || std::strcmp(term, "dumb") != 0;
}

void StatusLine::show(const std::string& text) {
  if (!enabled_) return;
  text_ = text;
  std::fprintf(stderr, "\r%s\033[K", text_.c_str());
  std::fflush(stderr);
}

void StatusLine::print(const std::string& line) {
  if (!enabled_) {
    std::fprintf(stderr, "%s\n", line.c_str());
    return;
  }
  std::fprintf(stderr, "\r%s\033[K\n", line.c_str());
  if (!text_.empty()) std::fprintf(stderr, "%s\033[K", text_.c_str());
  std::fflush(stderr);
}

void StatusLine::finish() {
  if (!enabled_ || text_.empty()) return;
  std::fprintf(stderr, "\n");
  std::fflush(stderr);
  text_.clear();
}

std::string formatDuration(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds)) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  char buf[64];
  if (s < 60) {
    std::snprintf(buf, sizeof buf, "%lld s", s);
  } else if (s < 3600) {
    std::snprintf(buf, sizeof buf, "%lld min %02lld s", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lld h %02lld min", s / 3600, (s % 3600) / 60);
  }
  return buf;
}

std::string formatRunProgress(const RunProgressValues& v) {
  const double sim = static_cast<double>(v.steps_done) * v.dt_s;
  const double total = static_cast<double>(v.total_steps) * v.dt_s;
  const double share = v.total_steps ? static_cast<double>(v.steps_done) / static_cast<double>(v.total_steps) : 1.0;
  std::string s = v.label + ": " + formatFixed(sim, 1) + " / " + formatFixed(total, 1) + " s (" + formatFixed(100.0 * share, 0) +
                  " %), step " + std::to_string(v.steps_done) + " / " + std::to_string(v.total_steps);
  if (v.wall_s > 0.0 && v.steps_done > 0) {
    const double factor = sim / v.wall_s;
    s += ", " + formatFixed(factor, factor < 10.0 ? 1 : 0) + "x real time";
    if (v.steps_done < v.total_steps) s += ", ETA " + formatDuration((total - sim) / factor);
  }
  if (v.glance.samples > 0) {
    s += ", eta " + formatFixed(v.glance.nfd_N, 1) + " N, mean slip " + formatFixed(100.0 * v.glance.mean_slip, 1) + " %";
  }
  return s;
}

std::string formatPoolProgress(const std::string& label, std::size_t done, std::size_t all, double elapsed_s) {
  std::string s = label + ": " + std::to_string(done) + " / " + std::to_string(all) + " done, " + formatDuration(elapsed_s);
  // Jobs differ in length: the mean so far is a guess, said as one.
  if (done > 0 && done < all) s += ", ETA ~" + formatDuration(elapsed_s / static_cast<double>(done) * static_cast<double>(all - done));
  return s;
}

ProgressSink::ProgressSink(std::string label, std::uint64_t total_steps, double dt_s, double wheel_radius_m,
                           bool enabled)
    : recent_(wheel_radius_m), line_(enabled) {
  values_.label = std::move(label);
  values_.total_steps = total_steps;
  values_.dt_s = dt_s;
}

void ProgressSink::onStep(const logger::StepRecord& record) {
  if (!line_.enabled() || closed_) return;
  recent_.add(record);
  values_.steps_done = record.kinematics.step + 1;
  if (!started_) {
    started_ = true;
    first_ = next_draw_ = std::chrono::steady_clock::now();
  }
  if (values_.steps_done % 64 != 1 && values_.steps_done != values_.total_steps) return;
  if (std::chrono::steady_clock::now() < next_draw_ && values_.steps_done != values_.total_steps) return;
  draw();
}

void ProgressSink::draw() {
  const auto now = std::chrono::steady_clock::now();
  values_.wall_s = std::chrono::duration<double>(now - first_).count();
  const logger::StepGlance g = recent_.take();
  if (g.samples > 0) values_.glance = g;  // keep the last means when nothing new came
  line_.show(formatRunProgress(values_));
  drawn_steps_ = values_.steps_done;
  next_draw_ = now + std::chrono::milliseconds(200);
}

void ProgressSink::close() {
  if (closed_) return;
  closed_ = true;
  if (!line_.enabled() || !started_) return;
  if (drawn_steps_ != values_.steps_done) draw();
  line_.finish();
}

}  // namespace rovercosim::runtime
