// `rovercosim telemetry info|scenario|summary|export|plot|compare` (docs/product.md §4, §5): analysis of MCAP
// recordings written by `run`. Bad input (missing file, not a recording, bad option) exits 2
// naming it; `compare` exits 1 when a signal differs by more than the tolerance.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "rovercosim/logger/columns.hpp"
#include "rovercosim/logger/gnuplot.hpp"
#include "rovercosim/logger/plots.hpp"
#include "rovercosim/logger/telemetry.hpp"

namespace rovercosim::cli {
namespace {

namespace fs = std::filesystem;
namespace rl = rovercosim::logger;

rl::Recording load(const std::string& path, const std::string& what) {
  if (!fs::is_regular_file(path)) throw UsageError(what + ": no such file: " + path);
  try {
    return rl::readRecording(path);
  } catch (const std::invalid_argument& e) {
    throw UsageError(what + ": " + e.what());
  }
}

std::string cutNote(const rl::Recording& rec) {
  std::ostringstream s;
  s << "file was cut (incomplete recording): readable up to byte " << rec.file.stop_offset << ", "
    << rec.steps.size() << " complete steps";
  if (!rec.steps.empty()) s << " up to t = " << rec.steps.back().kinematics.time_s << " s";
  return s.str();
}

/// `seconds` with as many decimals as the step has (dt 0.001 s: "8.000"), so a time that is a
/// whole number of steps reads as one and not as 7.999 or 8.0000000001.
std::string stepSeconds(double seconds, double dt_s) {
  int decimals = 3;
  if (dt_s > 0.0 && std::isfinite(dt_s)) decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(dt_s) - 1e-9)), 0, 9);
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << seconds;
  return s.str();
}

/// Wall-clock time [ns since 1970] as "2026-12-17 20:10:00.123 UTC".
std::string utcTime(std::uint64_t unix_ns) {
  const std::time_t secs = static_cast<std::time_t>(unix_ns / 1'000'000'000ull);
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", &tm);
  std::ostringstream s;
  s << buf << '.' << std::setw(3) << std::setfill('0') << (unix_ns / 1'000'000ull) % 1000 << " UTC";
  return s.str();
}

// ---- info ---------------------------------------------------------------------------------
/// Messages per simulated second of a step channel; null for the run header (one message) or
/// a recording without a complete step.
nlohmann::json channelRate(const std::string& topic, std::uint64_t messages, const rl::RecordingSpan& span) {
  if (topic == rl::kTopicRunHeader || !(span.duration_s() > 0.0)) return nullptr;
  return static_cast<double>(messages) / span.duration_s();
}

nlohmann::json infoJson(const std::string& file, const rl::Recording& rec, const rl::RecordingSpan& span) {
  nlohmann::json j;
  j["file"] = file;
  j["file_size_bytes"] = fs::file_size(file);
  j["truncated"] = rec.file.truncated;
  j["readable_up_to_byte"] = rec.file.stop_offset;
  j["complete_steps"] = rec.steps.size();
  j["partial_steps"] = rec.partial_steps;
  j["duration_s"] = span.duration_s();
  j["sim_time_s"] = {{"start", span.start_s}, {"end", span.end_s}, {"first_step", span.first_step_s},
                     {"last_step", span.last_step_s}, {"dt", span.dt_s}};
  // Wall clock as the writer stored it (MCAP publish_time); null when it stored none.
  j["wall_clock"] = nullptr;
  if (rec.last_publish_time_ns != 0) {
    j["wall_clock"] = {{"start_unix_ns", rec.first_publish_time_ns}, {"end_unix_ns", rec.last_publish_time_ns},
                       {"start_utc", utcTime(rec.first_publish_time_ns)}, {"end_utc", utcTime(rec.last_publish_time_ns)}};
  }
  j["chunks"] = rec.file.chunk_count;
  j["problems"] = rec.file.problems;
  nlohmann::json schemas = nlohmann::json::array();
  for (const auto& [id, s] : rec.file.schemas) {
    schemas.push_back({{"id", id}, {"name", s.name}, {"encoding", s.encoding}, {"bytes", s.data.size()}});
  }
  j["schemas"] = schemas;
  nlohmann::json channels = nlohmann::json::array();
  for (const auto& [id, c] : rec.file.channels) {
    const auto it = rec.messages_per_topic.find(c.topic);
    const std::uint64_t n = it == rec.messages_per_topic.end() ? 0 : it->second;
    const auto schema = rec.file.schemas.find(c.schema_id);
    channels.push_back({{"id", id},
                        {"topic", c.topic},
                        {"encoding", c.message_encoding},
                        {"schema", schema == rec.file.schemas.end() ? "" : schema->second.name},
                        {"messages", n},
                        {"rate_per_sim_s", channelRate(c.topic, n, span)}});
  }
  j["channels"] = channels;
  if (rec.has_header) {
    j["run"] = {{"run_id", std::to_string(rec.header.run_id)}, {"scenario", rec.header.scenario_name},
                {"software_version", rec.header.software_version}, {"vendors", rec.header.vendors},
                {"mode", rec.header.mode}, {"start_time_unix_ns", rec.header.start_time_unix_ns},
                {"total_steps", rec.header.total_steps}, {"dt_s", rec.header.summary.dt_s}};
  }
  return j;
}

/// The time lines of `info`: simulation time covered, wall clock of the recording.
void printInfoTimes(const rl::Recording& rec, const rl::RecordingSpan& span) {
  std::cout << "steps: " << rec.steps.size() << " complete";
  if (rec.partial_steps) std::cout << ", " << rec.partial_steps << " partial";
  if (span.steps > 0) {
    std::cout << "; duration " << stepSeconds(span.duration_s(), span.dt_s) << " s (simulation time "
              << stepSeconds(span.start_s, span.dt_s) << " .. " << stepSeconds(span.end_s, span.dt_s) << " s, dt "
              << span.dt_s << " s)";
  }
  std::cout << '\n';
  if (rec.messages_per_topic.empty()) {
    std::cout << "wall clock: - (no message read)\n";
  } else if (rec.last_publish_time_ns == 0) {
    std::cout << "wall clock: not recorded (the writer stored simulation time only)\n";
  } else {
    std::cout << "wall clock: " << utcTime(rec.first_publish_time_ns) << " .. " << utcTime(rec.last_publish_time_ns)
              << " (" << std::fixed << std::setprecision(3)
              << static_cast<double>(rec.last_publish_time_ns - rec.first_publish_time_ns) * 1e-9 << " s)\n"
              << std::defaultfloat;
  }
}

void printInfo(const std::string& file, const rl::Recording& rec, const rl::RecordingSpan& span, const nlohmann::json& j) {
  std::cout << file << ": " << fs::file_size(file) << " bytes, " << rec.file.chunk_count << " chunks\n";
  if (rec.has_header) {
    std::cout << "run " << rec.header.run_id << " scenario '" << rec.header.scenario_name << "' ("
              << rec.header.mode << ", " << rec.header.vendors << ", rovercosim " << rec.header.software_version
              << "), " << rec.header.total_steps << " steps of " << rec.header.summary.dt_s << " s configured\n";
  } else {
    std::cout << "no run header\n";
  }
  printInfoTimes(rec, span);
  std::cout << "channels:" << std::string(63, ' ') << "messages  per simulated s\n";
  for (const auto& c : j["channels"]) {
    std::cout << "  " << std::setw(2) << c["id"].get<int>() << "  " << std::left << std::setw(32)
              << c["topic"].get<std::string>() << std::setw(38) << c["schema"].get<std::string>() << std::right
              << std::setw(8) << c["messages"].get<std::uint64_t>() << "  ";
    if (c["rate_per_sim_s"].is_null()) {
      std::cout << "-\n";
    } else {
      std::cout << std::fixed << std::setprecision(1) << c["rate_per_sim_s"].get<double>() << std::defaultfloat << '\n';
    }
  }
  std::cout << "schemas:\n";
  for (const auto& s : j["schemas"]) {
    std::cout << "  " << std::setw(2) << s["id"].get<int>() << "  " << s["name"].get<std::string>() << " ("
              << s["encoding"].get<std::string>() << ", " << s["bytes"].get<std::size_t>() << " bytes)\n";
  }
  if (rec.file.truncated) {
    std::cout << cutNote(rec) << '\n';
  } else {
    std::cout << "file is complete (footer and summary present)\n";
  }
  for (const auto& p : rec.file.problems) std::cout << "note: " << p << '\n';
}

int runInfo(const std::string& file, bool json) {
  const rl::Recording rec = load(file, "FILE");
  const rl::RecordingSpan span = rl::recordingSpan(rec);
  const nlohmann::json j = infoJson(file, rec, span);
  if (json) {
    std::cout << j.dump(2) << '\n';
  } else {
    printInfo(file, rec, span, j);
  }
  return kExitOk;
}

// ---- scenario -----------------------------------------------------------------------------
/// The validated scenario the run header carries, as a scenario file `run` reads back.
int runScenario(const std::string& file) {
  const rl::Recording rec = load(file, "FILE");
  if (!rec.has_header || rec.header.scenario_json.empty()) {
    throw UsageError("FILE: " + file + ": the recording holds no scenario (no run header with scenario_json)");
  }
  const auto j = nlohmann::json::parse(rec.header.scenario_json, nullptr, false);
  if (!j.is_object()) throw UsageError("FILE: " + file + ": the run header's scenario_json is not a JSON object");
  std::cout << j.dump(2) << '\n';
  return kExitOk;
}

// ---- summary ------------------------------------------------------------------------------
struct SummaryCliOptions {
  std::string file;
  double start_s = NAN, end_s = NAN;
  bool json = false;
};

/// "steps at t = 0 .. 0.999 s, covering 0 .. 1.000 s": the range a window must lie in.
std::string rangeText(const rl::RecordingSpan& span) {
  return "the recording has steps at t = " + stepSeconds(span.first_step_s, span.dt_s) + " .. " +
         stepSeconds(span.last_step_s, span.dt_s) + " s, covering " + stepSeconds(span.start_s, span.dt_s) + " .. " +
         stepSeconds(span.end_s, span.dt_s) + " s";
}

/// A window needs a recording with steps and START < END; a window the user gave must lie inside
/// the time the recording covers (half a step of margin, as the summary's own window test); any
/// window must hold a step. A summary of no step would print zeros that read as measured values.
void checkWindow(const SummaryCliOptions& o, const rl::Recording& rec, const rl::SummaryConfig& config) {
  const rl::RecordingSpan span = rl::recordingSpan(rec);
  if (span.steps == 0) throw UsageError("FILE: " + o.file + " holds no complete step");
  if (!std::isfinite(config.steady_start_s) || !std::isfinite(config.steady_end_s) ||
      !(config.steady_start_s < config.steady_end_s)) {
    throw UsageError("--start/--end: need START < END (s), got " + std::to_string(config.steady_start_s) +
                     " .. " + std::to_string(config.steady_end_s));
  }
  const double margin = 0.5 * span.dt_s;
  if (!std::isnan(o.start_s) && o.start_s < span.start_s - margin) {
    throw UsageError("--start " + stepSeconds(o.start_s, span.dt_s) + ": before the start of the recording; " +
                     rangeText(span));
  }
  if (!std::isnan(o.end_s) && o.end_s > span.end_s + margin) {
    throw UsageError("--end " + stepSeconds(o.end_s, span.dt_s) + ": after the end of the recording; " + rangeText(span));
  }
  if (config.steady_start_s > span.last_step_s + margin || config.steady_end_s < span.first_step_s - margin) {
    throw UsageError("--start/--end: the window " + stepSeconds(config.steady_start_s, span.dt_s) + " .. " +
                     stepSeconds(config.steady_end_s, span.dt_s) + " s holds no step; " + rangeText(span));
  }
}

/// One window's statistics for people, rounded to what they mean (0.1 N, 0.1 % slip, 0.1 mm/s);
/// --json gives every digit.
void printStats(const std::string& what, const rl::SteadyStats& s, std::uint64_t steps) {
  char line[256];
  std::snprintf(line, sizeof line, "%s %.3f .. %.3f s (%llu samples of %llu steps)\n", what.c_str(), s.steady_start_s,
                s.steady_end_s, static_cast<unsigned long long>(s.steady_samples), static_cast<unsigned long long>(steps));
  std::cout << line;
  if (s.steady_samples == 0) {  // a window the recording never reached: no numbers, not zeros
    std::cout << "  not reached: no step of the recording lies in it\n";
    return;
  }
  std::snprintf(line, sizeof line,
                "  eta %.1f N (sample form %.1f N); mean slip %.1f %%, rover slip %.1f %%\n"
                "  drawbar pull %.1f N, winch tension %.1f N, body speed %.4f m/s\n  wheel normal forces (FL FR ML MR RL RR):",
                s.nfd_N, s.nfd_sample_N, 100.0 * s.mean_slip, 100.0 * s.rover_slip, s.drawbar_pull_N, s.winch_tension_N,
                s.body_speed_m_s);
  std::cout << line;
  for (double f : s.wheel_normal_forces_N) {
    std::snprintf(line, sizeof line, " %.1f", f);
    std::cout << line;
  }
  std::cout << " N\n";
}

int runSummary(const SummaryCliOptions& o) {
  const rl::Recording rec = load(o.file, "FILE");
  rl::SummaryConfig config = rl::summaryConfigOf(rec);
  if (!std::isnan(o.start_s)) config.steady_start_s = o.start_s;
  if (!std::isnan(o.end_s)) config.steady_end_s = o.end_s;
  if (!std::isnan(o.start_s) || !std::isnan(o.end_s)) config.windows.clear();  // the user's window only
  checkWindow(o, rec, config);
  const rl::RunSummary s = rl::summarizeRecording(rec, config);
  // The window check above leaves no empty window; this guards the accumulator's own rule.
  if (s.steady_samples == 0) {
    throw UsageError("--start/--end: the window holds no step; " + rangeText(rl::recordingSpan(rec)));
  }
  nlohmann::json j = rl::summaryToJson(s);
  j["status"] = rec.file.truncated ? "truncated" : "completed";
  if (rec.has_header) {
    j["scenario"] = rec.header.scenario_name;
    j["run_id"] = std::to_string(rec.header.run_id);
    j["dt_s"] = config.dt_s;
  }
  if (o.json) {
    std::cout << j.dump(2) << '\n';
  } else {
    printStats("steady-state window", s, s.steps);
    for (const rl::WindowSummary& w : s.windows) printStats("window " + w.name, w.stats, s.steps);
    if (rec.file.truncated) std::cout << cutNote(rec) << '\n';
  }
  return kExitOk;
}

// ---- export -------------------------------------------------------------------------------
int runExport(const std::string& file, const std::string& csv) {
  if (csv.empty()) throw UsageError("--csv: output file required");
  const rl::Recording rec = load(file, "FILE");
  std::ofstream out(csv);
  if (!out) throw UsageError("--csv: cannot write " + csv);
  rl::writeCsvHeader(out);
  for (const auto& r : rec.steps) rl::writeCsvRow(out, r);
  out.close();
  if (!out) throw std::runtime_error(csv + ": write failed");
  std::cerr << "export: " << rec.steps.size() << " steps, " << rl::columnNames().size() << " columns -> " << csv
            << '\n';
  if (rec.file.truncated) std::cerr << "export: " << cutNote(rec) << '\n';
  return kExitOk;
}

// ---- plot ---------------------------------------------------------------------------------
int runPlot(const std::vector<std::string>& files, const std::string& out_dir, const std::string& format) {
  if (files.empty()) throw UsageError("FILE: at least one recording required");
  rl::PlotParams params;
  params.png = format == "png" || format == "both";
  params.svg = format == "svg" || format == "both";
  if (!params.png && !params.svg) throw UsageError("--format " + format + ": allowed png, svg, both");
  std::vector<rl::Recording> recs;
  recs.reserve(files.size());
  for (const auto& f : files) {
    recs.push_back(load(f, "FILE"));
    if (recs.back().steps.empty()) throw UsageError("FILE: " + f + " holds no complete step");
  }
  std::vector<rl::PlotInput> inputs;
  for (std::size_t i = 0; i < files.size(); ++i) {
    rl::PlotInput in;
    const auto& rec = recs[i];
    in.label = rec.has_header && !rec.header.scenario_name.empty() ? rec.header.scenario_name
                                                                    : fs::path(files[i]).stem().string();
    // Same scenario twice: the file name tells them apart.
    for (std::size_t k = 0; k < i; ++k) {
      if (inputs[k].label == in.label) in.label += " (" + fs::path(files[i]).parent_path().filename().string() + ")";
    }
    in.steps = &rec.steps;
    in.summary = rl::summarizeRecording(rec, rl::summaryConfigOf(rec));
    // A recording without a header (or from before headers said) shades no settling and its
    // y axes take in every step.
    in.settle_s = rec.has_header ? rec.header.settle_s : 0.0;
    inputs.push_back(in);
  }
  if (rl::findGnuplot().empty()) {
    std::cerr << "error: gnuplot not found on PATH (apt-get install gnuplot-nox)\n";
    return kExitFailure;
  }
  const auto written = rl::writeStandardPlots(inputs, out_dir, params);
  for (const auto& w : written) std::cout << w << '\n';
  return kExitOk;
}

// ---- compare ------------------------------------------------------------------------------
struct CompareCliOptions {
  std::string a, b;
  double tolerance = 0.0;
  bool json = false;
};

int runCompare(const CompareCliOptions& o) {
  if (!(o.tolerance >= 0.0) || !std::isfinite(o.tolerance)) {
    throw UsageError("--tolerance " + std::to_string(o.tolerance) + ": must be a finite value >= 0");
  }
  const rl::Recording a = load(o.a, "A");
  const rl::Recording b = load(o.b, "B");
  const auto& names = rl::columnNames();
  std::vector<double> max_diff(names.size(), 0.0);
  std::vector<std::uint64_t> at_step(names.size(), 0);
  std::vector<double> va, vb;
  const std::size_t n = std::min(a.steps.size(), b.steps.size());
  for (std::size_t k = 0; k < n; ++k) {
    rl::columnValues(a.steps[k], va);
    rl::columnValues(b.steps[k], vb);
    for (std::size_t i = 0; i < names.size(); ++i) {
      // NaN on one side only counts as an infinite difference; NaN on both as equal.
      double d = std::abs(va[i] - vb[i]);
      if (std::isnan(d)) d = (std::isnan(va[i]) && std::isnan(vb[i])) ? 0.0 : INFINITY;
      if (d > max_diff[i]) {
        max_diff[i] = d;
        at_step[i] = a.steps[k].kinematics.step;
      }
    }
  }
  const bool same_length = a.steps.size() == b.steps.size();
  std::size_t over = 0;
  nlohmann::json signals = nlohmann::json::object();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const bool bad = max_diff[i] > o.tolerance;
    over += bad ? 1 : 0;
    signals[names[i]] = {{"max_abs_diff", std::isinf(max_diff[i]) ? nlohmann::json("inf") : nlohmann::json(max_diff[i])},
                         {"at_step", at_step[i]},
                         {"exceeds", bad}};
  }
  const bool equal = over == 0 && same_length;
  if (o.json) {
    nlohmann::json j{{"a", o.a},
                     {"b", o.b},
                     {"tolerance", o.tolerance},
                     {"steps_a", a.steps.size()},
                     {"steps_b", b.steps.size()},
                     {"compared_steps", n},
                     {"signals_over_tolerance", over},
                     {"within_tolerance", equal},
                     {"signals", signals}};
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << "compared " << n << " steps (A " << a.steps.size() << ", B " << b.steps.size() << "), "
              << names.size() << " signals, tolerance " << o.tolerance << '\n';
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (max_diff[i] > o.tolerance) {
        std::cout << "  " << std::left << std::setw(24) << names[i] << std::right << " max |A-B| = " << max_diff[i]
                  << " at step " << at_step[i] << '\n';
      }
    }
    if (!same_length) std::cout << "step counts differ\n";
    std::cout << (equal ? "within tolerance\n" : std::to_string(over) + " signal(s) past tolerance\n");
  }
  return equal ? kExitOk : kExitFailure;
}

/// `telemetry scene`'s options.
struct SceneCliOptions {
  std::string file;
  double time_s = -1.0;  ///< negative: the last frame
  std::string out = "scene.png";
  std::vector<double> view{35.0, 25.0};
};

int runScene(const SceneCliOptions& o) {
  if (!std::filesystem::is_regular_file(o.file)) throw UsageError("FILE: no such file: " + o.file);
  if (o.view.size() != 2 || !(o.view[1] >= -90.0 && o.view[1] <= 90.0)) {
    throw UsageError("--view AZIMUTH,ELEVATION: two numbers, ELEVATION in [-90, 90] deg");
  }
  try {
    const auto r = logger::renderSceneFrame(o.file, o.time_s, o.out, o.view[0], o.view[1]);
    std::fprintf(stderr, "telemetry scene: wrote %s, the frame at t = %.2f s (%zu line segments)\n", o.out.c_str(), r.time_s,
                 r.segments);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return kExitOk;
}

}  // namespace

void registerTelemetry(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("telemetry", "Analyse MCAP recordings (DIR/telemetry.mcap of `run`)");
  cmd->require_subcommand(1);

  auto info_file = std::make_shared<std::string>();
  auto info_json = std::make_shared<bool>(false);
  auto* info = cmd->add_subcommand("info", "Channels, schemas, message counts and rates, simulated and wall-clock time; says if the file was cut");
  info->add_option("FILE", *info_file, "MCAP recording")->required();
  info->add_flag("--json", *info_json, "Print as JSON");
  info->callback([info_file, info_json, &action] { action = [=] { return runInfo(*info_file, *info_json); }; });

  auto sc_file = std::make_shared<std::string>();
  auto* scenario = cmd->add_subcommand("scenario", "Print the scenario the recording was run with (JSON, for `run`)");
  scenario->add_option("FILE", *sc_file, "MCAP recording")->required();
  scenario->callback([sc_file, &action] { action = [=] { return runScenario(*sc_file); }; });

  auto so = std::make_shared<SummaryCliOptions>();
  auto* summary = cmd->add_subcommand("summary", "Steady-state statistics (the numbers of summary.json)");
  summary->add_option("FILE", so->file, "MCAP recording")->required();
  summary->add_option("--start", so->start_s, "Window start, simulation time [s] (default: the run's)");
  summary->add_option("--end", so->end_s, "Window end, simulation time [s] (default: the run's)");
  summary->add_flag("--json", so->json, "Print the summary.json keys as JSON");
  summary->callback([so, &action] { action = [so] { return runSummary(*so); }; });

  auto ef = std::make_shared<std::string>();
  auto ecsv = std::make_shared<std::string>();
  auto* exp = cmd->add_subcommand("export", "Wide per-step table, the columns of timeseries.csv (docs/telemetry.md)");
  exp->add_option("FILE", *ef, "MCAP recording")->required();
  exp->add_option("--csv", *ecsv, "Output CSV file")->required();
  exp->callback([ef, ecsv, &action] { action = [=] { return runExport(*ef, *ecsv); }; });

  auto pfiles = std::make_shared<std::vector<std::string>>();
  auto pout = std::make_shared<std::string>("plots");
  auto pformat = std::make_shared<std::string>("both");
  auto* plot = cmd->add_subcommand("plot", "Standard plots (gnuplot); with several files also drawbar pull vs eta");
  plot->add_option("FILE", *pfiles, "MCAP recordings")->required();
  plot->add_option("--out", *pout, "Output directory")->capture_default_str();
  plot->add_option("--format", *pformat, "png, svg or both")
      ->check(CLI::IsMember({"png", "svg", "both"}))
      ->capture_default_str();
  plot->callback([=, &action] { action = [=] { return runPlot(*pfiles, *pout, *pformat); }; });

  auto sc = std::make_shared<SceneCliOptions>();
  auto* scene = cmd->add_subcommand("scene", "Draw the recorded 3D scene at one time into a PNG (wire frames, gnuplot)");
  scene->add_option("FILE", sc->file, "MCAP recording")->required();
  scene->add_option("--time", sc->time_s, "Simulation time of the frame (s; the nearest frame; default: the last)");
  scene->add_option("--out", sc->out, "PNG file")->capture_default_str();
  scene->add_option("--view", sc->view, "AZIMUTH,ELEVATION of the eye (deg)")->expected(2)->delimiter(',');
  scene->callback([sc, &action] { action = [sc] { return runScene(*sc); }; });

  auto co = std::make_shared<CompareCliOptions>();
  auto* compare = cmd->add_subcommand("compare", "Max abs difference per signal; exit 1 past --tolerance");
  compare->add_option("A", co->a, "First recording")->required();
  compare->add_option("B", co->b, "Second recording")->required();
  compare->add_option("--tolerance", co->tolerance, "Largest acceptable abs difference, any signal (SI units)")
      ->capture_default_str();
  compare->add_flag("--json", co->json, "Print per-signal differences as JSON");
  compare->callback([co, &action] { action = [co] { return runCompare(*co); }; });
}

}  // namespace rovercosim::cli
