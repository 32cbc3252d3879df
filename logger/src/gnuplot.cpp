#include "rovercosim/logger/gnuplot.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rovercosim::logger {
namespace fs = std::filesystem;
namespace {

// POSIX shell single-quoted word.
std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'' ? std::string("'\\''") : std::string(1, c));
  return out + "'";
}

}  // namespace

std::string findGnuplot() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::istringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return {};
}

std::string gnuplotQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

void runGnuplot(const std::string& script_path) {
  const std::string gnuplot = findGnuplot();
  if (gnuplot.empty()) throw std::runtime_error("gnuplot not found on PATH (apt-get install gnuplot-nox)");
  const std::string errors = script_path + ".err";
  const std::string command = shellQuoted(gnuplot) + " " + shellQuoted(script_path) + " 2> " + shellQuoted(errors);
  const int rc = std::system(command.c_str());
  std::string message;
  {
    std::ifstream err(errors);
    std::ostringstream e;
    e << err.rdbuf();
    message = e.str();
  }
  std::error_code ec;
  fs::remove(errors, ec);
  if (rc != 0) throw std::runtime_error("gnuplot failed on " + script_path + " (status " + std::to_string(rc) + "): " + message);
}

}  // namespace rovercosim::logger
