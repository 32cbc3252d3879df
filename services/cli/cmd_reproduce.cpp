// `rovercosim reproduce`: runs the study suite (scenarios/study) in parallel worker processes and
// writes DIR/validation.md (summary table on top, per-study numbers and plots), DIR/results.json.
// Exit 0 when every result is inside its tolerance, 1 when one misses, 2 on bad input.
#include <CLI/CLI.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "rovercosim/runtime/process.hpp"
#include "rovercosim/study/paper.hpp"
#include "rovercosim/study/reproduce.hpp"

namespace rovercosim::cli {
namespace {
namespace fs = std::filesystem;

struct ReproduceCliOptions {
  std::string out = "validation";
  std::string suite;
  bool quick = false;
  int jobs = 2;
  bool plots = true;
  bool print_suite = false;
};

/// First line printed by a shell command, or "" (popen: the report stamp only).
std::string firstLine(const std::string& command) {
  std::array<char, 256> buf{};
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    if (std::fgets(buf.data(), static_cast<int>(buf.size()), p)) out = buf.data();
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

/// The commit the suite folder is checked out at; "unknown" outside git. Tracked files that
/// differ from the commit are said so: the report must name exactly what produced it.
std::string commitStamp(const fs::path& suite) {
  const std::string dir = "'" + fs::absolute(suite).string() + "'";
  const std::string head = firstLine("git -C " + dir + " rev-parse HEAD 2>/dev/null");
  if (head.empty()) return "unknown";
  const std::string dirty = firstLine("git -C " + dir + " status --porcelain --untracked-files=no 2>/dev/null");
  return dirty.empty() ? head : head + " (with uncommitted changes)";
}

int runReproduce(const ReproduceCliOptions& o) {
  study::ReproduceOptions r;
  r.out_dir = o.out;
  try {
    r.suite_dir = study::findSuite(o.suite);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (o.print_suite) {
    std::cout << fs::absolute(r.suite_dir).lexically_normal().string() << '\n';
    return kExitOk;
  }
  if (o.jobs < 1 || o.jobs > 64) throw UsageError("--jobs " + std::to_string(o.jobs) + ": must be in [1, 64]");
  r.quick = o.quick;
  r.jobs = o.jobs;
  r.plots = o.plots;
  r.executable = runtime::selfExecutable();
  r.commit = commitStamp(r.suite_dir);
  const auto checks = study::reproduceStudy(r);
  for (const auto& c : checks) {
    if (!c.pass) return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

void registerReproduce(CLI::App& app, Action& action) {
  auto o = std::make_shared<ReproduceCliOptions>();
  auto* cmd = app.add_subcommand("reproduce", "Run the study suite and write DIR/validation.md (study vs ours, tolerances, plots)");
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
  cmd->add_option("--suite", o->suite,
                  "Study scenario folder (default: the installed share/rovercosim/scenarios/study beside bin/, "
                  "else scenarios/study of the source tree it was built from)");
  cmd->add_flag("--print-suite", o->print_suite, "Print the suite folder that would be used and exit (runs nothing)");
  cmd->add_flag("--quick", o->quick, "Reduced set: Tables 9-10, single wheel, Table 3 case 2, section 6 order, Fig. 9 eta");
  cmd->add_option("--jobs", o->jobs, "Worker processes at a time")->capture_default_str();
  cmd->add_flag("--plots,!--no-plots", o->plots, "Render the gnuplot PNGs (default on)");
  cmd->callback([o, &action] { action = [o] { return runReproduce(*o); }; });
}

}  // namespace rovercosim::cli
