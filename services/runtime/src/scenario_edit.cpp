#include "rovercosim/runtime/scenario_edit.hpp"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "rovercosim/runtime/files.hpp"
#include "rovercosim/runtime/run_setup.hpp"

namespace rovercosim::runtime {
namespace fs = std::filesystem;
namespace {

/// The dotted key's segments ("terrain.scm.load_state" -> terrain, scm, load_state).
std::vector<std::string> segments(std::string_view key) {
  std::vector<std::string> parts;
  std::stringstream s{std::string(key)};
  for (std::string item; std::getline(s, item, '.');) parts.push_back(item);
  return parts;
}

}  // namespace

std::string absoluteFileName(const std::string& file, const std::string& base_dir) {
  return fs::path(file).is_relative() ? fs::absolute(fs::path(base_dir) / file).lexically_normal().string() : file;
}

void resolveFileKeys(nlohmann::json& scenario, const std::string& base_dir) {
  for (std::string_view key : kScenarioFileKeys) {
    nlohmann::json* node = &scenario;
    for (const std::string& part : segments(key)) {
      node = node->is_object() && node->contains(part) ? &(*node)[part] : nullptr;
      if (!node) break;
    }
    if (node && node->is_string() && !node->get<std::string>().empty()) {
      *node = absoluteFileName(node->get<std::string>(), base_dir);
    }
  }
}

void resolveFileKeys(google::protobuf::Message& scenario, const std::string& base_dir) {
  for (std::string_view key : kScenarioFileKeys) {
    google::protobuf::Message* m = &scenario;
    const std::vector<std::string> parts = segments(key);
    for (std::size_t i = 0; m && i < parts.size(); ++i) {
      const google::protobuf::FieldDescriptor* f = m->GetDescriptor()->FindFieldByName(parts[i]);
      if (!f) throw std::logic_error("kScenarioFileKeys: " + std::string(key) + " is not a scenario key");
      const google::protobuf::Reflection* r = m->GetReflection();
      if (i + 1 < parts.size()) {
        // Only into what is set: resolving must not create a sub-message the scenario left out.
        m = r->HasField(*m, f) ? r->MutableMessage(m, f) : nullptr;
      } else if (const std::string file = r->GetString(*m, f); !file.empty()) {
        r->SetString(m, f, absoluteFileName(file, base_dir));
      }
    }
  }
}

void setDottedKey(nlohmann::json& scenario, const std::string& key, const nlohmann::json& value,
                  const std::string& option) {
  if (key.empty()) throw std::invalid_argument(option + ": empty key");
  std::vector<std::string> parts;
  std::stringstream s(key);
  for (std::string item; std::getline(s, item, '.');) {
    if (item.empty()) throw std::invalid_argument(option + " " + key + ": empty segment in the dotted key");
    parts.push_back(item);
  }
  if (key.back() == '.') throw std::invalid_argument(option + " " + key + ": empty segment in the dotted key");
  nlohmann::json* node = &scenario;
  std::string path;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    path += (i ? "." : "") + part;
    const bool last = i + 1 == parts.size();
    const bool index = std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (node->is_array()) {
      if (!index) throw std::invalid_argument(option + " " + key + ": " + path + " indexes a list; use a number");
      const std::size_t k = std::stoul(part);
      if (k >= node->size()) {
        throw std::invalid_argument(option + " " + key + ": " + path + " is out of range (the list has " +
                                    std::to_string(node->size()) + " entries)");
      }
      node = &(*node)[k];
    } else {
      if (node->is_null()) *node = nlohmann::json::object();
      if (!node->is_object()) throw std::invalid_argument(option + " " + key + ": " + path + " is not inside an object");
      node = &(*node)[part];
    }
    if (last) *node = value;
  }
}

nlohmann::json loadScenarioForEditing(const std::string& path) {
  nlohmann::json base = nlohmann::json::parse(readTextFile(path), nullptr, false);
  if (base.is_discarded() || !base.is_object()) {
    setupFromScenarioFile(path);  // reports the parse error with its position
    throw std::invalid_argument("SCENARIO: not a JSON object");
  }
  resolveFileKeys(base, fs::absolute(fs::path(path)).parent_path().string());
  return base;
}

}  // namespace rovercosim::runtime
