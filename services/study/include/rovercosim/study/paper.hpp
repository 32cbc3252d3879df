// The study's numbers (scenarios/study/paper.json): the one copy in the project, the one loader.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rovercosim::study {

/// Path of paper.json in a suite folder.
std::string paperPath(const std::string& suite_dir);

/// The study's numbers from `suite_dir`/paper.json. Throws std::invalid_argument naming the
/// file when it is missing or not a JSON object.
nlohmann::json loadPaper(const std::string& suite_dir);

/// Where the suite is looked for when no folder is given, in order: the installed data
/// (<exe dir>/../share/rovercosim/scenarios/study, laid out by `cmake --install`), then
/// scenarios/study of the source tree this binary was built from.
std::vector<std::string> defaultSuiteDirs();

/// The folder of the study suite: `suite_dir` if given, else the first of defaultSuiteDirs()
/// holding paper.json (so `reproduce` works from any folder). Throws std::invalid_argument
/// naming --suite and every place looked in when none does.
std::string findSuite(const std::string& suite_dir = "");

}  // namespace rovercosim::study
