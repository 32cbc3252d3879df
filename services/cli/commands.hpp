// Sub-commands of the `rovercosim` executable. Each one lives in its own cmd_*.cpp and
// registers itself on the application; main.cpp only parses and dispatches.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace CLI { class App; }

namespace rovercosim::cli {

/// The action chosen by the parsed sub-command; returns the process exit code.
using Action = std::function<int()>;

/// A user error found after parsing (bad value, bad file). main prints it and exits 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Exit codes shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   ///< a run aborted, a comparison failed
inline constexpr int kExitUsage = 2;     ///< bad input: nothing was started
inline constexpr int kExitInterrupted = 130;  ///< stopped by the user (Ctrl-C, SIGTERM): 128 + SIGINT

// Each register function adds one sub-command to `app` and, when it is the one parsed,
// stores its action in `action`.
void registerWheel(CLI::App& app, Action& action);
void registerOptimizeLoad(CLI::App& app, Action& action);
void registerRun(CLI::App& app, Action& action);
void registerMaxSlope(CLI::App& app, Action& action);
void registerSweep(CLI::App& app, Action& action);
void registerReproduce(CLI::App& app, Action& action);
void registerTelemetry(CLI::App& app, Action& action);
void registerReplay(CLI::App& app, Action& action);
void registerNode(CLI::App& app, Action& action);
void registerMonitor(CLI::App& app, Action& action);

}  // namespace rovercosim::cli
