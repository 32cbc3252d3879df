// Starting processes: the one spawner of the project (the launcher's node processes, the
// worker pool of `sweep` and `reproduce`), and the pool itself.
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

namespace rovercosim::runtime {

/// Path of the running executable (/proc/self/exe), for re-executing it as a child.
std::string selfExecutable(const char* argv0_fallback = "rovercosim");

/// What a child process is started with.
struct ChildSpec {
  std::vector<std::string> argv;        ///< argv[0]: the program (looked up on PATH without a '/')
  std::vector<std::string> env;         ///< its whole environment; empty: this process's
  std::string stdout_path;              ///< empty: inherited
  std::string stderr_path;              ///< empty: inherited
  pid_t process_group = -1;             ///< -1: ours; 0: a new group it leads; > 0: join that group
  bool die_with_parent = false;         ///< SIGKILL it when this process dies (PR_SET_PDEATHSIG)
};

/// Forks and execs `spec`; returns the child's pid. Between fork and exec the child makes only
/// async-signal-safe calls; when exec fails it exits with 127. Throws std::runtime_error when
/// fork fails, std::invalid_argument for an empty argv.
pid_t spawnProcess(const ChildSpec& spec);

/// One worker process of a pool: its argument vector and where its output goes.
struct WorkerJob {
  std::vector<std::string> argv;
  std::string log_path;     ///< stderr (and stdout unless stdout_path is set); empty: /dev/null
  std::string stdout_path;  ///< empty: stdout goes to log_path
  std::string label;        ///< shown in progress
};

/// Called when a job ends: (index of the job, exit code, jobs done, jobs in all).
using WorkerDoneFn = std::function<void(std::size_t, int, std::size_t, std::size_t)>;

/// Runs the jobs with at most `parallel` processes at a time; returns the exit code of each job
/// (128 + signal when killed, 127 when exec failed).
std::vector<int> runWorkers(const std::vector<WorkerJob>& jobs, int parallel, const WorkerDoneFn& done = {});

}  // namespace rovercosim::runtime
