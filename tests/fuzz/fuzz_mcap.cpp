// Fuzz target: rovercosim::logger::readMcap on arbitrary bytes. Only std::invalid_argument
// ("not an MCAP file") may escape; a crash, a hang, UB, a leak or an out-of-memory is a bug.
// Oracles from the reader's contract (mcap_reader.hpp): stop_offset never passes the end, a
// file that is not truncated was read to its end (or says why not), and counts are consistent.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <stdexcept>
#include <string>

#include "rovercosim/logger/mcap_reader.hpp"

namespace {

[[noreturn]] void fail(const char* what, std::uint64_t a, std::uint64_t b) {
  std::fprintf(stderr, "fuzz_mcap: %s (%llu vs %llu)\n", what, static_cast<unsigned long long>(a),
               static_cast<unsigned long long>(b));
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rovercosim::logger::McapReadResult r;
  try {
    r = rovercosim::logger::readMcap(std::span<const std::uint8_t>(data, size));
  } catch (const std::invalid_argument&) {
    return 0;  // not an MCAP file: the documented rejection
  }
  if (r.stop_offset > size) fail("stop_offset past the end of the input", r.stop_offset, size);
  // Complete: read to the end, or to the closing magic with the trailing bytes reported.
  if (!r.truncated && r.stop_offset != size && r.problems.empty()) {
    fail("complete file not read to its end, no problem reported", r.stop_offset, size);
  }
  if (r.truncated && r.problems.empty()) fail("truncated file without a problem noted", r.stop_offset, size);
  if (r.chunk_count * 9 > size) fail("more chunks than the input can hold", r.chunk_count, size);
  return 0;
}
