// `rovercosim run --mode distributed`: the coordinator and the four nodes as children of this
// process (the same executable, `rovercosim node ...`), on a domain id of their own.
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "rovercosim/services/distributed.hpp"
#include "rovercosim/transport/dds_options.hpp"
#include "rovercosim/transport/domain_id.hpp"

namespace rovercosim::services {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

/// Pause between the starts of two children of a secure run.
constexpr auto kSecureStartGap = std::chrono::milliseconds(300);

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void onLauncherSignal(int sig) { g_interrupted = sig; }

struct Child {
  Role role;
  pid_t pid = -1;
  bool running = false;
  int status = 0;
  int stop_signal = 0;  ///< the signal that stopped it (a hung process), 0 if never stopped
};

/// Loopback-only Cyclone DDS configuration, as the transport's own (cyclonedds_transport.cpp):
/// a secure Cyclone child gets its configuration from CYCLONEDDS_URI, which the transport's
/// built-in loopback domain would replace, so the launcher passes both in the variable.
constexpr const char* kCycloneLoopbackFragment =
    "<CycloneDDS><Domain Id=\"any\"><General>"
    "<Interfaces><NetworkInterface address=\"127.0.0.1\" multicast=\"true\"/></Interfaces>"
    "<AllowMulticast>spdp</AllowMulticast>"
    "</General><Internal><NackDelay>1ms</NackDelay>"
    "<HeartbeatInterval min=\"1ms\" minsched=\"2ms\" max=\"100ms\">10ms</HeartbeatInterval>"
    "<AutoReschedNackDelay>50ms</AutoReschedNackDelay></Internal></Domain></CycloneDDS>";

/// Environment of one child: the parent's, plus its own DDS Security credentials when
/// ROVERCOSIM_SECURITY_DIR names a directory made by security/make_pki.sh (DIR/ROLE/...).
std::vector<std::string> childEnvironment(Role role, const std::string& vendor) {
  std::vector<std::string> env;
  const char* dir = std::getenv("ROVERCOSIM_SECURITY_DIR");
  const bool secure = dir != nullptr && *dir != '\0';
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    if (secure && (entry.rfind("FASTRTPS_DEFAULT_PROFILES_FILE=", 0) == 0 || entry.rfind("CYCLONEDDS_URI=", 0) == 0 ||
                   entry.rfind("ROVERCOSIM_DDS_LOOPBACK=", 0) == 0)) {
      continue;  // replaced below
    }
    env.push_back(entry);
  }
  if (!secure) return env;
  const auto base = std::filesystem::absolute(std::filesystem::path(dir) / roleName(role));
  const auto fast = base / "fastdds.xml";
  const auto cyclone = base / "cyclonedds.xml";
  if (!std::filesystem::is_regular_file(vendor == "fastdds" ? fast : cyclone)) {
    throw std::invalid_argument("ROVERCOSIM_SECURITY_DIR = \"" + std::string(dir) + "\": no " +
                                (vendor == "fastdds" ? fast : cyclone).string() + " (make it with security/make_pki.sh)");
  }
  const char* loop = std::getenv("ROVERCOSIM_DDS_LOOPBACK");
  const bool loopback = loop == nullptr || *loop == '\0' || std::string(loop) == "1";
  // The transport's loopback mode ignores both vendors' configuration (Fast DDS does not load
  // XML profiles, Cyclone gets a built-in domain configuration): a secure child runs in the
  // vendors' configured mode, with loopback-only settings in its configuration instead.
  env.push_back("FASTRTPS_DEFAULT_PROFILES_FILE=" + (loopback ? (base / "fastdds-loopback.xml").string() : fast.string()));
  env.push_back("CYCLONEDDS_URI=" + std::string(loopback ? kCycloneLoopbackFragment : "") + (loopback ? "," : "") +
                "file://" + cyclone.string());
  env.push_back("ROVERCOSIM_DDS_LOOPBACK=0");
  return env;
}

std::string describeExit(int status) {
  if (WIFEXITED(status)) return "exit code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + std::to_string(WTERMSIG(status));
  return "ended";
}

}  // namespace

std::array<std::string, 5> vendorsForRoles(const std::string& dds) {
  if (dds == "fastdds" || dds == "cyclonedds") return {dds, dds, dds, dds, dds};
  // Index order: coordinator, plant, terrain, controller, logger.
  if (dds == "mixed") return {"fastdds", "fastdds", "cyclonedds", "fastdds", "cyclonedds"};
  throw std::invalid_argument("dds = \"" + dds + "\", allowed: fastdds, cyclonedds, mixed");
}

int launchDistributed(const LaunchOptions& o) {
  const auto vendors = vendorsForRoles(o.dds);
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  transport::DomainLock domain(o.domain_id);
  std::filesystem::create_directories(o.out_dir);
  const auto out = std::filesystem::path(o.out_dir);
  for (const char* stale : {"summary.json", "result.json"}) std::filesystem::remove(out / stale);

  // Arguments of every child, built before any fork (only exec runs in the child).
  std::vector<std::vector<std::string>> argvs, envs;
  const char* security_dir = std::getenv("ROVERCOSIM_SECURITY_DIR");
  const bool secure = security_dir != nullptr && *security_dir != '\0';
  std::vector<Role> roles = {Role::kLogger, Role::kTerrain, Role::kController, Role::kPlant, Role::kCoordinator};
  // An external controller is another process (a real rover controller) on the same domain:
  // an in-run controller beside it would answer every step too and the two would fight.
  if (o.external_controller) roles.erase(roles.begin() + 2);
  for (Role role : roles) {
    std::vector<std::string> a = {self, "node", "--role", roleName(role), "--domain", std::to_string(domain.id()),
                                  "--dds", vendors[static_cast<int>(role)]};
    if (role == Role::kCoordinator) {
      if (!o.scenario_path.empty()) a.insert(a.end(), {"--scenario", o.scenario_path});
      a.insert(a.end(), {"--out", o.out_dir, "--progress", "--heartbeat-timeout", std::to_string(o.heartbeat_timeout_s)});
      // Secure Fast DDS discovery (authentication handshakes) took most of a minute now and
      // then on the loaded 2-core machine, past the default 60 s (docs/NOTES.md).
      if (secure) a.insert(a.end(), {"--ready-timeout", "150"});
    }
    if (role == Role::kLogger) {
      a.insert(a.end(), {"--out", o.out_dir});
      if (!o.csv) a.push_back("--no-csv");
    }
    if (role == Role::kPlant && o.realtime) a.push_back("--realtime");
    if (role != Role::kCoordinator) {
      // Nodes give up on a silent coordinator a little after it would give up on them.
      a.insert(a.end(), {"--coordinator-timeout", std::to_string(o.heartbeat_timeout_s + 0.5)});
    }
    if (role == Role::kController && o.controller_delay.count() > 0) {
      a.insert(a.end(), {"--delay-ms", std::to_string(o.controller_delay.count())});
    }
    argvs.push_back(std::move(a));
    envs.push_back(childEnvironment(role, vendors[static_cast<int>(role)]));
  }

  struct sigaction sa {};
  sa.sa_handler = onLauncherSignal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);

  std::vector<Child> children;
  pid_t group = 0;
  const pid_t parent = ::getpid();
  const auto killGroup = [&](int sig) {
    if (group > 0) ::kill(-group, sig);
  };
  const auto reap = [&](bool block_ms) {
    (void)block_ms;
    for (Child& c : children) {
      if (!c.running) continue;
      int status = 0;
      // WUNTRACED: a stopped (hung) child is seen too; it stays running until killed.
      if (::waitpid(c.pid, &status, WNOHANG | WUNTRACED) == c.pid) {
        if (WIFSTOPPED(status)) {
          c.stop_signal = WSTOPSIG(status);
          continue;
        }
        c.running = false;
        c.status = status;
      }
    }
  };
  const auto anyRunning = [&] {
    for (const Child& c : children) if (c.running) return true;
    return false;
  };
  // Ends every child: a polite SIGTERM, then SIGKILL after `grace`. No orphans.
  const auto endAll = [&](std::chrono::milliseconds grace) {
    reap(false);
    if (!anyRunning()) return;
    killGroup(SIGTERM);
    for (auto until = Clock::now() + grace; anyRunning() && Clock::now() < until;) {
      std::this_thread::sleep_for(10ms);
      reap(false);
    }
    if (anyRunning()) killGroup(SIGKILL);
    for (Child& c : children) {
      if (c.running) {
        ::waitpid(c.pid, &c.status, 0);
        c.running = false;
      }
    }
  };

  for (std::size_t i = 0; i < roles.size(); ++i) {
    std::vector<char*> argv;
    for (auto& s : argvs[i]) argv.push_back(s.data());
    argv.push_back(nullptr);
    std::vector<char*> envp;
    for (auto& s : envs[i]) envp.push_back(s.data());
    envp.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) {
      endAll(500ms);
      throw std::runtime_error("fork failed");
    }
    if (pid == 0) {
      ::setpgid(0, group);  // own group (the first child leads it): Ctrl-C reaches us only
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // the launcher dies -> the children die
      if (::getppid() != parent) ::_exit(127);
      ::execve(argv[0], argv.data(), envp.data());
      ::_exit(127);
    }
    ::setpgid(pid, group);  // also from here: no race with the child's own call
    if (group == 0) group = pid;
    children.push_back({roles[i], pid, true, 0});
    // Secure Fast DDS participants that discover each other at the same instant sometimes never
    // finish the authentication handshake (Fast DDS 2.9.1; about 1 run in 8 hung before START,
    // docs/security.md): start them a little apart.
    if (secure && i + 1 < roles.size()) std::this_thread::sleep_for(kSecureStartGap);
  }
  std::cerr << "run: distributed on DDS domain " << domain.id() << " (" << o.dds << "), " << children.size()
            << " processes, output " << o.out_dir << '\n';
  if (o.external_controller) {
    std::cerr << "run: controller.mode external: waiting for the controller on DDS domain " << domain.id() << '\n';
  }

  Child& coordinator = children.back();
  int exit_code = 1;
  std::string launcher_reason;
  Role early_role = Role::kCoordinator;
  bool early_signaled = false;  // the first node process to end crashed (signal, stop, exit code >= 2)
  std::optional<Clock::time_point> node_died_at;
  std::optional<Clock::time_point> result_seen_at;
  while (true) {
    std::this_thread::sleep_for(10ms);
    reap(false);
    if (g_interrupted) {
      launcher_reason = "interrupted by signal " + std::to_string(static_cast<int>(g_interrupted));
      endAll(1500ms);
      exit_code = 130;
      break;
    }
    if (!coordinator.running) {
      exit_code = WIFEXITED(coordinator.status) && WEXITSTATUS(coordinator.status) == 0 ? 0 : 1;
      if (!(WIFEXITED(coordinator.status) && (WEXITSTATUS(coordinator.status) <= 1))) {
        launcher_reason = "coordinator " + describeExit(coordinator.status);
        early_role = Role::kCoordinator;
      }
      // Completed: the nodes leave on STOP (the logger may still draw plots). Aborted: quickly.
      const auto grace = exit_code == 0 ? 60s : 1s;
      for (auto until = Clock::now() + grace; anyRunning() && Clock::now() < until && !g_interrupted;) {
        std::this_thread::sleep_for(10ms);
        reap(false);
      }
      endAll(500ms);
      break;
    }
    // result.json is the coordinator's last act before its (DDS) teardown, which can linger on
    // writers whose readers died: once it is there, the run is over.
    if (!result_seen_at && std::filesystem::exists(out / "result.json")) result_seen_at = Clock::now();
    if (result_seen_at && Clock::now() - *result_seen_at > 1s) {
      std::ifstream in(out / "result.json");
      const nlohmann::json r = nlohmann::json::parse(in, nullptr, false);
      exit_code = r.is_object() && r.value("status", std::string()) == "completed" ? 0 : 1;
      if (exit_code == 0) {  // completed: the logger may still be drawing plots
        for (auto until = Clock::now() + 60s; anyRunning() && Clock::now() < until && !g_interrupted;) {
          std::this_thread::sleep_for(10ms);
          reap(false);
          if (!coordinator.running) break;
        }
        if (!coordinator.running) continue;  // the normal path above takes it from here
      }
      endAll(300ms);
      break;
    }
    if (!node_died_at) {
      for (const Child& c : children) {
        // A stopped process (SIGSTOP: hung) counts as failed like a killed one; the coordinator
        // sees its silence, the launcher sees why.
        const bool stopped = c.running && c.stop_signal != 0;
        if ((!c.running && &c != &coordinator) || stopped) {
          node_died_at = Clock::now();
          early_role = c.role;
          // Exit codes 0 and 1 are a node's own ends (run over, aborted); anything else is a crash.
          early_signaled = stopped || WIFSIGNALED(c.status) || (WIFEXITED(c.status) && WEXITSTATUS(c.status) >= 2);
          launcher_reason = roleName(c.role) + " process " +
                            (stopped ? "stopped by signal " + std::to_string(c.stop_signal) + " (hung)"
                                     : describeExit(c.status));
          break;
        }
      }
    } else if (Clock::now() - *node_died_at > 3s) {
      // The coordinator should have ended the run by now; do it for it.
      endAll(500ms);
      exit_code = 1;
      break;
    }
  }

  // summary.json: the logger's; else the coordinator's result; else what the launcher saw. When
  // the coordinator itself died, only the launcher knows who failed.
  nlohmann::json j;
  for (const char* name : {"summary.json", "result.json"}) {
    if (j.is_object() || !std::filesystem::exists(out / name)) continue;
    std::ifstream in(out / name);
    j = nlohmann::json::parse(in, nullptr, false);
    if (!j.is_object()) j = nullptr;
  }
  const bool have = j.is_object();
  if (!have) j = nlohmann::json{{"mode", "distributed"}, {"dds", o.dds}, {"steps", 0}};
  const bool coordinator_died = !launcher_reason.empty() && early_role == Role::kCoordinator;
  if (exit_code != 0) {
    j["status"] = "aborted";
    // A node process killed by a signal is the one that failed, whatever the coordinator
    // guessed from heartbeats: a dead peer can stall the others' heartbeats too.
    if (coordinator_died || early_signaled || !j.contains("failed_node") || j["failed_node"] == "") {
      // A step the logger or coordinator gave for another node is not this node's step.
      const std::string named = j.value("failed_node", std::string());
      if (!named.empty() && named != roleName(early_role)) j.erase("failed_step");
      j["failed_node"] = roleName(early_role);
      j["reason"] = launcher_reason.empty() ? std::string("run ended without a result") : launcher_reason;
    }
    // The step of the failure: the coordinator's word if it named this node, else the steps done.
    if (!j.contains("failed_step")) j["failed_step"] = j.value("steps", std::uint64_t{0});
  }
  if (exit_code == 130) {
    j["failed_node"] = "launcher";
    j["reason"] = launcher_reason;
  }
  if (!have || exit_code != 0) {
    std::ofstream f(out / "summary.json.tmp");
    f << j.dump(2) << '\n';
    f.close();
    std::filesystem::rename(out / "summary.json.tmp", out / "summary.json");
  }
  return exit_code;
}

}  // namespace rovercosim::services
