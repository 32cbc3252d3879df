// Small helpers the benchmark drivers share.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace rovercosim::bench {

/// Median of a non-empty vector (the upper one for an even count).
inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

/// Runs `cmd` through the shell; its standard output, and its wait status in `status`.
inline std::string commandOutput(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) {
    status = -1;
    return out;
  }
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  status = ::pclose(p);
  return out;
}

/// Reads "--flag VALUE" pairs into `take(flag, value)`, which returns false for a flag it does not
/// know. `--help` or `-h` prints `usage` and exits 0; an unknown flag or one without its value
/// throws, naming it.
template <class Take>
void parseFlags(int argc, char** argv, const char* usage, Take take) {
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::printf("usage: %s\n", usage);
      std::exit(0);
    }
    if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value (see --help)");
    if (!take(flag, std::string(argv[++i]))) throw std::invalid_argument("unknown option " + flag + " (see --help)");
  }
}

}  // namespace rovercosim::bench
