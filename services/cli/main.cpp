// rovercosim: one executable, one sub-command per job. Parse, validate, dispatch.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace rovercosim::cli;
  CLI::App app{"rovercosim: distributed co-simulation of a six-wheeled rover on soft soil"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(ROVERCOSIM_VERSION));
  Action action;
  registerRun(app, action);
  registerWheel(app, action);
  registerMaxSlope(app, action);
  registerSweep(app, action);
  registerReproduce(app, action);
  registerOptimizeLoad(app, action);
  registerTelemetry(app, action);
  registerReplay(app, action);
  registerNode(app, action);
  registerMonitor(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message naming the option
    return kExitUsage;
  }
  try {
    return action ? action() : kExitUsage;
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitFailure;
  }
}
