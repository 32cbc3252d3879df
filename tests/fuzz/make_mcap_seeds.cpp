// Writes small MCAP seed files for the MCAP fuzzer's corpus (tests/fuzz/corpus/mcap): complete
// files with and without CRCs, several chunks, an empty recording, and cut copies (a crashed
// recording). Usage: fuzz_make_mcap_seeds OUT_DIR. The outputs are committed; rerun only when
// the writer's format changes.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "rovercosim/logger/mcap_writer.hpp"

namespace {

namespace rl = rovercosim::logger;

void writeRecording(const std::string& path, int messages, bool crcs) {
  rl::McapWriterParams params;
  params.chunk_size_bytes = 1024;  // the minimum: several chunks from few messages
  params.compute_crcs = crcs;
  rl::McapWriter w(path, "x-rovercosim-fuzz", "rovercosim-fuzz-seeds", params);
  const auto schema = w.addSchema("rovercosim.fuzz.Sample", "protobuf", std::string("\x0a\x03" "abc", 5));
  const auto ch_a = w.addChannel(schema, "/wheel_kinematics", "protobuf", {{"role", "plant"}});
  const auto ch_b = w.addChannel(0, "/raw", "application/octet-stream");
  for (int i = 0; i < messages; ++i) {
    const std::string payload(static_cast<std::size_t>(16 + 8 * (i % 5)), static_cast<char>('a' + i % 26));
    w.write((i % 3 == 0) ? ch_b : ch_a, static_cast<std::uint32_t>(i), 1'000'000ULL * static_cast<std::uint64_t>(i),
            1'000'000ULL * static_cast<std::uint64_t>(i), payload);
  }
  w.close();
}

void writeCut(const std::string& from, const std::string& to, double fraction) {
  std::ifstream in(from, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.resize(static_cast<std::size_t>(static_cast<double>(bytes.size()) * fraction));
  std::ofstream(to, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::filesystem::path out(argv[1]);
  std::filesystem::create_directories(out);
  writeRecording(out / "complete_crc.mcap", 40, true);
  writeRecording(out / "complete_nocrc.mcap", 12, false);
  writeRecording(out / "empty.mcap", 0, true);
  writeRecording(out / "one_message.mcap", 1, true);
  writeCut(out / "complete_crc.mcap", out / "cut_half.mcap", 0.5);
  writeCut(out / "complete_crc.mcap", out / "cut_most.mcap", 0.93);
  writeCut(out / "one_message.mcap", out / "cut_header.mcap", 0.1);
  return 0;
}
