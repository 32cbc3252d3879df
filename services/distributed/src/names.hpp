// Names every part of the distributed shell uses (private to the distributed library).
#pragma once

#include <chrono>

#include "rovercosim/messages/topics.hpp"
#include "rovercosim/runtime/run_setup.hpp"

namespace rovercosim::distributed {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
using messages::NodeState;
using messages::NodeStatus;
using messages::Role;
using messages::RunCommand;
using runtime::RunSetup;

/// Wall-clock seconds since `t`.
inline double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace rovercosim::distributed
