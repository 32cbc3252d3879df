// A rogue participant for the fault-injection test: joins a running distributed run's domain
// and writes WheelContacts the plant and the logger must reject: one with a NaN force, one
// with a foreign run id, one with a stale step index. Each is repeated a few times (volatile
// topic: a sample written before a remote reader matched us would be lost).
//
//   distributed_rogue_writer --domain N --dds fastdds|cyclonedds
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <thread>

#include "rovercosim/transport/factory.hpp"

using namespace std::chrono_literals;
using namespace rovercosim::messages;
using namespace rovercosim::transport;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  try {
    int domain = -1;
    std::string vendor = "fastdds";
    for (int i = 1; i + 1 < argc; i += 2) {
      const std::string flag = argv[i];
      if (flag == "--domain") domain = std::stoi(argv[i + 1]);
      else if (flag == "--dds") vendor = argv[i + 1];
      else throw std::invalid_argument("unknown option " + flag);
    }
    auto t = rovercosim::transport::makeTransport(vendor, domain);
    auto config_reader = t->reader<RunConfig>();
    auto status_reader = t->reader<NodeStatus>();
    auto writer = t->writer<WheelContacts>();
    const auto deadline = Clock::now() + 60s;
    RunConfig config;
    bool have_config = false;
    while (!have_config) {
      if (Clock::now() > deadline) throw std::runtime_error("no RunConfig");
      config_reader->waitForData(100ms);
      while (config_reader->take(config)) have_config = true;
    }
    // Wait until the plant is well past step 0 (a valid step-0 sample would otherwise be a
    // legitimate input) and both readers of the topic see us.
    std::uint64_t plant_step = 0;
    NodeStatus s;
    while (plant_step < 20 || writer->matchedReaders() < 2) {
      if (Clock::now() > deadline) throw std::runtime_error("the plant never got going");
      status_reader->waitForData(50ms);
      while (status_reader->take(s)) {
        if (s.run_id == config.run_id && s.role == Role::kPlant) plant_step = s.step;
      }
    }
    std::this_thread::sleep_for(300ms);  // the remote readers match us too
    WheelContacts nan_sample;
    nan_sample.run_id = config.run_id;
    nan_sample.step = plant_step + 1000000;  // finite check comes first
    nan_sample.force_normal_N[2] = std::nan("");
    WheelContacts foreign;
    foreign.run_id = config.run_id ^ 0x5a5a5a5aULL;
    foreign.step = plant_step;
    WheelContacts stale;
    stale.run_id = config.run_id;
    stale.step = 0;
    for (int i = 0; i < 3; ++i) {
      writer->write(nan_sample);
      writer->write(foreign);
      writer->write(stale);
      std::this_thread::sleep_for(50ms);
    }
    std::printf("rogue: wrote NaN, foreign run id and stale samples to run %llu at plant step %llu\n",
                static_cast<unsigned long long>(config.run_id), static_cast<unsigned long long>(plant_step));
    std::this_thread::sleep_for(300ms);  // keep the writer until delivered
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rogue: %s\n", e.what());
    return 1;
  }
}
