#include "rovercosim/runtime/process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace rovercosim::runtime {

std::string selfExecutable(const char* argv0_fallback) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(argv0_fallback) : p.string();
}

namespace {

// Child side of spawnProcess: only async-signal-safe calls.
[[noreturn]] void execChild(const ChildSpec& spec, char* const* argv, char* const* envp, pid_t parent) {
  if (spec.process_group >= 0) ::setpgid(0, spec.process_group);
  if (spec.die_with_parent) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the parent died before the prctl
  }
  const auto redirect = [](const std::string& path, int fd) {
    if (path.empty()) return;
    const int f = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (f >= 0) ::dup2(f, fd);
  };
  redirect(spec.stderr_path, STDERR_FILENO);
  if (!spec.stdout_path.empty() && spec.stdout_path == spec.stderr_path) {
    ::dup2(STDERR_FILENO, STDOUT_FILENO);  // one file, one offset: the two streams interleave
  } else {
    redirect(spec.stdout_path, STDOUT_FILENO);
  }
  if (envp != nullptr) ::execvpe(argv[0], argv, envp);
  else ::execvp(argv[0], argv);
  ::_exit(127);
}

}  // namespace

pid_t spawnProcess(const ChildSpec& spec) {
  if (spec.argv.empty()) throw std::invalid_argument("spawnProcess: empty argv");
  // Everything the child needs is built before the fork.
  std::vector<char*> argv, envp;
  for (const auto& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (const auto& e : spec.env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) execChild(spec, argv.data(), spec.env.empty() ? nullptr : envp.data(), parent);
  // Also from here: no race with the child's own call.
  if (spec.process_group >= 0) ::setpgid(pid, spec.process_group == 0 ? pid : spec.process_group);
  return pid;
}

std::vector<int> runWorkers(const std::vector<WorkerJob>& jobs, int parallel, const WorkerDoneFn& done) {
  if (parallel < 1) throw std::invalid_argument("jobs: " + std::to_string(parallel) + " must be >= 1");
  std::vector<int> codes(jobs.size(), -1);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, finished = 0;
  const auto start = [&](std::size_t i) {
    const WorkerJob& job = jobs[i];
    if (job.argv.empty()) throw std::invalid_argument("runWorkers: job " + std::to_string(i) + " has no argv");
    ChildSpec spec;
    spec.argv = job.argv;
    spec.stderr_path = job.log_path.empty() ? "/dev/null" : job.log_path;
    spec.stdout_path = job.stdout_path.empty() ? spec.stderr_path : job.stdout_path;
    running[spawnProcess(spec)] = i;
  };
  while (finished < jobs.size()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) start(next++);
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) throw std::runtime_error("waitpid failed");
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const std::size_t i = it->second;
    running.erase(it);
    codes[i] = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    ++finished;
    if (done) done(i, codes[i], finished, jobs.size());
  }
  return codes;
}

}  // namespace rovercosim::runtime
