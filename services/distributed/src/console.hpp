// One line on standard error in one write(). The launcher's children share its stderr (a file or
// a pipe), and a line written in pieces (`std::cerr << role << ": " << text << '\n'` is four
// writes) can be cut by another process's line: a stress round saw the plant's abort line land
// between "logger: " and the rest of the logger's (docs/NOTES.md, issue 28). Private to the
// distributed library.
#pragma once

#include <unistd.h>

#include <cerrno>
#include <iostream>
#include <string>

namespace rovercosim::distributed::detail {

/// Writes `line` (a newline added when it has none) to stderr in one write() where the system
/// takes it whole, as it does for a pipe up to PIPE_BUF bytes and for a regular file.
inline void printLine(std::string line) {
  if (line.empty() || line.back() != '\n') line += '\n';
  std::cerr.flush();  // what std::cerr holds (nothing: it is unbuffered) goes first
  const char* p = line.data();
  std::size_t left = line.size();
  while (left > 0) {
    const ssize_t n = ::write(STDERR_FILENO, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // stderr is gone: nothing to tell anybody
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

}  // namespace rovercosim::distributed::detail
