// `rovercosim run --mode distributed`: the coordinator and the four nodes as children of this
// process (the same executable, `rovercosim node ...`), on a domain id of their own.
#include "rovercosim/distributed/launcher.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>
#include <vector>

#include "names.hpp"
#include "rovercosim/distributed/node_process.hpp"
#include "rovercosim/messages/topics.hpp"
#include "rovercosim/runtime/process.hpp"
#include "rovercosim/runtime/run_report.hpp"
#include "rovercosim/transport/domain_id.hpp"

namespace rovercosim::distributed {
namespace {

namespace fs = std::filesystem;
using messages::roleName;

/// Pause between the starts of two children of a secure run.
constexpr auto kSecureStartGap = std::chrono::milliseconds(300);

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void onLauncherSignal(int sig) { g_interrupted = sig; }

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

const char* securityDir() {
  const char* dir = std::getenv("ROVERCOSIM_SECURITY_DIR");
  return dir != nullptr && *dir != '\0' ? dir : nullptr;
}

/// Environment of one child: the parent's, plus its own DDS Security credentials when
/// ROVERCOSIM_SECURITY_DIR names a directory made by security/make_pki.sh (DIR/ROLE/...).
std::vector<std::string> childEnvironment(Role role, const std::string& vendor) {
  std::vector<std::string> env;
  const char* dir = securityDir();
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    if (dir && (entry.rfind("FASTRTPS_DEFAULT_PROFILES_FILE=", 0) == 0 || entry.rfind("CYCLONEDDS_URI=", 0) == 0 ||
                entry.rfind("ROVERCOSIM_DDS_LOOPBACK=", 0) == 0)) {
      continue;  // replaced below
    }
    env.push_back(entry);
  }
  if (!dir) return env;
  const auto base = fs::absolute(fs::path(dir) / roleName(role));
  const auto fast = base / "fastdds.xml";
  const auto cyclone = base / "cyclonedds.xml";
  if (!fs::is_regular_file(vendor == "fastdds" ? fast : cyclone)) {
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

/// Command line of one child (`rovercosim node --role R ...`).
std::vector<std::string> childArguments(const LaunchOptions& o, const std::string& self, Role role, int domain,
                                        const std::string& vendor) {
  std::vector<std::string> a = {self, "node", "--role", roleName(role), "--domain", std::to_string(domain), "--dds", vendor};
  if (role == Role::kCoordinator) {
    if (!o.scenario_path.empty()) a.insert(a.end(), {"--scenario", o.scenario_path});
    a.insert(a.end(), {"--out", o.out_dir, "--heartbeat-timeout", std::to_string(o.heartbeat_timeout_s)});
    // Secure Fast DDS discovery (authentication handshakes) took most of a minute now and
    // then on the loaded 2-core machine, past the default 60 s (docs/NOTES.md).
    if (securityDir()) a.insert(a.end(), {"--ready-timeout", "150"});
  } else {
    // Nodes give up on a silent coordinator a little after it would give up on them. The run's
    // own lines say how it went: the nodes speak up only when waiting long or ending abnormally.
    a.insert(a.end(), {"--coordinator-timeout", std::to_string(o.heartbeat_timeout_s + 0.5), "--quiet"});
  }
  if (role == Role::kLogger) {
    // The run's status line comes from the logger, which sees every step (terminals only).
    a.insert(a.end(), {"--out", o.out_dir, "--progress"});
    if (!o.csv) a.push_back("--no-csv");
    if (!o.live.empty()) a.insert(a.end(), {"--live", o.live, "--live-rate", std::to_string(o.live_rate_hz)});
  }
  if (role == Role::kPlant && o.realtime) a.push_back("--realtime");
  if (role == Role::kController && o.controller_delay.count() > 0) {
    a.insert(a.end(), {"--delay-ms", std::to_string(o.controller_delay.count())});
  }
  return a;
}

std::string describeExit(int status) {
  if (WIFEXITED(status)) return "exit code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + std::to_string(WTERMSIG(status));
  return "ended";
}

struct Child {
  Role role;
  pid_t pid = -1;
  bool running = false;
  int status = 0;
  int stop_signal = 0;  ///< the signal that stopped it (a hung process), 0 if never stopped
};

/// What the launcher saw of the run, for summary.json when the nodes could not say it.
struct Verdict {
  int exit_code = 1;
  std::string reason;                  ///< the launcher's own reason, if any
  Role early_role = Role::kCoordinator;  ///< the first process that ended early
  bool early_crashed = false;          ///< ... by a signal, a stop or an exit code >= 2
};

/// The children of one run and their supervision.
class Launch {
 public:
  explicit Launch(const LaunchOptions& o) : o_(o), out_(o.out_dir) {}

  void start(int domain) {
    const auto vendors = vendorsForRoles(o_.dds);
    const std::string self = runtime::selfExecutable();
    std::vector<Role> roles = {Role::kLogger, Role::kTerrain, Role::kController, Role::kPlant, Role::kCoordinator};
    // An external controller (a real rover controller) or terrain (a test rig, another soil
    // model) is another process on the same domain: an in-run one beside it would answer every
    // step too and the two would fight.
    if (o_.external_controller) std::erase(roles, Role::kController);
    if (o_.external_terrain) std::erase(roles, Role::kTerrain);
    std::vector<runtime::ChildSpec> specs;  // all built before any fork
    for (Role role : roles) {
      const std::string& vendor = vendors[static_cast<int>(role)];
      runtime::ChildSpec spec;
      spec.argv = childArguments(o_, self, role, domain, vendor);
      spec.env = childEnvironment(role, vendor);
      spec.die_with_parent = true;  // the launcher dies -> the children die
      specs.push_back(std::move(spec));
    }
    for (std::size_t i = 0; i < roles.size(); ++i) {
      // Own group (the first child leads it): Ctrl-C reaches the launcher only.
      specs[i].process_group = group_;
      pid_t pid = -1;
      try {
        pid = runtime::spawnProcess(specs[i]);
      } catch (const std::exception&) {
        endAll(500ms);
        throw;
      }
      if (group_ == 0) group_ = pid;
      children_.push_back({roles[i], pid, true, 0});
      // Secure Fast DDS participants that discover each other at the same instant sometimes never
      // finish the authentication handshake (Fast DDS 2.9.1; about 1 run in 8 hung before START,
      // docs/security.md): start them a little apart.
      if (securityDir() && i + 1 < roles.size()) std::this_thread::sleep_for(kSecureStartGap);
    }
  }

  std::size_t size() const { return children_.size(); }

  /// Watches the children until the run is over; every child has ended when this returns.
  Verdict supervise() {
    Verdict v;
    Child& coordinator = children_.back();
    std::optional<Clock::time_point> node_died_at, result_seen_at;
    while (true) {
      std::this_thread::sleep_for(10ms);
      reap();
      if (g_interrupted) return interrupted(v, coordinator);
      if (!coordinator.running) return afterCoordinator(v, coordinator);
      // result.json is the coordinator's last act before its (DDS) teardown, which can linger on
      // writers whose readers died: once it is there, the run is over.
      if (!result_seen_at && fs::exists(out_ / runtime::kResultFileName)) result_seen_at = Clock::now();
      if (result_seen_at && Clock::now() - *result_seen_at > 1s) {
        const auto r = runtime::readJsonObject((out_ / runtime::kResultFileName).string());
        v.exit_code = r && r->value("status", std::string()) == "completed" ? 0 : 1;
        if (v.exit_code == 0) {  // completed: the logger may still be drawing plots
          waitForChildren(60s, &coordinator);
          if (!coordinator.running) return afterCoordinator(v, coordinator);
        }
        endAll(300ms);
        return v;
      }
      if (!node_died_at) {
        if (noteEarlyEnd(v, coordinator)) node_died_at = Clock::now();
      } else if (Clock::now() - *node_died_at > 3s) {
        // The coordinator should have ended the run by now; do it for it.
        endAll(500ms);
        v.exit_code = 1;
        return v;
      }
    }
  }

 private:
  /// Ctrl-C (or SIGTERM) on the launcher: the coordinator ends the run as interrupted (the step
  /// reached, the time taken) and the nodes leave on its abort; whatever lingers is ended.
  Verdict interrupted(Verdict v, Child& coordinator) {
    const int sig = static_cast<int>(g_interrupted);
    v.reason = "interrupted by " + signalText(sig) + " before the coordinator could end the run";
    v.exit_code = 130;
    if (coordinator.running) ::kill(coordinator.pid, SIGINT);
    for (auto until = Clock::now() + 3s; coordinator.running && Clock::now() < until;) {
      std::this_thread::sleep_for(10ms);
      reap();
    }
    waitForChildren(1s, nullptr, /*even_if_interrupted=*/true);
    endAll(1500ms);
    return v;
  }

  /// The coordinator has ended: its exit code is the run's; the nodes get a moment to leave.
  Verdict afterCoordinator(Verdict v, const Child& coordinator) {
    v.exit_code = WIFEXITED(coordinator.status) && WEXITSTATUS(coordinator.status) == 0 ? 0 : 1;
    if (!(WIFEXITED(coordinator.status) && WEXITSTATUS(coordinator.status) <= 1)) {
      v.reason = "coordinator " + describeExit(coordinator.status);
      v.early_role = Role::kCoordinator;
    }
    // Completed: the nodes leave on STOP (the logger may still draw plots). Aborted: quickly.
    waitForChildren(v.exit_code == 0 ? 60s : 1s, nullptr);
    endAll(500ms);
    return v;
  }

  /// A node process that ended or was stopped before the coordinator: remembered in `v`.
  bool noteEarlyEnd(Verdict& v, const Child& coordinator) {
    for (const Child& c : children_) {
      // A stopped process (SIGSTOP: hung) counts as failed like a killed one; the coordinator
      // sees its silence, the launcher sees why.
      const bool stopped = c.running && c.stop_signal != 0;
      if ((!c.running && &c != &coordinator) || stopped) {
        v.early_role = c.role;
        // Exit codes 0 and 1 are a node's own ends (run over, aborted); anything else is a crash.
        v.early_crashed = stopped || WIFSIGNALED(c.status) || (WIFEXITED(c.status) && WEXITSTATUS(c.status) >= 2);
        v.reason = roleName(c.role) + " process " +
                   (stopped ? "stopped by signal " + std::to_string(c.stop_signal) + " (hung)" : describeExit(c.status));
        return true;
      }
    }
    return false;
  }

  void reap() {
    for (Child& c : children_) {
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
  }

  bool anyRunning() const {
    for (const Child& c : children_) {
      if (c.running) return true;
    }
    return false;
  }

  /// Waits up to `limit` for every child to end on its own (or for `until_ended` to end); a
  /// Ctrl-C cuts the wait short unless `even_if_interrupted`.
  void waitForChildren(std::chrono::milliseconds limit, const Child* until_ended, bool even_if_interrupted = false) {
    for (auto until = Clock::now() + limit;
         anyRunning() && Clock::now() < until && (even_if_interrupted || !g_interrupted);) {
      std::this_thread::sleep_for(10ms);
      reap();
      if (until_ended && !until_ended->running) return;
    }
  }

  /// Ends every child: a polite SIGTERM, then SIGKILL after `grace`. No orphans.
  void endAll(std::chrono::milliseconds grace) {
    reap();
    if (!anyRunning()) return;
    if (group_ > 0) ::kill(-group_, SIGTERM);
    for (auto until = Clock::now() + grace; anyRunning() && Clock::now() < until;) {
      std::this_thread::sleep_for(10ms);
      reap();
    }
    if (anyRunning() && group_ > 0) ::kill(-group_, SIGKILL);
    for (Child& c : children_) {
      if (c.running) {
        ::waitpid(c.pid, &c.status, 0);
        c.running = false;
      }
    }
  }

  const LaunchOptions& o_;
  const fs::path out_;
  std::vector<Child> children_;
  pid_t group_ = 0;
};

/// summary.json: the logger's; else the coordinator's result; else what the launcher saw. When
/// the coordinator itself died, only the launcher knows who failed.
void writeSummary(const LaunchOptions& o, const Verdict& v) {
  const fs::path out(o.out_dir);
  std::optional<nlohmann::json> found = runtime::readJsonObject((out / runtime::kSummaryFileName).string());
  if (!found) found = runtime::readJsonObject((out / runtime::kResultFileName).string());
  const bool have = found.has_value();
  nlohmann::json j = have ? *found : nlohmann::json{{"mode", "distributed"}, {"dds", o.dds}, {"steps", 0}};
  if (v.exit_code == 130) {  // interrupted by the user: nobody failed
    j["status"] = "interrupted";
    j.erase("failed_node");
    if (j.value("reason", std::string()).empty()) j["reason"] = v.reason;
    runtime::writeJsonAtomic((out / runtime::kSummaryFileName).string(), j);
    return;
  }
  const bool coordinator_died = !v.reason.empty() && v.early_role == Role::kCoordinator;
  if (v.exit_code != 0) {
    j["status"] = "aborted";
    // A node process killed by a signal is the one that failed, whatever the coordinator
    // guessed from heartbeats: a dead peer can stall the others' heartbeats too.
    if (coordinator_died || v.early_crashed || !j.contains("failed_node") || j["failed_node"] == "") {
      // A step the logger or coordinator gave for another node is not this node's step.
      const std::string named = j.value("failed_node", std::string());
      if (!named.empty() && named != roleName(v.early_role)) j.erase("failed_step");
      j["failed_node"] = roleName(v.early_role);
      j["reason"] = v.reason.empty() ? std::string("run ended without a result") : v.reason;
    }
    // The step of the failure: the coordinator's word if it named this node, else the steps done.
    if (!j.contains("failed_step")) j["failed_step"] = j.value("steps", std::uint64_t{0});
  }
  if (!have || v.exit_code != 0) runtime::writeJsonAtomic((out / runtime::kSummaryFileName).string(), j);
}

}  // namespace

std::array<std::string, 5> vendorsForRoles(const std::string& dds) {
  if (dds == "fastdds" || dds == "cyclonedds") return {dds, dds, dds, dds, dds};
  // Index order: coordinator, plant, terrain, controller, logger.
  if (dds == "mixed") return {"fastdds", "fastdds", "cyclonedds", "fastdds", "cyclonedds"};
  throw std::invalid_argument("dds = \"" + dds + "\", allowed: fastdds, cyclonedds, mixed");
}

int launchDistributed(const LaunchOptions& o) {
  vendorsForRoles(o.dds);  // a bad vendor name: before anything starts
  transport::DomainLock domain(o.domain_id);
  fs::create_directories(o.out_dir);
  for (const char* stale : {runtime::kSummaryFileName, runtime::kResultFileName}) fs::remove(fs::path(o.out_dir) / stale);

  struct sigaction sa {};
  sa.sa_handler = onLauncherSignal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);

  Launch launch(o);
  launch.start(domain.id());
  std::cerr << "run: distributed on DDS domain " << domain.id() << " (" << o.dds << "), " << launch.size()
            << " processes, output " << o.out_dir << '\n';
  if (o.external_controller) {
    std::cerr << "run: controller.mode external: waiting for the controller on DDS domain " << domain.id() << '\n';
  }
  if (o.external_terrain) {
    std::cerr << "run: terrain.mode external: waiting for the terrain on DDS domain " << domain.id() << '\n';
  }
  const Verdict v = launch.supervise();
  writeSummary(o, v);
  return v.exit_code;
}

}  // namespace rovercosim::distributed
