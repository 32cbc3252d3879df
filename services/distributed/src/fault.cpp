#include "fault.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "rovercosim/messages/topics.hpp"

namespace rovercosim::distributed::detail {
namespace {

[[noreturn]] void badFault(const std::string& text, const std::string& why) {
  throw std::invalid_argument("ROVERCOSIM_FAULT = \"" + text + "\": " + why +
                              "; allowed: MODE:ROLE:STEP with MODE exit|kill|stop|hold, ROLE "
                              "coordinator|plant|terrain|controller|logger (hold: not the coordinator), "
                              "STEP an integer >= 0");
}

const char* modeName(FaultMode mode) {
  switch (mode) {
    case FaultMode::kExit: return "exit";
    case FaultMode::kKill: return "kill";
    case FaultMode::kStop: return "stop";
    case FaultMode::kHold: return "hold";
  }
  return "?";
}

}  // namespace

FaultParams parseFault(const std::string& text) {
  const auto a = text.find(':');
  const auto b = a == std::string::npos ? a : text.find(':', a + 1);
  if (b == std::string::npos) badFault(text, "expected three fields");
  const std::string mode = text.substr(0, a), role = text.substr(a + 1, b - a - 1), step = text.substr(b + 1);
  FaultParams f;
  if (mode == "exit") f.mode = FaultMode::kExit;
  else if (mode == "kill") f.mode = FaultMode::kKill;
  else if (mode == "stop") f.mode = FaultMode::kStop;
  else if (mode == "hold") f.mode = FaultMode::kHold;
  else badFault(text, "unknown MODE \"" + mode + "\"");
  try {
    f.role = messages::roleFromName(role, "ROVERCOSIM_FAULT role");
  } catch (const std::invalid_argument&) {
    badFault(text, "unknown ROLE \"" + role + "\"");
  }
  if (f.mode == FaultMode::kHold && f.role == Role::kCoordinator) badFault(text, "hold is for the nodes");
  if (step.empty() || step.find_first_not_of("0123456789") != std::string::npos || step.size() > 18) {
    badFault(text, "STEP \"" + step + "\" is not an integer in [0, 1e18)");
  }
  f.step = std::stoull(step);
  return f;
}

std::optional<FaultParams> faultFromEnvironment(Role role) {
  const char* value = std::getenv("ROVERCOSIM_FAULT");
  if (value == nullptr || *value == '\0') return std::nullopt;
  const FaultParams f = parseFault(value);
  if (f.role != role) return std::nullopt;
  return f;
}

void maybeInjectFault(std::optional<FaultParams>& fault, std::uint64_t step) {
  if (!fault || fault->holding || step < fault->step) return;
  const double now_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  std::fprintf(stderr, "ROVERCOSIM_FAULT: %s %s at step %llu (unix time %.3f)\n", messages::roleName(fault->role).c_str(),
               modeName(fault->mode), static_cast<unsigned long long>(step), now_s);
  std::fflush(stderr);
  switch (fault->mode) {
    case FaultMode::kExit: std::_Exit(3);  // no goodbye, no destructors: like a crash with a code
    case FaultMode::kKill: ::kill(::getpid(), SIGKILL); break;
    case FaultMode::kStop: ::kill(::getpid(), SIGSTOP); break;
    case FaultMode::kHold: fault->holding = true; return;
  }
  fault.reset();
}

}  // namespace rovercosim::distributed::detail
