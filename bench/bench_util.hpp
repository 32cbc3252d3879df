// Small helpers the benchmark drivers share.
#pragma once

#include <algorithm>
#include <cstdio>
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

}  // namespace rovercosim::bench
