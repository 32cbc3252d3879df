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
    std::unique_ptr<Transport> t;
    std::unique_ptr<Reader<NodeStatus>> status;
    std::unique_ptr<Writer<ActuatorCommands>> commands;
    std::unique_ptr<Writer<WheelContacts>> contacts;
    std::string refused;
    // A new participant (on a join again): new handshakes with every peer, as the nodes do when a
    // Fast DDS 2.9 secure pair does not finish authenticating (docs/security.md).
    const auto join = [&] {
      status.reset(), commands.reset(), contacts.reset(), t.reset();
      refused.clear();
      t = makeTransport(vendor, domain);
      status = t->reader<NodeStatus>();
      commands = tryWriter<ActuatorCommands>(*t, refused);
      contacts = tryWriter<WheelContacts>(*t, refused);
    };
    join();

    // The run id and the plant's step, from its heartbeats (60 s at most; a new participant
    // after 8 s without one).
    std::uint64_t run_id = 0, plant_step = 0;
    auto next_join = Clock::now() + 8s;
    for (const auto deadline = Clock::now() + 60s; run_id == 0;) {
      if (Clock::now() > deadline) throw std::runtime_error("no plant heartbeat in 60 s (" + t->discoveryReport() + ")");
      if (Clock::now() > next_join) {
        std::fprintf(stderr, "injector: no plant heartbeat in 8 s (%s); joining again\n", t->discoveryReport().c_str());
        join();
        next_join = Clock::now() + 8s;
      }
      status->waitForData(100ms);
      NodeStatus s;
      while (status->take(s)) {
        if (s.role == Role::kPlant && s.run_id != 0) {
          run_id = s.run_id;
          plant_step = s.step;
        }
      }
    }
    // Its samples reach the plant only once the plant's readers have matched its writers, and
    // samples written before that are lost (volatile). A plant heartbeat shows the other way
    // only; under security the plant decodes this participant's endpoints after a key exchange
    // of its own, which under load came later than the 3 s of writing (the control run of
    // security.privilege.fastdds, a stress round: 5,500 commands written, none rejected).
    // So wait for the match, 20 s at most; a refused writer has nothing to wait for.
    const auto plant_reads = [](const auto& writer) {
      if (!writer) return true;
      const std::vector<std::string> tags = writer->matchedReaderTags();
      return std::find(tags.begin(), tags.end(), "plant") != tags.end();
    };
    // The plant's latest step, from the heartbeats that came meanwhile.
    const auto follow_plant = [&] {
      NodeStatus s;
      while (status->take(s)) {
        if (s.role == Role::kPlant && s.run_id == run_id) plant_step = std::max(plant_step, s.step);
      }
    };
    const auto heard = Clock::now();
    while (!(plant_reads(commands) && plant_reads(contacts)) && Clock::now() < heard + 20s) {
      status->waitForData(20ms);
      follow_plant();
    }
    const bool matched = plant_reads(commands) && plant_reads(contacts);
    const double match_s = std::chrono::duration<double>(Clock::now() - heard).count();
    ActuatorCommands c;
    c.run_id = run_id;
    c.wheel_speed_rad_s.fill(5.0);
    c.bogie_torque_Nm.fill(50.0);
    WheelContacts k;
    k.run_id = run_id;
    k.force_lon_N.fill(500.0);
    k.force_normal_N.fill(2000.0);
    std::size_t wrote_commands = 0, wrote_contacts = 0;
    for (const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
         Clock::now() < until;) {
      follow_plant();
      // The plant is about 100 steps (one heartbeat) past what it last said: cover the steps ahead.
      for (std::uint64_t step = plant_step; step < plant_step + 400; step += 4) {
        c.step = k.step = step;
        k.time_s = 0.001 * static_cast<double>(step);
        if (commands) commands->write(c), ++wrote_commands;
        if (contacts) contacts->write(k), ++wrote_contacts;
      }
      std::this_thread::sleep_for(20ms);
    }
    char match_text[96];
    std::snprintf(match_text, sizeof match_text, matched ? "matched by the plant's readers %.1f s after its heartbeat"
                                                         : "not matched by the plant's readers in %.0f s", match_s);
    std::printf("injector: run %llu; wrote %zu commands, %zu contacts (%s); refused: %s\n",
                static_cast<unsigned long long>(run_id), wrote_commands, wrote_contacts, match_text,
                refused.empty() ? "none" : refused.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "injector: %s\n", e.what());
    return 1;
  }
}
