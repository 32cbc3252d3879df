#include "rovercosim/study/paper.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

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

std::string findSuite(const std::string& suite_dir) {
  if (!suite_dir.empty()) {
    if (!fs::is_regular_file(paperPath(suite_dir))) {
      throw std::invalid_argument("--suite '" + suite_dir + "': not the study suite folder (no paper.json in it)");
    }
    return suite_dir;
  }
  std::error_code ec;
  for (fs::path dir = fs::current_path(ec); !dir.empty(); dir = dir.parent_path()) {
    const fs::path candidate = dir / "scenarios" / "study";
    if (fs::is_regular_file(candidate / "paper.json")) return candidate.string();
    if (dir == dir.parent_path()) break;
  }
  throw std::invalid_argument("--suite: no scenarios/study (with paper.json) in this folder or above it; "
                              "pass --suite PROJECT/scenarios/study");
}

}  // namespace rovercosim::study
