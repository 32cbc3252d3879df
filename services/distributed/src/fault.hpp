// Test-only process-fault injection (internal to the distributed library). A node or coordinator
// process reads ROVERCOSIM_FAULT="MODE:ROLE:STEP" once at start; when ROLE is its own role and
// its step reaches STEP it exits with code 3 (MODE exit), kills itself with SIGKILL (kill),
// stops itself with SIGSTOP (stop, a hung process) or stops stepping while it stays alive and
// heartbeating (hold, nodes only: a node waiting for a sample that never comes). Used by
// tests/faults; never set in production (tests/faults/README.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "rovercosim/messages/topics.hpp"

namespace rovercosim::distributed::detail {

using messages::NodeState;
using messages::NodeStatus;
using messages::Role;

/// How an injected fault ends the process.
enum class FaultMode { kExit, kKill, kStop, kHold };

/// One injected fault: what, in which role, from which step on (steps, >= 0).
struct FaultParams {
  FaultMode mode = FaultMode::kExit;
  Role role = Role::kPlant;
  std::uint64_t step = 0;
  bool holding = false;  ///< MODE hold, due: the node no longer steps
};

/// Parses "MODE:ROLE:STEP" (MODE exit|kill|stop|hold, ROLE a role name, hold not for the
/// coordinator, STEP an integer >= 0).
/// Throws std::invalid_argument naming ROVERCOSIM_FAULT, the value and what is allowed.
FaultParams parseFault(const std::string& text);

/// The fault ROVERCOSIM_FAULT asks of `role`, if any (unset or empty variable: none).
std::optional<FaultParams> faultFromEnvironment(Role role);

/// Checks `step` against the fault and, when due, announces it on stderr (role, mode, step,
/// wall-clock time in s since 1970 so a test can time the detection) and carries it out.
/// Returns only when no fault is due, after SIGCONT for MODE stop (the fault is then spent), or
/// with `holding` set for MODE hold (announced once; the caller stops stepping).
void maybeInjectFault(std::optional<FaultParams>& fault, std::uint64_t step);

}  // namespace rovercosim::distributed::detail
