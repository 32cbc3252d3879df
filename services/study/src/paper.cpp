#include "rovercosim/study/paper.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "rovercosim/runtime/process.hpp"

// Set by services/study/CMakeLists.txt: the installed data folder relative to the installed
// executable, and the source tree this binary was built from.
#ifndef ROVERCOSIM_DATA_RELDIR
#define ROVERCOSIM_DATA_RELDIR "../share/rovercosim"
#endif
#ifndef ROVERCOSIM_SOURCE_DIR
#define ROVERCOSIM_SOURCE_DIR ""
#endif

namespace rovercosim::study {
namespace fs = std::filesystem;

std::string paperPath(const std::string& suite_dir) { return (fs::path(suite_dir) / "paper.json").string(); }

nlohmann::json loadPaper(const std::string& suite_dir) {
  const std::string path = paperPath(suite_dir);
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot read the study's numbers");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object()) throw std::invalid_argument(path + ": not a JSON object");
  return j;
}

std::vector<std::string> defaultSuiteDirs() {
  std::vector<std::string> dirs;
  // Relative to the executable, not the current folder: an installed rovercosim is run from
  // anywhere, and its data sits beside its bin/ (`cmake --install`).
  const fs::path exe = runtime::selfExecutable();
  if (exe.is_absolute()) {
    dirs.push_back((exe.parent_path() / ROVERCOSIM_DATA_RELDIR / "scenarios" / "study").lexically_normal().string());
  }
  const std::string source = ROVERCOSIM_SOURCE_DIR;
  if (!source.empty()) dirs.push_back((fs::path(source) / "scenarios" / "study").lexically_normal().string());
  return dirs;
}

std::string findSuite(const std::string& suite_dir) {
  if (!suite_dir.empty()) {
    if (!fs::is_regular_file(paperPath(suite_dir))) {
      throw std::invalid_argument("--suite '" + suite_dir + "': not the study suite folder (no paper.json in it)");
    }
    return suite_dir;
  }
  const auto dirs = defaultSuiteDirs();
  std::string looked;
  for (const auto& dir : dirs) {
    if (fs::is_regular_file(paperPath(dir))) return dir;
    looked += (looked.empty() ? "" : ", ") + dir;
  }
  throw std::invalid_argument("--suite: no study suite (a folder with paper.json) found; looked in " +
                              (looked.empty() ? std::string("no place") : looked) +
                              "; pass --suite PROJECT/scenarios/study");
}

}  // namespace rovercosim::study
