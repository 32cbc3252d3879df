// An injector for the least-privilege test (issue 18, item 4): joins a run's domain with the
// credentials its environment gives it, learns the run id and the plant's step from the
// heartbeats (NodeStatus, which an observer may read), and writes ActuatorCommands and
// WheelContacts for the plant's next steps for a while: commands of full wheel speed and
// torque, contacts with a large push. Whatever reaches the plant is either used (the series
// changes) or rejected (summary.json counts it). With an observer's credentials nothing may reach it.
//
//   security_injector --domain N --dds fastdds|cyclonedds [--seconds S]
//
// Prints "injector: run R; wrote C commands, K contacts (matched by the plant's readers ...);
// refused: ..." (a writer the local access control refused to create is named there; the test
// needs none to reach the plant either way). It writes once the plant's readers matched its
// writers, or after 20 s without.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "rovercosim/transport/factory.hpp"

using namespace std::chrono_literals;
using namespace rovercosim::messages;
using namespace rovercosim::transport;
using Clock = std::chrono::steady_clock;

namespace {

/// A writer of T, or null (and its refusal noted) when the participant may not create it.
template <class T> std::unique_ptr<Writer<T>> tryWriter(Transport& t, std::string& refused) {
  try {
    return t.writer<T>();
  } catch (const std::exception& e) {
    refused += std::string(refused.empty() ? "" : "; ") + std::string(TopicTraits<T>::name) + " (" + e.what() + ")";
    return nullptr;
  }
}

/// The injector's participant, its heartbeat reader and its two writers, and what it learnt.
class Injector {
 public:
  Injector(std::string vendor, int domain) : vendor_(std::move(vendor)), domain_(domain) { join(); }

  /// The run id and the plant's step, from its heartbeats (60 s at most; a new participant
  /// after 8 s without one).
  void waitForPlant() {
    auto next_join = Clock::now() + 8s;
    for (const auto deadline = Clock::now() + 60s; run_id_ == 0;) {
      if (Clock::now() > deadline) throw std::runtime_error("no plant heartbeat in 60 s (" + t_->discoveryReport() + ")");
      if (Clock::now() > next_join) {
        std::fprintf(stderr, "injector: no plant heartbeat in 8 s (%s); joining again\n", t_->discoveryReport().c_str());
        join();
        next_join = Clock::now() + 8s;
      }
      status_->waitForData(100ms);
      NodeStatus s;
      while (status_->take(s)) {
        if (s.role == Role::kPlant && s.run_id != 0) {
          run_id_ = s.run_id;
          plant_step_ = s.step;
        }
      }
    }
  }

  /// Its samples reach the plant only once the plant's readers have matched its writers, and
  /// samples written before that are lost (volatile). A plant heartbeat shows the other way
  /// only; under security the plant decodes this participant's endpoints after a key exchange
  /// of its own, which under load came later than the 3 s of writing (the control run of
  /// security.privilege.fastdds, a stress round: 5,500 commands written, none rejected).
  /// So wait for the match, 20 s at most; a refused writer has nothing to wait for. Returns the
  /// seconds waited; matched() tells whether the match came.
  double waitForMatch() {
    const auto heard = Clock::now();
    while (!matched() && Clock::now() < heard + 20s) {
      status_->waitForData(20ms);
      followPlant();
    }
    return std::chrono::duration<double>(Clock::now() - heard).count();
  }
  bool matched() const { return plantReads(commands_.get()) && plantReads(contacts_.get()); }

  /// Writes commands of full wheel speed and torque and contacts with a large push for the
  /// plant's next steps, for `seconds`.
  void inject(double seconds) {
    ActuatorCommands c;
    c.run_id = run_id_;
    c.wheel_speed_rad_s.fill(5.0);
    c.bogie_torque_Nm.fill(50.0);
    WheelContacts k;
    k.run_id = run_id_;
    k.force_lon_N.fill(500.0);
    k.force_normal_N.fill(2000.0);
    for (const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
         Clock::now() < until;) {
      followPlant();
      // The plant is about 100 steps (one heartbeat) past what it last said: cover the steps ahead.
      for (std::uint64_t step = plant_step_; step < plant_step_ + 400; step += 4) {
        c.step = k.step = step;
        k.time_s = 0.001 * static_cast<double>(step);
        if (commands_) commands_->write(c), ++wrote_commands_;
        if (contacts_) contacts_->write(k), ++wrote_contacts_;
      }
      std::this_thread::sleep_for(20ms);
    }
  }

  std::uint64_t runId() const { return run_id_; }
  std::size_t wroteCommands() const { return wrote_commands_; }
  std::size_t wroteContacts() const { return wrote_contacts_; }
  const std::string& refused() const { return refused_; }

 private:
  // A new participant (on a join again): new handshakes with every peer, as the nodes do when a
  // Fast DDS 2.9 secure pair does not finish authenticating (docs/security.md).
  void join() {
    status_.reset(), commands_.reset(), contacts_.reset(), t_.reset();
    refused_.clear();
    t_ = makeTransport(vendor_, domain_);
    status_ = t_->reader<NodeStatus>();
    commands_ = tryWriter<ActuatorCommands>(*t_, refused_);
    contacts_ = tryWriter<WheelContacts>(*t_, refused_);
  }
  // The plant's latest step, from the heartbeats that came meanwhile.
  void followPlant() {
    NodeStatus s;
    while (status_->take(s)) {
      if (s.role == Role::kPlant && s.run_id == run_id_) plant_step_ = std::max(plant_step_, s.step);
    }
  }
  template <class W> static bool plantReads(const W* writer) {
    if (!writer) return true;
    const std::vector<std::string> tags = writer->matchedReaderTags();
    return std::find(tags.begin(), tags.end(), "plant") != tags.end();
  }

  std::string vendor_;
  int domain_;
  std::unique_ptr<Transport> t_;
  std::unique_ptr<Reader<NodeStatus>> status_;
  std::unique_ptr<Writer<ActuatorCommands>> commands_;
  std::unique_ptr<Writer<WheelContacts>> contacts_;
  std::string refused_;
  std::uint64_t run_id_ = 0, plant_step_ = 0;
  std::size_t wrote_commands_ = 0, wrote_contacts_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    int domain = -1;
    std::string vendor = "fastdds";
    double seconds = 3.0;
    for (int i = 1; i + 1 < argc; i += 2) {
      const std::string flag = argv[i];
      if (flag == "--domain") domain = std::stoi(argv[i + 1]);
      else if (flag == "--dds") vendor = argv[i + 1];
      else if (flag == "--seconds") seconds = std::stod(argv[i + 1]);
      else throw std::invalid_argument("unknown option " + flag);
    }
    if (!(seconds > 0.0 && seconds <= 60.0)) throw std::invalid_argument("--seconds must be in (0, 60]");
    Injector injector(vendor, domain);
    injector.waitForPlant();
    const double match_s = injector.waitForMatch();
    const bool matched = injector.matched();
    injector.inject(seconds);
    char match_text[96];
    std::snprintf(match_text, sizeof match_text, matched ? "matched by the plant's readers %.1f s after its heartbeat"
                                                         : "not matched by the plant's readers in %.0f s", match_s);
    std::printf("injector: run %llu; wrote %zu commands, %zu contacts (%s); refused: %s\n",
                static_cast<unsigned long long>(injector.runId()), injector.wroteCommands(), injector.wroteContacts(),
                match_text, injector.refused().empty() ? "none" : injector.refused().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "injector: %s\n", e.what());
    return 1;
  }
}
