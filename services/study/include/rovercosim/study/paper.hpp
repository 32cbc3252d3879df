// The study's numbers (scenarios/study/paper.json): the one copy in the project, the one loader.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace rovercosim::study {

/// Path of paper.json in a suite folder.
std::string paperPath(const std::string& suite_dir);

/// The study's numbers from `suite_dir`/paper.json. Throws std::invalid_argument naming the
/// file when it is missing or not a JSON object.
nlohmann::json loadPaper(const std::string& suite_dir);

/// The folder of the study suite: `suite_dir` if given, else scenarios/study found from the
/// current folder upwards (so `reproduce` works from any folder inside the project). Throws
/// std::invalid_argument when none holds paper.json.
std::string findSuite(const std::string& suite_dir = "");

}  // namespace rovercosim::study
